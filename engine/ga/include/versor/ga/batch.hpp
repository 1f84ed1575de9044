// One versor applied to many elements: the folded map is built once, then each element costs one
// small sparse matrix product, over structure-of-arrays storage that the compiler vectorises.
//
//     out_k[n] = Σ_j M_kj · in_j[n]           (M = versor_map<X>(V), only its non-zero entries)
//
// For Euclidean positions in a conformal model (x, y, z arrays), each point is lifted to
// up(x) = no + x + ½|x|² ni on the fly (the ½|x|² only when the map needs it), transformed, and
// projected back by dividing by its weight (the no coefficient); for a motor the weight does not
// depend on the point and its reciprocal is hoisted out of the loop, and a map with no ni column (a
// motor, a rotor) runs as the direct formula x ↦ Q x + d.
//
//     transform_points(motor, xs, ys, zs, n);   // in place, n points (three arrays)
//     transform_points(motor, blocks, n / 8);   // in place, blocks of 8 x, 8 y, 8 z (one stream)
#pragma once

#include <cstddef>

#include "versor/ga/multivector.hpp"
#include "versor/ga/sandwich.hpp"

namespace versor::ga {

namespace detail {
// True when row K of the map reads input J.
template <class Plan, std::size_t K, int J>
constexpr bool row_reads() noexcept {
  for (int e = Plan::tables.output_offsets[K]; e < Plan::tables.output_offsets[K + 1]; ++e)
    if (Plan::tables.entry_j[static_cast<std::size_t>(e)] == J) return true;
  return false;
}
template <class Plan, std::size_t K>
constexpr bool row_reads_only(int j) noexcept {
  for (int e = Plan::tables.output_offsets[K]; e < Plan::tables.output_offsets[K + 1]; ++e)
    if (Plan::tables.entry_j[static_cast<std::size_t>(e)] != j) return false;
  return true;
}
}  // namespace detail

// The map of a versor V on Euclidean points: the rows e1, e2, e3 and the weight row (no) of
// x ↦ V up(x) Ṽ, with 1/weight folded in when the weight does not depend on the point.
template <Multivector V>
struct PointMap {
  using A = typename V::algebra;
  using T = typename V::value_type;
  static_assert(A::null_pair && A::dim == 5, "versor: transforming points needs the 3D conformal model");
  using P = MV<A, set_of({1, 2, 4, 8, 16}), T>;
  using Plan = SandwichPlan<A, V::blade_set, P::blade_set, P::blade_set>;
  static constexpr bool needs_ni = detail::row_reads<Plan, 0, 4>() || detail::row_reads<Plan, 1, 4>() ||
                                   detail::row_reads<Plan, 2, 4>() || detail::row_reads<Plan, 3, 4>();
  static constexpr bool constant_weight = detail::row_reads_only<Plan, 3>(3);
  T a[4][5];

  explicit PointMap(const V& v) noexcept {
    const auto map = versor_map<P>(v);
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 5; ++j) {
        a[k][j] = T(0);  // M_kj, zero where structurally absent
        for (int e = Plan::tables.output_offsets[k]; e < Plan::tables.output_offsets[k + 1]; ++e)
          if (Plan::tables.entry_j[static_cast<std::size_t>(e)] == j) a[k][j] = map.m[static_cast<std::size_t>(e)];
      }
    if constexpr (constant_weight) {
      const T w0 = T(1) / a[3][3];
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 5; ++j) a[k][j] *= w0;
    }
  }

  // n points of three arrays, in place.
  VERSOR_INLINE void apply(T* __restrict x, T* __restrict y, T* __restrict z, std::size_t n) const noexcept {
    for (std::size_t i = 0; i < n; ++i) {
      const T px = x[i], py = y[i], pz = z[i];
      const T h = needs_ni ? T(0.5) * (px * px + py * py + pz * pz) : T(0);
      T ox = a[0][0] * px + a[0][1] * py + a[0][2] * pz + a[0][3];
      T oy = a[1][0] * px + a[1][1] * py + a[1][2] * pz + a[1][3];
      T oz = a[2][0] * px + a[2][1] * py + a[2][2] * pz + a[2][3];
      if constexpr (needs_ni) {
        ox += a[0][4] * h;
        oy += a[1][4] * h;
        oz += a[2][4] * h;
      }
      if constexpr (!constant_weight) {
        const T inv_w = T(1) / (a[3][0] * px + a[3][1] * py + a[3][2] * pz + a[3][3] + a[3][4] * h);
        ox *= inv_w;
        oy *= inv_w;
        oz *= inv_w;
      }
      x[i] = ox;
      y[i] = oy;
      z[i] = oz;
    }
  }
  // The same for a map of constant weight and no ni column (a motor, a rotor), written as the direct
  // formula x ↦ Q x + d: each coordinate stored as soon as it is computed, so the compiler keeps the
  // loaded inputs in registers rather than reloading them past the stores of the other arrays.
  VERSOR_INLINE void apply_rigid(T* __restrict x, T* __restrict y, T* __restrict z, std::size_t n) const noexcept {
    const T q00 = a[0][0], q01 = a[0][1], q02 = a[0][2], d0 = a[0][3];
    const T q10 = a[1][0], q11 = a[1][1], q12 = a[1][2], d1 = a[1][3];
    const T q20 = a[2][0], q21 = a[2][1], q22 = a[2][2], d2 = a[2][3];
    for (std::size_t i = 0; i < n; ++i) {
      const T px = x[i], py = y[i], pz = z[i];
      x[i] = q00 * px + q01 * py + q02 * pz + d0;
      y[i] = q10 * px + q11 * py + q12 * pz + d1;
      z[i] = q20 * px + q21 * py + q22 * pz + d2;
    }
  }
};

// Apply the versor V (a unit versor of a 3D conformal model, e.g. a motor, dilator or boost) to n
// Euclidean points stored as three arrays, in place.
template <Multivector V>
void transform_points(const V& v, typename V::value_type* __restrict x, typename V::value_type* __restrict y,
                      typename V::value_type* __restrict z, std::size_t n) noexcept {
  const PointMap<V> map(v);
  if constexpr (PointMap<V>::constant_weight && !PointMap<V>::needs_ni)
    map.apply_rigid(x, y, z, n);
  else
    map.apply(x, y, z, n);
}

// Points stored as blocks of eight x, eight y and eight z (structure of arrays inside one stream).
template <class T>
struct alignas(64) PointBlock {
  static constexpr std::size_t lanes = 8;
  T x[lanes], y[lanes], z[lanes];
};

// Apply V to `count` blocks of points in place (the same map, built once).
template <Multivector V>
void transform_points(const V& v, PointBlock<typename V::value_type>* __restrict blocks, std::size_t count) noexcept {
  const PointMap<V> map(v);
  constexpr std::size_t lanes = PointBlock<typename V::value_type>::lanes;
  for (std::size_t b = 0; b < count; ++b)
    if constexpr (PointMap<V>::constant_weight && !PointMap<V>::needs_ni)
      map.apply_rigid(blocks[b].x, blocks[b].y, blocks[b].z, lanes);
    else
      map.apply(blocks[b].x, blocks[b].y, blocks[b].z, lanes);
}

}  // namespace versor::ga
