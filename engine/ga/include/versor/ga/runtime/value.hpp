// The type-erased multivector of the run-time layer: a blade set and its coefficients, in fixed storage.
//
//     Value = Σ_k c[k] e_{blade_k},   blades of `set` in canonical order (grade, then mask), as MV
//
// The algebra is the 3D conformal model (CGA, 32 blades), so every value fits in 32 doubles and nothing
// is allocated. `type` is the index of the named type whose blade set equals `set` (registry.hpp), or
// -1 when the set is unnamed (e.g. {e1, e2, e3, e123} from Rot * Vec). Convert from and to the
// compile-time types with `from` and `to<S>()`; `to` keeps the blades of S (missing ones read as 0).
//
//     using namespace versor::ga::runtime;
//     Value p = Value::from(versor::cga::point(1, 2, 3));    // p.type == type_index("Pnt")
//     double x = p.get(1);                                   // the e1 coefficient: 1
//     auto q = p.to<versor::ga::cga_sets::Pnt>();            // back to a cga::Pnt
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "versor/ga/algebras.hpp"
#include "versor/ga/blade.hpp"
#include "versor/ga/multivector.hpp"

namespace versor::ga::runtime {

using Algebra = ::versor::ga::CGA;
inline constexpr int max_blades = 32;  // 2^5 blades of CGA

namespace detail {
// Rank of every mask in canonical order, and for every mask the set of masks that come before it.
inline constexpr std::array<Mask, max_blades> canonical_masks = [] {
  std::array<Mask, max_blades> list{};
  std::size_t n = 0;
  for (int k = 0; k <= 5; ++k)
    for (Mask m = 0; m < max_blades; ++m)
      if (grade(m) == k) list[n++] = m;
  return list;
}();
inline constexpr std::array<BladeSet, max_blades> before = [] {
  std::array<BladeSet, max_blades> b{};
  BladeSet seen = 0;
  for (Mask m : canonical_masks) {
    b[m] = seen;
    seen |= BladeSet{1} << m;
  }
  return b;
}();
}  // namespace detail

// Index of blade m in the canonical order of s (m must be in s), in O(1).
[[nodiscard]] constexpr int index_in(BladeSet s, Mask m) noexcept { return std::popcount(s & detail::before[m]); }

// Index of the named CGA type with blade set s, or -1.
[[nodiscard]] constexpr int named_index_of(BladeSet s) noexcept {
  for (std::size_t i = 0; i < Algebra::named.size(); ++i)
    if (Algebra::named[i].set == s) return static_cast<int>(i);
  return -1;
}

struct Value {
  BladeSet set = 1;                 // the scalar 0 by default
  std::int8_t type = 0;             // named type index, -1 when unnamed
  std::uint8_t size = 1;            // number of coefficients = popcount(set)
  std::array<double, max_blades> c{};

  // All coefficients zero on the blades of s.
  [[nodiscard]] static constexpr Value zero(BladeSet s) noexcept {
    Value v;
    v.set = s & ((BladeSet{1} << max_blades) - 1);
    v.type = static_cast<std::int8_t>(named_index_of(v.set));
    v.size = static_cast<std::uint8_t>(std::popcount(v.set));
    return v;
  }
  [[nodiscard]] static constexpr Value scalar(double x) noexcept {
    Value v = zero(1);
    v.c[0] = x;
    return v;
  }
  [[nodiscard]] static constexpr Value blade(Mask m, double w = 1.0) noexcept {
    Value v = zero(BladeSet{1} << (m & 31u));
    v.c[0] = w;
    return v;
  }
  template <BladeSet S>
  [[nodiscard]] static constexpr Value from(const MV<Algebra, S, double>& x) noexcept {
    Value v = zero(S);
    for (std::size_t k = 0; k < x.size; ++k) v.c[k] = x.c[k];
    return v;
  }

  [[nodiscard]] constexpr bool named() const noexcept { return type >= 0; }
  [[nodiscard]] constexpr bool has(Mask m) const noexcept { return m < max_blades && contains(set, m); }
  // Coefficient of blade m; 0 when the set lacks it.
  [[nodiscard]] constexpr double get(Mask m) const noexcept {
    return has(m) ? c[static_cast<std::size_t>(index_in(set, m))] : 0.0;
  }
  // The k-th blade of the set in canonical order.
  [[nodiscard]] constexpr Mask blade_at(int k) const noexcept {
    int seen = 0;
    for (Mask m : detail::canonical_masks)
      if (contains(set, m) && seen++ == k) return m;
    return 0;
  }
  // The compile-time type with blade set S: blades of S that this value lacks read as 0, blades of this
  // value outside S are dropped.
  template <BladeSet S>
  [[nodiscard]] constexpr MV<Algebra, S, double> to() const noexcept {
    MV<Algebra, S, double> x;
    for (std::size_t k = 0; k < x.size; ++k) x.c[k] = get(x.blades[k]);
    return x;
  }
  // Same blades and coefficients (type follows from the set).
  [[nodiscard]] friend constexpr bool operator==(const Value& a, const Value& b) noexcept {
    if (a.set != b.set) return false;
    for (int k = 0; k < a.size; ++k)
      if (a.c[static_cast<std::size_t>(k)] != b.c[static_cast<std::size_t>(k)]) return false;
    return true;
  }
};

}  // namespace versor::ga::runtime
