// The products of multivectors, specialised at compile time for the two operands' blade sets.
//
//     a * b    geometric product                 ab
//     a ^ b    outer product                     a ∧ b
//     a <= b   left contraction (the inner       a ⌋ b
//              product of this library)
//     a % b    commutator                        ½(ab − ba)
//     right_contraction(a, b)   a ⌊ b        scalar_product(a, b)   ⟨ab⟩₀
//     hestenes_inner(a, b)      ⟨ab⟩_{|a−b|} (zero when either is a scalar)
//
// C++ precedence is not GA precedence (`^` binds more loosely than `+` and `==`; `<=` more loosely
// than `+`): always parenthesise. The result type is deduced; when its blades are a named type's, it
// is that type:
//
//     Pnt a = point(1, 0, 0), b = point(0, 1, 0);
//     Par pair = a ^ b;        // decltype(a ^ b) is Par
//     auto d = a <= b;         // Sca: −½|a − b|² = −1
#pragma once

#include <type_traits>

#include "versor/ga/multivector.hpp"
#include "versor/ga/plan.hpp"

namespace versor::ga {

// Result type of a product of kind P of X and Y.
template <Product P, Multivector X, Multivector Y>
using product_t = rebind<X, ProductPlan<typename X::algebra, P, X::blade_set, Y::blade_set>::result>;

template <Product P, Multivector X, Multivector Y>
[[nodiscard]] VERSOR_INLINE constexpr auto product(const X& a, const Y& b) noexcept {
  check_compatible<X, Y>();
  using Plan = ProductPlan<typename X::algebra, P, X::blade_set, Y::blade_set>;
  return product_t<P, X, Y>(apply_plan<Plan>(a.c, b.c));
}

template <Multivector X, Multivector Y>
[[nodiscard]] VERSOR_INLINE constexpr auto operator*(const X& a, const Y& b) noexcept {
  return product<Product::geometric>(a, b);
}
template <Multivector X, Multivector Y>
[[nodiscard]] VERSOR_INLINE constexpr auto operator^(const X& a, const Y& b) noexcept {
  return product<Product::outer>(a, b);
}
template <Multivector X, Multivector Y>
[[nodiscard]] VERSOR_INLINE constexpr auto operator<=(const X& a, const Y& b) noexcept {
  return product<Product::left_contraction>(a, b);
}
template <Multivector X, Multivector Y>
[[nodiscard]] VERSOR_INLINE constexpr auto operator%(const X& a, const Y& b) noexcept {
  return product<Product::commutator>(a, b);
}

template <Multivector X, Multivector Y>
[[nodiscard]] constexpr auto geometric(const X& a, const Y& b) noexcept {
  return product<Product::geometric>(a, b);
}
template <Multivector X, Multivector Y>
[[nodiscard]] constexpr auto outer(const X& a, const Y& b) noexcept {
  return product<Product::outer>(a, b);
}
template <Multivector X, Multivector Y>
[[nodiscard]] constexpr auto left_contraction(const X& a, const Y& b) noexcept {
  return product<Product::left_contraction>(a, b);
}
template <Multivector X, Multivector Y>
[[nodiscard]] constexpr auto right_contraction(const X& a, const Y& b) noexcept {
  return product<Product::right_contraction>(a, b);
}
template <Multivector X, Multivector Y>
[[nodiscard]] constexpr auto scalar_product(const X& a, const Y& b) noexcept {
  return product<Product::scalar>(a, b);
}
template <Multivector X, Multivector Y>
[[nodiscard]] constexpr auto hestenes_inner(const X& a, const Y& b) noexcept {
  return product<Product::hestenes>(a, b);
}
template <Multivector X, Multivector Y>
[[nodiscard]] constexpr auto commutator(const X& a, const Y& b) noexcept {
  return product<Product::commutator>(a, b);
}

}  // namespace versor::ga
