// Dispatch of products and unary operations on run-time values (thesis §6.4.3, the "finite state
// machine": types are states, operations are edges).
//
//     product(op, a, b):  both named  → table[op][a.type][b.type]: the engine's compile-time product for
//                                       those two blade sets (ProductPlan), and its result blade set
//                         otherwise   → the generic sparse product over the Cayley table:
//                                       (a ∘ b) = Σ_{i,j} a_i b_j (e_i ∘ e_j), result set = every blade a
//                                       term can reach (structural zeros dropped, as at compile time)
//     unary(op, a):       named → the compile-time reverse/involute/conjugate/dual/undual of its type;
//                         unnamed → the same by grade signs or a generic product with I.
//
// The table is built at compile time from CGA::named (4 products × 29 × 29 entries) in several
// translation units (src/runtime/dispatch_*.cpp). Nothing on this path allocates or touches strings.
//
//     Value c = product(BinaryOp::outer, p, q);       // c.type == type_index("Par")
//     product_into(BinaryOp::geometric, m, x, out);   // reuse out: the fastest form
//     BladeSet s = result_set(BinaryOp::left_contraction, cga_sets::Inf, cga_sets::Cir);  // Dll
#pragma once

#include <cstdint>

#include "versor/ga/runtime/value.hpp"

namespace versor::ga::runtime {

enum class BinaryOp : std::uint8_t { geometric, outer, left_contraction, commutator };
inline constexpr int binary_op_count = 4;
enum class UnaryOp : std::uint8_t { reverse, involute, conjugate, dual, undual };
inline constexpr int unary_op_count = 5;

// The operator's spelling in the language and the thesis's tables: "*", "^", "<=", "%".
[[nodiscard]] constexpr const char* op_symbol(BinaryOp op) noexcept {
  constexpr const char* s[] = {"*", "^", "<=", "%"};
  return s[static_cast<int>(op)];
}

// A specialised product: reads the coefficients of the two operands, writes the result's.
using BinaryKernel = void (*)(const double* a, const double* b, double* out) noexcept;
using UnaryKernel = void (*)(const double* a, double* out) noexcept;

struct BinaryEntry {
  BinaryKernel kernel = nullptr;
  BladeSet result = 0;
  std::int8_t type = -1;
  std::uint8_t size = 0;
};
struct UnaryEntry {
  UnaryKernel kernel = nullptr;
  BladeSet result = 0;
  std::int8_t type = -1;
  std::uint8_t size = 0;
};

// The table's entry for two named types (indices into the registry).
[[nodiscard]] const BinaryEntry& binary_entry(BinaryOp op, int left, int right) noexcept;
[[nodiscard]] const UnaryEntry& unary_entry(UnaryOp op, int type) noexcept;

// out = a op b. out may alias a or b.
void product_into(BinaryOp op, const Value& a, const Value& b, Value& out) noexcept;
[[nodiscard]] Value product(BinaryOp op, const Value& a, const Value& b) noexcept;
// The generic sparse product (used for unnamed operands; exposed for tests and benchmarks).
void generic_product_into(BinaryOp op, const Value& a, const Value& b, Value& out) noexcept;

void unary_into(UnaryOp op, const Value& a, Value& out) noexcept;
[[nodiscard]] Value unary(UnaryOp op, const Value& a) noexcept;

// The result blade set of a op b for operands of blade sets sa, sb (table when both are named).
[[nodiscard]] BladeSet result_set(BinaryOp op, BladeSet sa, BladeSet sb) noexcept;

// Linear operations over the union of blades: a + s·b; and s·a.
[[nodiscard]] Value add(const Value& a, const Value& b, double s = 1.0) noexcept;
[[nodiscard]] Value scale(const Value& a, double s) noexcept;
// The part of a whose grades are in the bit set `grades` (bit k = grade k).
[[nodiscard]] Value grade_part(const Value& a, unsigned grades) noexcept;

}  // namespace versor::ga::runtime
