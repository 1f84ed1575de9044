// The type-erased multivector of the run-time layer: an algebra, a blade set and its coefficients, in
// fixed storage.
//
//     Value = Σ_k c[k] e_{blade_k},   blades of `set` in canonical order (grade, then mask), as MV
//
// Two algebras: the 3D conformal model CGA = R^{4,1} (32 blades, the default) and the Euclidean G3 = R^3
// (8 blades: e1 e2 e3 square to +1 as in CGA and have the same masks 1, 2, 4). Every value fits in 32
// doubles and nothing is allocated. `algebra` is a property of the value: its products follow that
// algebra's blade sets and named types (dispatch.hpp), and values of different algebras do not mix
// (a scalar is a scalar of every algebra). `type` is the index of the named type of the value's algebra
// whose blade set equals `set` (registry.hpp), or -1 when the set is unnamed (e.g. {e1, e2, e3, e123}
// from Rot * Vec). Convert from and to the compile-time types with `from` and `to<S>()` (CGA) /
// `to<S, G3>()`; `to` keeps the blades of S (missing ones read as 0).
//
//     using namespace versor::runtime;
//     Value p = Value::from(versor::cga::point(1, 2, 3));    // p.type == type_index("Pnt"), CGA
//     double x = p.get(1);                                   // the e1 coefficient: 1
//     auto q = p.to<versor::ga::cga_sets::Pnt>();            // back to a cga::Pnt
//     Value v = Value::from(MV<G3, set_of({1, 2, 4})>(1, 2, 3));   // a G3 Vec: v.algebra == AlgebraId::g3
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>

#include "versor/ga/algebras.hpp"
#include "versor/ga/blade.hpp"
#include "versor/ga/multivector.hpp"

namespace versor::runtime {

// The algebra's vocabulary (engine/ga), by the same names here.
using ga::BladeSet;
using ga::CGA;
using ga::contains;
using ga::G3;
using ga::grade;
using ga::Mask;
using ga::MV;
using ga::NamedType;
using ga::set_size;
namespace cga_sets = ga::cga_sets;

// The algebras of the run-time layer.
enum class AlgebraId : std::uint8_t { cga, g3 };
inline constexpr int algebra_count = 2;

using Algebra = ::versor::ga::CGA;     // the default algebra
inline constexpr int max_blades = 32;  // 2^5 blades of CGA; G3 uses the first 8 masks

template <class A>
inline constexpr bool is_runtime_algebra = std::is_same_v<A, CGA> || std::is_same_v<A, G3>;
template <class A>
requires is_runtime_algebra<A>
inline constexpr AlgebraId algebra_id_of = std::is_same_v<A, CGA> ? AlgebraId::cga : AlgebraId::g3;

// "CGA", "G3".
[[nodiscard]] constexpr std::string_view algebra_name(AlgebraId a) noexcept {
  return a == AlgebraId::cga ? "CGA" : "G3";
}
// Every blade of the algebra.
[[nodiscard]] constexpr BladeSet algebra_blades(AlgebraId a) noexcept {
  return a == AlgebraId::cga ? CGA::all_blades : G3::all_blades;
}
[[nodiscard]] constexpr Mask pseudoscalar_mask(AlgebraId a) noexcept {
  return a == AlgebraId::cga ? CGA::pseudoscalar_mask : G3::pseudoscalar_mask;
}
[[nodiscard]] constexpr int dimension(AlgebraId a) noexcept { return a == AlgebraId::cga ? CGA::dim : G3::dim; }

namespace detail {
// Rank of every mask in canonical order, and for every mask the set of masks that come before it. The
// canonical order of G3's masks (0..7) is the restriction of CGA's, so one table serves both.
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
template <class A>
[[nodiscard]] constexpr int named_index_in(BladeSet s) noexcept {
  for (std::size_t i = 0; i < A::named.size(); ++i)
    if (A::named[i].set == s) return static_cast<int>(i);
  return -1;
}
}  // namespace detail

// Index of blade m in the canonical order of s (m must be in s), in O(1).
[[nodiscard]] constexpr int index_in(BladeSet s, Mask m) noexcept { return std::popcount(s & detail::before[m]); }

// Index of the named type of algebra a (CGA by default) with blade set s, or -1.
[[nodiscard]] constexpr int named_index_of(AlgebraId a, BladeSet s) noexcept {
  return a == AlgebraId::cga ? detail::named_index_in<CGA>(s) : detail::named_index_in<G3>(s);
}
[[nodiscard]] constexpr int named_index_of(BladeSet s) noexcept { return named_index_of(AlgebraId::cga, s); }

struct Value {
  BladeSet set = 1;       // the scalar 0 (of CGA) by default
  std::int8_t type = 0;   // named type index in `algebra`'s registry, -1 when unnamed
  std::uint8_t size = 1;  // number of coefficients = popcount(set)
  AlgebraId algebra = AlgebraId::cga;
  std::array<double, max_blades> c{};

  // All coefficients zero on the blades of s (those of the algebra).
  [[nodiscard]] static constexpr Value zero(BladeSet s, AlgebraId a = AlgebraId::cga) noexcept {
    Value v;
    v.algebra = a;
    v.set = s & algebra_blades(a);
    v.type = static_cast<std::int8_t>(named_index_of(a, v.set));
    v.size = static_cast<std::uint8_t>(std::popcount(v.set));
    return v;
  }
  [[nodiscard]] static constexpr Value scalar(double x, AlgebraId a = AlgebraId::cga) noexcept {
    Value v = zero(1, a);
    v.c[0] = x;
    return v;
  }
  [[nodiscard]] static constexpr Value blade(Mask m, double w = 1.0, AlgebraId a = AlgebraId::cga) noexcept {
    Value v = zero(BladeSet{1} << (m & 31u), a);
    if (v.size) v.c[0] = w;
    return v;
  }
  template <class A, BladeSet S>
  requires is_runtime_algebra<A>
  [[nodiscard]] static constexpr Value from(const MV<A, S, double>& x) noexcept {
    Value v = zero(S, algebra_id_of<A>);
    for (std::size_t k = 0; k < x.size; ++k) v.c[k] = x.c[k];
    return v;
  }

  // This value becomes v, copying only v's `size` coefficients (those past `size` are never read): a
  // number is copied in a few bytes, not a whole array.
  constexpr void assign(const Value& v) noexcept {
    set = v.set;
    type = v.type;
    size = v.size;
    algebra = v.algebra;
    for (int k = 0; k < v.size; ++k) c[static_cast<std::size_t>(k)] = v.c[static_cast<std::size_t>(k)];
  }

  [[nodiscard]] constexpr bool named() const noexcept { return type >= 0; }
  // Only scalar blades (or none): a number, which combines with values of every algebra.
  [[nodiscard]] constexpr bool is_scalar() const noexcept { return (set & ~BladeSet{1}) == 0; }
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
  // The same coefficients read in algebra a (the blades must be a's: callers check; a scalar always is).
  [[nodiscard]] constexpr Value in(AlgebraId a) const noexcept {
    Value v = *this;
    v.algebra = a;
    v.type = static_cast<std::int8_t>(named_index_of(a, set));
    return v;
  }
  // The compile-time type with blade set S of algebra A (CGA by default): blades of S that this value
  // lacks read as 0, blades of this value outside S are dropped.
  template <BladeSet S, class A = Algebra>
  [[nodiscard]] constexpr MV<A, S, double> to() const noexcept {
    MV<A, S, double> x;
    for (std::size_t k = 0; k < x.size; ++k) x.c[k] = get(x.blades[k]);
    return x;
  }
  // Same algebra, blades and coefficients (type follows from the set).
  [[nodiscard]] friend constexpr bool operator==(const Value& a, const Value& b) noexcept {
    if (a.set != b.set || a.algebra != b.algebra) return false;
    for (int k = 0; k < a.size; ++k)
      if (a.c[static_cast<std::size_t>(k)] != b.c[static_cast<std::size_t>(k)]) return false;
    return true;
  }
};

// True when a and b can be combined: the same algebra, or one of them a scalar.
[[nodiscard]] constexpr bool compatible(const Value& a, const Value& b) noexcept {
  return a.algebra == b.algebra || a.is_scalar() || b.is_scalar();
}

}  // namespace versor::runtime
