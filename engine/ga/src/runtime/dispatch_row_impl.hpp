// The definition of the dispatch table's rows (see dispatch_rows.hpp): one specialised kernel per pair.
//
//     kernel<P, SA, SB>(a, b, out):  out[k] = Σ_t w_t a[i_t] b[j_t]   (the engine's apply_plan)
//
// Included only by the dispatch_<op>_<k>.cpp files, each of which instantiates a few rows:
//     template struct versor::ga::runtime::detail::Row<0, 3>;   // geometric products of Pnt
#pragma once

#include <utility>

#include "dispatch_rows.hpp"

namespace versor::ga::runtime::detail {

// Term I of a plan, w · a[i] · b[j], with the multiplications by ±1 written away; and output K, read
// straight from the operands' coefficient arrays (the engine's plan_output on pointers: no copies).
template <class Plan, int I>
[[gnu::always_inline]] inline double term(const double* a, const double* b) noexcept {
  constexpr PlanTerm t = Plan::tables.terms[static_cast<std::size_t>(I)];
  const double x = a[t.i] * b[t.j];
  if constexpr (t.w == 1.0) return x;
  else if constexpr (t.w == -1.0) return -x;
  else return t.w * x;
}
template <class Plan, std::size_t K>
[[gnu::always_inline]] inline double output(const double* a, const double* b) noexcept {
  constexpr int begin = Plan::tables.offsets[K];
  constexpr int count = Plan::tables.offsets[K + 1] - begin;
  return [&]<std::size_t... t>(std::index_sequence<t...>) {
    return (... + term<Plan, begin + static_cast<int>(t)>(a, b));
  }(std::make_index_sequence<static_cast<std::size_t>(count)>{});
}

template <Product P, BladeSet SA, BladeSet SB>
void kernel(const double* a, const double* b, double* out) noexcept {
  using Plan = ProductPlan<Algebra, P, SA, SB>;
  // All outputs are computed before any is stored: out may alias a or b.
  if constexpr (Plan::outputs > 0) {
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      const double r[Plan::outputs] = {output<Plan, K>(a, b)...};
      ((out[K] = r[K]), ...);
    }(std::make_index_sequence<Plan::outputs>{});
  } else {
    (void)a, (void)b, (void)out;
  }
}

template <int Op, int L, int R>
[[nodiscard]] constexpr BinaryEntry make_entry() noexcept {
  constexpr Product P = product_of(static_cast<BinaryOp>(Op));
  constexpr BladeSet SA = type_set(L), SB = type_set(R);
  using Plan = ProductPlan<Algebra, P, SA, SB>;
  return {&kernel<P, SA, SB>, Plan::result, static_cast<std::int8_t>(named_index_of(Plan::result)),
          static_cast<std::uint8_t>(Plan::outputs)};
}

template <int Op, int L>
const std::array<BinaryEntry, type_count> Row<Op, L>::entries = []<std::size_t... R>(std::index_sequence<R...>) {
  return std::array<BinaryEntry, type_count>{make_entry<Op, L, static_cast<int>(R)>()...};
}(std::make_index_sequence<type_count>{});

}  // namespace versor::ga::runtime::detail
