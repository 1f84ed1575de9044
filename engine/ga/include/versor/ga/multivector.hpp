// The multivector type: an algebra, an ordered set of blades and a scalar type, fixed at compile time.
//
//     MV<A, S, T> = Σ_k c[k] e_{blade_k},   blades of S in canonical order (grade, then mask)
//
// Values are a plain array of coefficients; nothing is stored for the blades a type lacks, and two
// types with the same blade set are the same type (so a product whose blades are those of Pnt *is* a
// Pnt). Construct from every coefficient in order, read and write with a[i]; widen to a superset of
// blades implicitly, narrow (dropping blades) only explicitly.
//
//     using Vec = MV<G3, set_of({1, 2, 4})>;
//     Vec v(1, 2, 3);                 // 1 e1 + 2 e2 + 3 e3
//     double y = v[1];                // 2
//     MV<G3, set_of({0, 1, 2, 4})> w = v;   // widened: scalar part 0
//
// A value is aligned to the largest power of two (at most 64, a cache line) that divides its size, so
// an array of values never splits one whose size is 16, 32 or 64 bytes across two lines (a Mot of
// doubles is one line, a Rot half of one) and no type grows: sizeof(MV) is always n · sizeof(T).
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <type_traits>

#include "versor/ga/blade.hpp"
#include "versor/ga/metric.hpp"

namespace versor::ga {

namespace detail {
// alignof of a value of n coefficients of `bytes` each: the lowest set bit of n · bytes, at most 64.
[[nodiscard]] constexpr std::size_t natural_alignment(std::size_t n, std::size_t bytes) noexcept {
  const std::size_t size = n * bytes;
  const std::size_t low = size & (~size + 1);
  return size == 0 ? bytes : low < 64 ? low : 64;
}
}  // namespace detail

template <Algebra A, BladeSet S, class T = double>
struct alignas(detail::natural_alignment(static_cast<std::size_t>(set_size(S)), sizeof(T))) MV {
  static_assert(std::is_floating_point_v<T>, "versor: the scalar type of a multivector must be float or double");
  static_assert((S & ~A::all_blades) == 0, "versor: blade set has blades outside the algebra");

  using algebra = A;
  using value_type = T;
  static constexpr BladeSet blade_set = S;
  static constexpr std::size_t size = static_cast<std::size_t>(set_size(S));
  static constexpr std::array<Mask, size> blades = blade_list<S>();

  std::array<T, size> c{};

  constexpr MV() noexcept = default;

  // From every coefficient, in the order of `blades`.
  template <class... U>
  requires(sizeof...(U) == size && size > 0 &&
           (std::is_arithmetic_v<U> && ...)) constexpr MV(U... coefficients) noexcept
      : c{static_cast<T>(coefficients)...} {}

  template <class... U>
  requires(sizeof...(U) != size && sizeof...(U) > 0 && (std::is_arithmetic_v<U> && ...)) constexpr MV(U...) noexcept {
    static_assert(sizeof...(U) == size,
                  "versor: a multivector is constructed from exactly one coefficient per blade of its type");
  }

  constexpr explicit MV(const std::array<T, size>& coefficients) noexcept : c(coefficients) {}

  // From another blade set of the same algebra: implicit when nothing is lost (a subset), explicit
  // when blades of the source are dropped.
  template <BladeSet S2>
  requires(S2 != S) constexpr explicit((S2 & ~S) != 0) MV(const MV<A, S2, T>& other) noexcept {
    [&]<std::size_t... K>(std::index_sequence<K...>) { ((c[K] = coefficient_from<blades[K]>(other)), ...); }
    (std::make_index_sequence<size>{});
  }

  [[nodiscard]] VERSOR_INLINE constexpr T& operator[](std::size_t i) noexcept {
    assert(i < size && "versor: coefficient index past the end of the type");
    return c[i];
  }
  [[nodiscard]] VERSOR_INLINE constexpr const T& operator[](std::size_t i) const noexcept {
    assert(i < size && "versor: coefficient index past the end of the type");
    return c[i];
  }

  // Coefficient of blade m (a compile-time mask); 0 when the type lacks it.
  template <Mask m>
  [[nodiscard]] constexpr T get() const noexcept {
    constexpr int i = blade_index(S, m);
    if constexpr (i < 0)
      return T(0);
    else
      return c[static_cast<std::size_t>(i)];
  }

  [[nodiscard]] constexpr const T* begin() const noexcept { return c.data(); }
  [[nodiscard]] constexpr const T* end() const noexcept { return c.data() + size; }

  friend constexpr bool operator==(const MV&, const MV&) noexcept = default;

  // Spin and reflect (thesis Op::sp, Op::re), defined in sandwich.hpp, returning this type.
  template <class V>
  [[nodiscard]] VERSOR_INLINE constexpr MV spin(const V& versor) const noexcept;
  template <class V>
  [[nodiscard]] VERSOR_INLINE constexpr MV reflect(const V& versor) const noexcept;

 private:
  template <Mask m, BladeSet S2>
  static constexpr T coefficient_from(const MV<A, S2, T>& other) noexcept {
    return other.template get<m>();
  }
};

template <class X>
struct is_multivector : std::false_type {};
template <Algebra A, BladeSet S, class T>
struct is_multivector<MV<A, S, T>> : std::true_type {};
template <class X>
concept Multivector = is_multivector<std::remove_cvref_t<X>>::value;

// The multivector type of the same algebra and scalar with another blade set.
template <Multivector X, BladeSet S>
using rebind = MV<typename X::algebra, S, typename X::value_type>;

// Compile-time checks shared by every binary operation, with messages a person can read.
template <Multivector X, Multivector Y>
constexpr void check_compatible() noexcept {
  static_assert(std::is_same_v<typename X::algebra, typename Y::algebra>,
                "versor: cannot combine multivectors of different algebras");
  static_assert(std::is_same_v<typename X::value_type, typename Y::value_type>,
                "versor: cannot combine multivectors of different scalar types (float and double); convert one "
                "first");
}

}  // namespace versor::ga
