// The unary operations of run-time values: a table of the engine's compile-time reverse, involute,
// conjugate, dual and undual per named type, and the generic forms for unnamed blade sets.
//
//     reverse (−1)^{k(k−1)/2}, involute (−1)^k, conjugate (−1)^{k(k+1)/2} on grade k;
//     dual(A) = A I⁻¹ = −A I,  undual(A) = A I   (I = e1∧e2∧e3∧no∧ni, I² = −1)
#include <array>
#include <cstring>
#include <utility>

#include "versor/ga/dual.hpp"
#include "versor/ga/linear.hpp"
#include "versor/ga/runtime/dispatch.hpp"
#include "versor/ga/runtime/registry.hpp"

namespace versor::ga::runtime {
namespace {

template <int Op, BladeSet S>
auto apply_unary(const MV<Algebra, S, double>& x) noexcept {
  if constexpr (Op == 0) return ~x;
  else if constexpr (Op == 1) return involute(x);
  else if constexpr (Op == 2) return conjugate(x);
  else if constexpr (Op == 3) return ga::dual(x);
  else return ga::undual(x);
}

template <int Op, BladeSet S>
void unary_kernel(const double* a, double* out) noexcept {
  MV<Algebra, S, double> x;
  std::memcpy(x.c.data(), a, sizeof x.c);
  const auto r = apply_unary<Op, S>(x);
  std::memcpy(out, r.c.data(), sizeof r.c);
}

template <int Op, int T>
constexpr UnaryEntry make_unary() noexcept {
  constexpr BladeSet S = type_set(T);
  using R = decltype(apply_unary<Op, S>(MV<Algebra, S, double>{}));
  return {&unary_kernel<Op, S>, R::blade_set, static_cast<std::int8_t>(named_index_of(R::blade_set)),
          static_cast<std::uint8_t>(R::size)};
}

constinit const std::array<UnaryEntry, unary_op_count * type_count> unary_table =
    []<std::size_t... I>(std::index_sequence<I...>) {
      return std::array<UnaryEntry, unary_op_count * type_count>{
          make_unary<static_cast<int>(I / type_count), static_cast<int>(I % type_count)>()...};
    }(std::make_index_sequence<unary_op_count * type_count>{});

int sign_of(UnaryOp op, int k) noexcept {
  switch (op) {
    case UnaryOp::reverse: return reverse_sign(k);
    case UnaryOp::involute: return involute_sign(k);
    case UnaryOp::conjugate: return conjugate_sign(k);
    default: return 1;
  }
}

}  // namespace

const UnaryEntry& unary_entry(UnaryOp op, int type) noexcept {
  return unary_table[static_cast<std::size_t>(static_cast<int>(op) * type_count + type)];
}

void unary_into(UnaryOp op, const Value& a, Value& out) noexcept {
  if (a.type >= 0) {
    const UnaryEntry& e = unary_entry(op, a.type);
    e.kernel(a.c.data(), out.c.data());
    out.set = e.result;
    out.type = e.type;
    out.size = e.size;
    return;
  }
  if (op == UnaryOp::dual || op == UnaryOp::undual) {
    const Value pss = Value::blade(Algebra::pseudoscalar_mask, op == UnaryOp::dual ? -1.0 : 1.0);
    generic_product_into(BinaryOp::geometric, a, pss, out);
    return;
  }
  Value r = a;
  std::size_t k = 0;
  for (Mask m : detail::canonical_masks)
    if (contains(a.set, m)) {
      r.c[k] = sign_of(op, grade(m)) * a.c[k];
      ++k;
    }
  out = r;
}

Value unary(UnaryOp op, const Value& a) noexcept {
  Value out;
  unary_into(op, a, out);
  return out;
}

}  // namespace versor::ga::runtime
