// Product plans: for two blade sets and a product, the result blade set and, for every output
// coefficient, the list of (left index, right index, weight) terms — all computed at compile time.
//
//     (A ∘ B)_k = Σ_t w_t · a[i_t] · b[j_t]     over the terms t of output k
//
// Every product is a grade selection of the geometric product of the stored blades (which in a null
// basis may have up to four terms, metric.hpp):
//     geometric  AB                          outer        ⟨AB⟩_{a+b}
//     left contraction  ⟨AB⟩_{b−a} (a ≤ b)   right contraction  ⟨AB⟩_{a−b} (a ≥ b)
//     scalar  ⟨AB⟩_0                         Hestenes inner  ⟨AB⟩_{|a−b|}, zero if a or b is 0
//     commutator  ½(AB − BA)
// Terms with the same (i, j) that cancel are dropped, and so are outputs with no terms (structural
// zeros), so the result set is exactly the blades that can be non-zero.
#pragma once

#include <array>
#include <cstddef>

#include "versor/ga/blade.hpp"
#include "versor/ga/metric.hpp"

namespace versor::ga {

enum class Product { geometric, outer, left_contraction, right_contraction, scalar, hestenes, commutator };

// The product (of kind P) of stored blades a and b: at most four blades.
template <Algebra A, Product P>
[[nodiscard]] constexpr BladeSum blade_product(Mask a, Mask b) noexcept {
  const int ga = grade(a), gb = grade(b);
  const int gap = ga > gb ? ga - gb : gb - ga;
  if constexpr (P == Product::commutator) {
    BladeSum s;
    const BladeSum& ab = A::product(a, b);
    const BladeSum& ba = A::product(b, a);
    for (int t = 0; t < ab.count; ++t) s.add(ab.terms[t].blade, 0.5 * ab.terms[t].weight);
    for (int t = 0; t < ba.count; ++t) s.add(ba.terms[t].blade, -0.5 * ba.terms[t].weight);
    s.prune();
    return s;
  } else {
    BladeSum s;
    const BladeSum& ab = A::product(a, b);
    for (int t = 0; t < ab.count; ++t) {
      const int go = grade(ab.terms[t].blade);
      const bool keep = P == Product::geometric || (P == Product::outer && go == ga + gb) ||
                        (P == Product::left_contraction && ga <= gb && go == gb - ga) ||
                        (P == Product::right_contraction && ga >= gb && go == ga - gb) ||
                        (P == Product::scalar && go == 0) ||
                        (P == Product::hestenes && ga != 0 && gb != 0 && go == gap);
      if (keep) s.add(ab.terms[t].blade, ab.terms[t].weight);
    }
    return s;
  }
}

struct PlanTerm {
  int i = 0;  // index into the left operand
  int j = 0;  // index into the right operand
  double w = 0;
};

// The blades the product can reach, and how many terms it has.
struct PlanShape {
  BladeSet result = 0;
  int terms = 0;
};

template <Algebra A, Product P, BladeSet SA, BladeSet SB, BladeSet Keep>
[[nodiscard]] constexpr PlanShape plan_shape() noexcept {
  constexpr auto la = blade_list<SA>();
  constexpr auto lb = blade_list<SB>();
  PlanShape shape;
  for (Mask a : la)
    for (Mask b : lb) {
      const BladeSum s = blade_product<A, P>(a, b);
      for (int t = 0; t < s.count; ++t)
        if (contains(Keep, s.terms[t].blade)) {
          shape.result |= BladeSet{1} << s.terms[t].blade;
          ++shape.terms;
        }
    }
  return shape;
}

// Keep restricts the outputs computed (e.g. to the blades a sandwich keeps).
template <Algebra A, Product P, BladeSet SA, BladeSet SB, BladeSet Keep = ~BladeSet{0}>
struct ProductPlan {
  static constexpr PlanShape shape = plan_shape<A, P, SA, SB, Keep>();
  static constexpr BladeSet result = shape.result;
  static constexpr std::size_t outputs = static_cast<std::size_t>(set_size(result));
  // terms grouped by output, in the canonical order of the result; offsets[k] .. offsets[k+1]
  static constexpr auto tables = [] {
    struct Tables {
      std::array<PlanTerm, static_cast<std::size_t>(shape.terms)> terms{};
      std::array<int, outputs + 1> offsets{};
    } t{};
    constexpr auto la = blade_list<SA>();
    constexpr auto lb = blade_list<SB>();
    constexpr auto index = index_table<result>();
    std::array<int, outputs + 1> cursor{};
    for (std::size_t i = 0; i < la.size(); ++i)  // count per output
      for (std::size_t j = 0; j < lb.size(); ++j) {
        const BladeSum s = blade_product<A, P>(la[i], lb[j]);
        for (int q = 0; q < s.count; ++q)
          if (contains(Keep, s.terms[q].blade)) ++cursor[static_cast<std::size_t>(index[s.terms[q].blade]) + 1];
      }
    for (std::size_t k = 0; k < outputs; ++k) cursor[k + 1] += cursor[k];
    t.offsets = cursor;
    for (std::size_t i = 0; i < la.size(); ++i)  // fill, in (i, j) order within each output
      for (std::size_t j = 0; j < lb.size(); ++j) {
        const BladeSum s = blade_product<A, P>(la[i], lb[j]);
        for (int q = 0; q < s.count; ++q)
          if (contains(Keep, s.terms[q].blade)) {
            const auto k = static_cast<std::size_t>(index[s.terms[q].blade]);
            t.terms[static_cast<std::size_t>(cursor[k]++)] = {static_cast<int>(i), static_cast<int>(j),
                                                              s.terms[q].weight};
          }
      }
    return t;
  }();
};

// w · x for the weight w of term I of a table (a compile-time constant), with the multiplications by
// ±1 written away. (The weight is read here rather than passed as a `double` template argument, which
// older compilers, e.g. clang 14, do not accept.)
template <class Table, int I, class T>
[[nodiscard]] VERSOR_INLINE constexpr T weighted(T x) noexcept {
  constexpr double w = Table::tables.terms[static_cast<std::size_t>(I)].w;
  if constexpr (w == 1.0)
    return x;
  else if constexpr (w == -1.0)
    return -x;
  else
    return static_cast<T>(w) * x;
}

// Output coefficient K of a planned product: a straight-line sum of products.
template <class Plan, std::size_t K, class T, std::size_t NA, std::size_t NB>
[[nodiscard]] VERSOR_INLINE constexpr T plan_output(const std::array<T, NA>& a, const std::array<T, NB>& b) noexcept {
  constexpr int begin = Plan::tables.offsets[K];
  constexpr int count = Plan::tables.offsets[K + 1] - begin;
  return [&]<std::size_t... t>(std::index_sequence<t...>) VERSOR_INLINE_LAMBDA {
    return (... + weighted<Plan, begin + static_cast<int>(t)>(a[Plan::tables.terms[begin + t].i] *
                                                              b[Plan::tables.terms[begin + t].j]));
  }
  (std::make_index_sequence<static_cast<std::size_t>(count)>{});
}

template <class Plan, class T, std::size_t NA, std::size_t NB>
[[nodiscard]] VERSOR_INLINE constexpr std::array<T, Plan::outputs> apply_plan(const std::array<T, NA>& a,
                                                                              const std::array<T, NB>& b) noexcept {
  return [&]<std::size_t... K>(std::index_sequence<K...>) VERSOR_INLINE_LAMBDA {
    return std::array<T, Plan::outputs>{plan_output<Plan, K>(a, b)...};
  }
  (std::make_index_sequence<Plan::outputs>{});
}

}  // namespace versor::ga
