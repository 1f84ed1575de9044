// The functions of the expression language: each a name and a list of overloads, each overload a list
// of parameter kinds and the implementation.
//
//     parameter kinds: a named type (accepts a value whose blades are a subset of the type's: e1^e2 is a
//                      Biv), a number (a scalar value), or any value
//     resolution:      the first overload whose parameters all accept, preferring exact type matches
//
// The garden (engine/geo) by namespace name — Gen::mot(L), Round::center(C), Flat::line(p, q), meet(a, b)
// — the constructors (point, vec, biv, dls, dlp, dll, trs, rot, mot, dil, trv, bst and every named type
// by name with all its coefficients, Pnt(1, 2, 3, 1, 7)), and exp, log, dual, undual, inv, rev, grade, ...
// `versor eval --help-functions` and docs/expressions.md list them.
//
//     const Function* f = find_function("Round::center");
//     const Overload* o = f ? resolve(*f, args, n) : nullptr;   // nullptr: no overload takes these
//     std::string why;  Value out;
//     bool ok = o->impl(args, out, why);
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "versor/ga/runtime/value.hpp"

namespace versor::ga::runtime {

inline constexpr std::int8_t param_number = -2;  // a scalar value
inline constexpr std::int8_t param_any = -3;     // any value
inline constexpr std::size_t max_params = 12;  // Bst(…) takes 11 coefficients

// Fills out, or sets why and returns false.
using FunctionImpl = bool (*)(const Value* args, Value& out, std::string& why);

struct Overload {
  std::array<std::int8_t, max_params> params{};
  std::uint8_t count = 0;
  FunctionImpl impl = nullptr;
};

struct Function {
  std::string_view name;
  std::string_view summary;  // one line for the documentation
  std::vector<Overload> overloads;
};

// All functions, sorted by name.
[[nodiscard]] const std::vector<Function>& functions();
[[nodiscard]] const Function* find_function(std::string_view name) noexcept;
// The overload that takes these arguments, or nullptr.
[[nodiscard]] const Overload* resolve(const Function& f, const Value* args, std::size_t count) noexcept;
// "(Pnt, number)" for an overload; "(Cir, Pnt)" for arguments.
[[nodiscard]] std::string describe(const Overload& o);
[[nodiscard]] std::string describe(const Value* args, std::size_t count);

}  // namespace versor::ga::runtime
