// The sandwich V X Ṽ, folded at compile time into the linear map it is.
//
// For a fixed versor V the sandwich is linear in X:   (V X Ṽ)_k = Σ_j M_kj(V) x_j,
// and every matrix entry is a quadratic form in V:    M_kj(V) = Σ_{i ≤ l} w_kjil v_i v_l.
// The weights w are found at compile time from the Cayley table (v_i x_j ṽ_l + v_l x_j ṽ_i for
// i < l), entries that cancel structurally vanish (e.g. the e123 part of R v R̃), and the code is:
// the products v_i v_l that are needed, then the needed entries M_kj, then x ↦ M x. A motor on a
// point is thus ~30 pair products, the matrix and a 4×5 product — not two general products.
// Where the two-step form (V X) Ṽ with only the wanted outputs needs fewer operations (small
// versors on big elements), that form is used instead; the choice is made by counting, at compile
// time.
//
//     Pnt q = p.spin(motor);                 // motor p motor~, a Pnt
//     auto map = versor_map<Pnt>(motor);     // the 5×5 map once, then
//     Pnt r = map(p);                        // per point: one small matrix product
//     auto full = sandwich(motor, p);        // every blade the sandwich can reach
#pragma once

#include <array>
#include <cstddef>

#include "versor/ga/algebras.hpp"
#include "versor/ga/lanes.hpp"
#include "versor/ga/linear.hpp"
#include "versor/ga/multivector.hpp"
#include "versor/ga/plan.hpp"
#include "versor/ga/products.hpp"

namespace versor::ga {

// The blades of v_i x_j ṽ_l + (i ≠ l ? v_l x_j ṽ_i : 0) for basis blades bi, bj, bl: their Euclidean
// part is fixed by XOR, so at most the four null-plane variants (a BladeSum) occur.
template <Algebra A>
[[nodiscard]] constexpr BladeSum sandwich_sum(Mask bi, Mask bj, Mask bl) noexcept {
  BladeSum out;
  auto triple = [&](Mask a, Mask x, Mask b) {
    const double rev = reverse_sign(grade(b));
    const BladeSum& ax = A::product(a, x);
    for (int t = 0; t < ax.count; ++t) {
      const BladeSum& axb = A::product(ax.terms[t].blade, b);
      for (int u = 0; u < axb.count; ++u) out.add(axb.terms[u].blade, rev * ax.terms[t].weight * axb.terms[u].weight);
    }
  };
  triple(bi, bj, bl);
  if (bi != bl) triple(bl, bj, bi);
  out.prune();
  return out;
}

struct SandwichShape {
  BladeSet result = 0;
  int pairs = 0;    // distinct products v_i v_l used
  int entries = 0;  // non-zero matrix entries M_kj
  int terms = 0;    // (entry, pair, weight) terms
};

// Which outputs, matrix entries (out, j) and pairs (i, l) the sandwich reaches, and terms per entry.
struct SandwichCounts {
  std::array<int, 64 * 64> entry_terms{};  // [out * 64 + j]
  std::array<bool, 64 * 64> pair_used{};   // [i * 64 + l]
};
template <Algebra A, BladeSet SV, BladeSet SX, BladeSet Keep>
[[nodiscard]] constexpr SandwichCounts sandwich_counts() noexcept {
  constexpr auto lv = blade_list<SV>();
  constexpr auto lx = blade_list<SX>();
  SandwichCounts c;
  for (std::size_t j = 0; j < lx.size(); ++j)
    for (std::size_t i = 0; i < lv.size(); ++i)
      for (std::size_t l = i; l < lv.size(); ++l) {
        const BladeSum s = sandwich_sum<A>(lv[i], lx[j], lv[l]);
        for (int t = 0; t < s.count; ++t)
          if (contains(Keep, s.terms[t].blade)) {
            ++c.entry_terms[s.terms[t].blade * 64 + j];
            c.pair_used[i * 64 + l] = true;
          }
      }
  return c;
}

template <Algebra A, BladeSet SV, BladeSet SX, BladeSet Keep>
[[nodiscard]] constexpr SandwichShape sandwich_shape() noexcept {
  const SandwichCounts c = sandwich_counts<A, SV, SX, Keep>();
  SandwichShape s;
  for (Mask out = 0; out < 64; ++out)
    for (std::size_t j = 0; j < 64; ++j)
      if (const int n = c.entry_terms[out * 64 + j]; n > 0) {
        s.result |= BladeSet{1} << out;
        ++s.entries;
        s.terms += n;
      }
  for (bool used : c.pair_used) s.pairs += used ? 1 : 0;
  return s;
}

template <Algebra A, BladeSet SV, BladeSet SX, BladeSet Keep>
struct SandwichPlan {
  static constexpr SandwichShape shape = sandwich_shape<A, SV, SX, Keep>();
  static constexpr BladeSet result = shape.result;
  static constexpr std::size_t outputs = static_cast<std::size_t>(set_size(result));
  static constexpr std::size_t pairs = static_cast<std::size_t>(shape.pairs);
  static constexpr std::size_t entries = static_cast<std::size_t>(shape.entries);

  struct PairTerm {
    int pair = 0;
    double w = 0;
  };
  struct Tables {
    std::array<int, pairs> pair_i{}, pair_l{};     // v index of each pair
    std::array<int, entries> entry_j{};            // x index of each entry
    std::array<int, entries + 1> entry_offsets{};  // its pair terms
    std::array<PairTerm, static_cast<std::size_t>(shape.terms)> terms{};
    std::array<int, outputs + 1> output_offsets{};  // entries of each output
  };
  // Entries ordered by output (canonical order) then j; terms within an entry by (i, l).
  static constexpr Tables tables = [] {
    constexpr auto lv = blade_list<SV>();
    constexpr auto lx = blade_list<SX>();
    constexpr auto lr = blade_list<result>();
    const SandwichCounts c = sandwich_counts<A, SV, SX, Keep>();
    Tables t{};
    std::array<int, 64 * 64> pair_of{};
    int np = 0;
    for (std::size_t q = 0; q < 64 * 64; ++q) {
      pair_of[q] = c.pair_used[q] ? np : -1;
      if (c.pair_used[q]) {
        t.pair_i[static_cast<std::size_t>(np)] = static_cast<int>(q / 64);
        t.pair_l[static_cast<std::size_t>(np)] = static_cast<int>(q % 64);
        ++np;
      }
    }
    std::array<int, 64 * 64> entry_of{};
    std::array<int, entries + 1> cursor{};
    int ne = 0, nt = 0;
    for (std::size_t k = 0; k < outputs; ++k) {
      t.output_offsets[k] = ne;
      for (std::size_t j = 0; j < 64; ++j)
        if (const int n = c.entry_terms[lr[k] * 64 + j]; n > 0) {
          entry_of[lr[k] * 64 + j] = ne;
          t.entry_j[static_cast<std::size_t>(ne)] = static_cast<int>(j);
          t.entry_offsets[static_cast<std::size_t>(ne)] = nt;
          cursor[static_cast<std::size_t>(ne)] = nt;
          ++ne;
          nt += n;
        }
    }
    t.entry_offsets[entries] = nt;
    t.output_offsets[outputs] = ne;
    for (std::size_t j = 0; j < lx.size(); ++j)
      for (std::size_t i = 0; i < lv.size(); ++i)
        for (std::size_t l = i; l < lv.size(); ++l) {
          const BladeSum s = sandwich_sum<A>(lv[i], lx[j], lv[l]);
          for (int u = 0; u < s.count; ++u)
            if (contains(Keep, s.terms[u].blade)) {
              const int e = entry_of[s.terms[u].blade * 64 + j];
              t.terms[static_cast<std::size_t>(cursor[static_cast<std::size_t>(e)]++)] = {pair_of[i * 64 + l],
                                                                                          s.terms[u].weight};
            }
        }
    return t;
  }();

  // Operation counts of the folded form and of the two-step form (V X) Ṽ.
  static constexpr int folded_cost = static_cast<int>(pairs) + 2 * shape.terms + 2 * static_cast<int>(entries);
  using First = ProductPlan<A, Product::geometric, SV, SX>;
  using Second = ProductPlan<A, Product::geometric, First::result, SV, result>;
  static constexpr int two_step_cost = 2 * (First::shape.terms + Second::shape.terms);
};

// The linear map X ↦ V X Ṽ for one versor V: the non-zero entries of its matrix.
template <class Plan, class In, class Out>
struct VersorMap {
  using value_type = typename In::value_type;
  std::array<value_type, Plan::entries> m{};

  // Out = M · in: one multiply-add per structurally non-zero entry.
  [[nodiscard]] VERSOR_INLINE constexpr Out operator()(const In& x) const noexcept {
    return Out([&]<std::size_t... K>(std::index_sequence<K...>) VERSOR_INLINE_LAMBDA {
      return std::array<value_type, Out::size>{row<K>(x)...};
    }(std::make_index_sequence<Out::size>{}));
  }

 private:
  template <std::size_t K>
  [[nodiscard]] VERSOR_INLINE constexpr value_type row(const In& x) const noexcept {
    constexpr int begin = Plan::tables.output_offsets[K];
    constexpr int count = Plan::tables.output_offsets[K + 1] - begin;
    if constexpr (count == 0) {
      return value_type(0);
    } else {
      return [&]<std::size_t... e>(std::index_sequence<e...>) VERSOR_INLINE_LAMBDA {
        return (... + (m[begin + e] * x.c[Plan::tables.entry_j[begin + e]]));
      }
      (std::make_index_sequence<static_cast<std::size_t>(count)>{});
    }
  }
};

namespace detail {
template <class Plan, std::size_t E, class T, std::size_t N>
[[nodiscard]] VERSOR_INLINE constexpr T entry(const std::array<T, N>& p) noexcept {
  constexpr int begin = Plan::tables.entry_offsets[E];
  constexpr int count = Plan::tables.entry_offsets[E + 1] - begin;
  return [&]<std::size_t... t>(std::index_sequence<t...>) VERSOR_INLINE_LAMBDA {
    return (... + weighted<Plan, begin + static_cast<int>(t)>(p[Plan::tables.terms[begin + t].pair]));
  }
  (std::make_index_sequence<static_cast<std::size_t>(count)>{});
}

template <class Plan, class V>
[[nodiscard]] VERSOR_INLINE constexpr auto versor_matrix(const V& v) noexcept {
  using T = typename V::value_type;
  const auto p = [&]<std::size_t... q>(std::index_sequence<q...>) VERSOR_INLINE_LAMBDA {
    return std::array<T, Plan::pairs>{(v.c[Plan::tables.pair_i[q]] * v.c[Plan::tables.pair_l[q]])...};
  }
  (std::make_index_sequence<Plan::pairs>{});
  return [&]<std::size_t... e>(std::index_sequence<e...>) VERSOR_INLINE_LAMBDA { return std::array<T, Plan::entries>{entry<Plan, e>(p)...}; }
  (std::make_index_sequence<Plan::entries>{});
}
// V X Ṽ restricted to the blades Keep, by whichever form costs fewer operations.
template <BladeSet Keep, Multivector V, Multivector X>
[[nodiscard]] VERSOR_INLINE constexpr auto sandwich_keep(const V& v, const X& x) noexcept {
  check_compatible<V, X>();
  using A = typename V::algebra;
  using Plan = SandwichPlan<A, V::blade_set, X::blade_set, Keep>;
  using Out = rebind<X, Plan::result>;
  if constexpr (Plan::folded_cost <= Plan::two_step_cost) {
    return VersorMap<Plan, X, Out>{versor_matrix<Plan>(v)}(x);
  } else {
    const auto vx = apply_plan<typename Plan::First>(v.c, x.c);
    return Out(apply_plan<typename Plan::Second>(vx, (~v).c));
  }
}
// A unit motor on a point of the 3D conformal model, factored as M = T R (thesis §4.7). With the
// rotor part R = s + B (B = b12 e12 + b13 e13 + b23 e23, β = (b23, −b13, b12) so that B⌊x = x × β),
// the translator T = M R̃ = 1 + τ_i e_i∧ni, τ = s t + t × β + q β (t, q the e_i∞ and e123∞ parts of M),
// and the translation d = −2τ, a point or dual sphere P = w no + x + h ni goes to
//     y = R x R̃ = x + 2s (x × β) + 2 ((x × β) × β)          (unit R: s² + |β|² = 1)
//       = Q x,  Q e_j = (1 − 2|β|²) e_j + 2s (e_j × β) + 2 β_j β
//     M P M̃ = w no + (y − 2wτ) + (h − 2 τ·y + 2w|τ|²) ni,
// computed four lanes at a time where AVX is there: the columns of Q and −2τ come from the motor
// alone, so a point costs four broadcasts and four multiply-adds (y − 2wτ, lane 3 = w), which keeps a
// chain of motions on one point short (it assumes M M̃ = 1, as spin does).
template <Multivector X, Multivector V>
inline constexpr bool is_motor_on_point =
    std::is_same_v<typename X::algebra, CGA>&& X::blade_set == cga_sets::Pnt&& V::blade_set == cga_sets::Mot;

#if VERSOR_LANES
template <Multivector X, Multivector V>
[[nodiscard]] VERSOR_INLINE X motor_on_point(const X& p, const V& m) noexcept {
  using T = typename X::value_type;
  using L = lanes::L4<T>;
  const T s = m.c[0], q = m.c[7], h = p.c[4];
  const L rotor = lanes::load<L>(m.c.data());  // s b12 b13 b23
  const L beta = __builtin_shufflevector(rotor, rotor, 3, 2, 1, 0) * L{T(1), T(-1), T(1), T(0)};
  const L t = lanes::load<L>(m.c.data() + 4);  // t1 t2 t3 q
  const L tau = s * t + lanes::cross3(t, beta) + q * beta;  // lane 3: sq
  // Q's columns (lane 3: 0) from v = (2sβ, 1 − 2|β|² = 2s² − 1): k e_j + 2s e_j × β is a signed
  // shuffle of v and −2sβ
  const T k = T(2) * s * s - T(1);
  const L sb = (T(2) * s) * beta;                                     // lane 3: 0
  const L v = __builtin_shufflevector(sb, L{k, k, k, k}, 0, 1, 2, 4);  // a blend, not an insert
  const L nv = -sb;                                                    // lane 3 (−0) gives Q's zeros
  const L two_beta = T(2) * beta;
  const L q0 = two_beta[0] * beta + __builtin_shufflevector(v, nv, 3, 6, 1, 7);  // ( k, −2sβ₂,  2sβ₁, 0)
  const L q1 = two_beta[1] * beta + __builtin_shufflevector(v, nv, 2, 3, 4, 7);  // ( 2sβ₂,  k, −2sβ₀, 0)
  const L q2 = two_beta[2] * beta + __builtin_shufflevector(v, nv, 5, 0, 3, 7);  // (−2sβ₁, 2sβ₀,  k, 0)
  const L ones{T(1), T(1), T(1), T(1)};
  const L minus_two_tau = __builtin_shufflevector(T(-2) * tau, ones, 0, 1, 2, 4);  // lane 3: 1, the result's w
  const L x = lanes::load<L>(p.c.data());  // x1 x2 x3 w
  const L out = (x[0] * q0 + x[3] * minus_two_tau) + (x[1] * q1 + x[2] * q2);  // y − 2wτ, two levels deep
  X r;
  lanes::store(r.c.data(), out);
  // h − 2τ·y + 2w|τ|² = h − 2τ·(y − wτ), and y − wτ = out + wτ: one dot product
  r.c[4] = h - T(2) * lanes::dot3<T>(tau, out + x[3] * tau);
  return r;
}
#else
// Without AVX the same factoring in scalars: Q's entries and τ from the motor alone, then y − 2wτ = Q x − 2wτ
// (three products deep per coordinate), so in a chain of motions only that part waits on the point.
template <Multivector X, Multivector V>
[[nodiscard]] VERSOR_INLINE X motor_on_point(const X& p, const V& m) noexcept {
  using T = typename X::value_type;
  const T s = m.c[0], q = m.c[7], w = p.c[3], h = p.c[4];
  const T b0 = m.c[3], b1 = -m.c[2], b2 = m.c[1];  // β
  const T t0 = m.c[4], t1 = m.c[5], t2 = m.c[6];
  const T u0 = s * t0 + (t1 * b2 - t2 * b1) + q * b0;  // τ
  const T u1 = s * t1 + (t2 * b0 - t0 * b2) + q * b1;
  const T u2 = s * t2 + (t0 * b1 - t1 * b0) + q * b2;
  // Q e_j = k e_j + 2s (e_j × β) + 2 β_j β, k = 2s² − 1
  const T k = T(2) * s * s - T(1), s0 = T(2) * s * b0, s1 = T(2) * s * b1, s2 = T(2) * s * b2;
  const T d0 = T(2) * b0, d1 = T(2) * b1, d2 = T(2) * b2;
  const T q00 = d0 * b0 + k, q01 = d1 * b0 + s2, q02 = d2 * b0 - s1;
  const T q10 = d0 * b1 - s2, q11 = d1 * b1 + k, q12 = d2 * b1 + s0;
  const T q20 = d0 * b2 + s1, q21 = d1 * b2 - s0, q22 = d2 * b2 + k;
  const T x0 = p.c[0], x1 = p.c[1], x2 = p.c[2];
  const T y0 = (x0 * q00 - T(2) * w * u0) + (x1 * q01 + x2 * q02);  // y − 2wτ, as the four-lane form
  const T y1 = (x0 * q10 - T(2) * w * u1) + (x1 * q11 + x2 * q12);
  const T y2 = (x0 * q20 - T(2) * w * u2) + (x1 * q21 + x2 * q22);
  // h − 2τ·y + 2w|τ|² = h − 2τ·(y − 2wτ + wτ)
  const T ty = u0 * (y0 + w * u0) + u1 * (y1 + w * u1) + u2 * (y2 + w * u2);
  return X(y0, y1, y2, w, h - T(2) * ty);
}
#endif
}  // namespace detail

// V X Ṽ with every blade it can reach (the general form; V need not be unit).
template <Multivector V, Multivector X>
[[nodiscard]] VERSOR_INLINE constexpr auto sandwich(const V& v, const X& x) noexcept {
  return detail::sandwich_keep<~BladeSet{0}>(v, x);
}

// The map X ↦ V X Ṽ onto X's own type, built once for applying one versor to many elements.
template <Multivector X, Multivector V>
[[nodiscard]] VERSOR_INLINE constexpr auto versor_map(const V& v) noexcept {
  check_compatible<V, X>();
  using Plan = SandwichPlan<typename V::algebra, V::blade_set, X::blade_set, X::blade_set>;
  return VersorMap<Plan, X, X>{detail::versor_matrix<Plan>(v)};
}

// Spin (thesis Op::sp): v a ṽ for a unit versor v, in a's type. For a unit versor the blades outside
// a's type vanish; sandwich() keeps them for anything else.
template <Multivector X, Multivector V>
[[nodiscard]] VERSOR_INLINE constexpr X spin(const X& a, const V& v) noexcept {
  if constexpr (detail::is_motor_on_point<X, V>)
    return detail::motor_on_point(a, v);
  else
    return X(detail::sandwich_keep<X::blade_set>(v, a));
}

// Reflect (thesis Op::re): v â ṽ for a unit versor v (v ṽ = ±1), in a's type. In a unit vector n
// (n² = 1) this is the reflection −n a n of a vector, the inversion of a point in a unit dual sphere.
template <Multivector X, Multivector V>
[[nodiscard]] VERSOR_INLINE constexpr X reflect(const X& a, const V& v) noexcept {
  return X(detail::sandwich_keep<X::blade_set>(v, involute(a)));
}

template <Algebra A, BladeSet S, class T>
template <class V>
VERSOR_INLINE constexpr MV<A, S, T> MV<A, S, T>::spin(const V& versor) const noexcept {
  return ga::spin(*this, versor);
}
template <Algebra A, BladeSet S, class T>
template <class V>
VERSOR_INLINE constexpr MV<A, S, T> MV<A, S, T>::reflect(const V& versor) const noexcept {
  return ga::reflect(*this, versor);
}

}  // namespace versor::ga
