// The hot products against their straight-line scalar baselines (baselines.hpp, generated from the
// reference model by baseline_gen) in three shapes: values each on its own 64-byte line ("Aligned"),
// a std::vector of the type ("Vector"; the baseline's values are plain double arrays, 8-byte
// aligned), and a dependent chain whose next input is the last result ("Chain": latency). Motor on
// point is also timed against its direct formula (direct.hpp). The summary prints each ratio.
//
// Every baseline is first checked against the engine on all its inputs (relative 1e-12); a mismatch
// fails the benchmark with an error, so a ratio is never of two different computations.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include "../common/inputs.hpp"
#include "baselines.hpp"
#include "cga_inputs.hpp"
#include "direct.hpp"

namespace {
using namespace versor::cga;
constexpr std::size_t kN = 1024;  // inputs, a power of two, cycled
constexpr std::size_t kMask = kN - 1;

template <class X>
struct alignas(64) Slot {
  X x;
};
template <std::size_t N>
using Raw = std::array<double, N>;
template <std::size_t N>
struct alignas(64) RawSlot {
  Raw<N> x;
};

// --- the cases: inputs, the engine's operation, the baseline (both inlined into the timing loop), and how
// a chain feeds its result back
// Chain: products feed the result in as the left operand, sandwiches as the element; `mix` 0 feeds it
// back whole, else the next operand is the next input plus mix times the result's coefficients from
// `fed` on (for Par × Par, whose result is not a Par and whose size would drift).
struct MotMulMot {
  static constexpr double mix = 0;
  static constexpr std::size_t fed = 0;
  using L = Mot;
  using R = Mot;
  static constexpr bool feeds_left = true;
  static std::vector<L> left() { return ga_bench::random_motors(1, kN); }
  static std::vector<R> right() { return ga_bench::random_motors(2, kN); }
  [[gnu::always_inline]] static auto engine(const L& a, const R& b) { return a * b; }
  [[gnu::always_inline]] static void base(const double* a, const double* b, double* c) { baseline::mot_mul_mot(a, b, c); }
};
struct RotMulRot {
  static constexpr double mix = 0;
  static constexpr std::size_t fed = 0;
  using L = Rot;
  using R = Rot;
  static constexpr bool feeds_left = true;
  static std::vector<L> left() { return ga_bench::random_rotors(1, kN); }
  static std::vector<R> right() { return ga_bench::random_rotors(2, kN); }
  [[gnu::always_inline]] static auto engine(const L& a, const R& b) { return a * b; }
  [[gnu::always_inline]] static void base(const double* a, const double* b, double* c) { baseline::rot_mul_rot(a, b, c); }
};
// Par × Par is an even multivector, not a Par: its chain adds 1/1000 of the result's grade-2 part
// (coefficients 1 to 10) to the next input, which keeps the values near unit size.
struct ParMulPar {
  static constexpr double mix = 1e-3;
  static constexpr std::size_t fed = 1;
  using L = Par;
  using R = Par;
  static constexpr bool feeds_left = true;
  static std::vector<Par> unit(unsigned seed) {
    auto v = versor::bench::random_values<Par>(seed, kN);
    for (auto& p : v) {
      double n = 0;
      for (double c : p.c) n += c * c;
      for (double& c : p.c) c /= std::sqrt(n);
    }
    return v;
  }
  static std::vector<L> left() { return unit(1); }
  static std::vector<R> right() { return unit(2); }
  [[gnu::always_inline]] static auto engine(const L& a, const R& b) { return a * b; }
  [[gnu::always_inline]] static void base(const double* a, const double* b, double* c) { baseline::par_mul_par(a, b, c); }
};
struct RotorOnVector {
  static constexpr double mix = 0;
  static constexpr std::size_t fed = 0;
  using L = Rot;
  using R = Vec;
  static constexpr bool feeds_left = false;
  static std::vector<L> left() { return ga_bench::random_rotors(1, kN); }
  static std::vector<R> right() { return versor::bench::random_values<Vec>(2, kN); }
  [[gnu::always_inline]] static auto engine(const L& r, const R& v) { return v.spin(r); }
  [[gnu::always_inline]] static void base(const double* r, const double* v, double* c) { baseline::rot_on_vec(r, v, c); }
};
struct MotorOnPoint {
  static constexpr double mix = 0;
  static constexpr std::size_t fed = 0;
  using L = Mot;
  using R = Pnt;
  static constexpr bool feeds_left = false;
  static std::vector<L> left() { return ga_bench::random_motors(1, kN); }
  static std::vector<R> right() { return ga_bench::random_points(2, kN); }
  [[gnu::always_inline]] static auto engine(const L& m, const R& p) { return p.spin(m); }
  [[gnu::always_inline]] static void base(const double* m, const double* p, double* c) { baseline::mot_on_pnt(m, p, c); }
};
// The same operation by the direct formula (M = T R, direct.hpp) in place of the generated baseline.
struct MotorOnPointDirect : MotorOnPoint {
  [[gnu::always_inline]] static void base(const double* m, const double* p, double* c) { direct::motor_on_point(m, p, c); }
};

template <class C>
using Out = decltype(C::engine(std::declval<typename C::L>(), std::declval<typename C::R>()));

template <class X>
Raw<X::size> raw(const X& x) {
  Raw<X::size> r;
  std::copy(x.c.begin(), x.c.end(), r.begin());
  return r;
}

// The baseline's results equal the engine's on every input, else the benchmark reports an error.
template <class C>
bool agrees(benchmark::State& s) {
  const auto a = C::left();
  const auto b = C::right();
  for (std::size_t i = 0; i < kN; ++i) {
    const auto e = C::engine(a[i], b[i]);
    double c[Out<C>::size];
    C::base(raw(a[i]).data(), raw(b[i]).data(), c);
    for (std::size_t k = 0; k < Out<C>::size; ++k)
      if (std::abs(c[k] - e.c[k]) > 1e-12 * (1 + std::abs(e.c[k]))) {
        s.SkipWithError("the baseline does not compute what the engine computes");
        return false;
      }
  }
  return true;
}

// --- the engine in three shapes ----------------------------------------------------------------
template <class C>
void engine_aligned(benchmark::State& s) {
  std::vector<Slot<typename C::L>> a(kN);
  std::vector<Slot<typename C::R>> b(kN);
  const auto va = C::left(), vb = C::right();
  for (std::size_t i = 0; i < kN; ++i) a[i].x = va[i], b[i].x = vb[i];
  std::size_t i = 0;
  for (auto _ : s) {
    auto r = C::engine(a[i].x, b[i].x);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
}
template <class C>
void engine_vector(benchmark::State& s) {
  const auto a = C::left();
  const auto b = C::right();
  std::size_t i = 0;
  for (auto _ : s) {
    auto r = C::engine(a[i], b[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
}
template <class C>
void engine_chain(benchmark::State& s) {
  const auto a = C::left();
  const auto b = C::right();
  typename C::L x = a[0];
  typename C::R y = b[0];
  std::size_t i = 0;
  for (auto _ : s) {
    const std::size_t next = (i + 1) & kMask;
    if constexpr (!C::feeds_left) {
      y = C::engine(a[i], y);
    } else if constexpr (C::mix == 0) {
      x = C::engine(x, b[i]);
    } else {
      const auto r = C::engine(x, b[i]);
      for (std::size_t k = 0; k < x.size; ++k) x.c[k] = a[next].c[k] + C::mix * r.c[C::fed + k];
    }
    i = next;
  }
  benchmark::DoNotOptimize(x);
  benchmark::DoNotOptimize(y);
}

// --- the baseline in the same three shapes -----------------------------------------------------
template <class C>
void base_aligned(benchmark::State& s) {
  if (!agrees<C>(s)) return;
  constexpr std::size_t NL = C::L::size, NR = C::R::size;
  std::vector<RawSlot<NL>> a(kN);
  std::vector<RawSlot<NR>> b(kN);
  const auto va = C::left(), vb = C::right();
  for (std::size_t i = 0; i < kN; ++i) a[i].x = raw(va[i]), b[i].x = raw(vb[i]);
  std::size_t i = 0;
  for (auto _ : s) {
    alignas(64) double r[Out<C>::size];
    C::base(a[i].x.data(), b[i].x.data(), r);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
}
template <class C>
void base_vector(benchmark::State& s) {
  if (!agrees<C>(s)) return;
  constexpr std::size_t NL = C::L::size, NR = C::R::size;
  std::vector<Raw<NL>> a(kN);
  std::vector<Raw<NR>> b(kN);
  const auto va = C::left(), vb = C::right();
  for (std::size_t i = 0; i < kN; ++i) a[i] = raw(va[i]), b[i] = raw(vb[i]);
  std::size_t i = 0;
  for (auto _ : s) {
    double r[Out<C>::size];
    C::base(a[i].data(), b[i].data(), r);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
}
template <class C>
void base_chain(benchmark::State& s) {
  if (!agrees<C>(s)) return;
  constexpr std::size_t NL = C::L::size, NR = C::R::size;
  std::vector<Raw<NL>> a(kN);
  std::vector<Raw<NR>> b(kN);
  const auto va = C::left(), vb = C::right();
  for (std::size_t i = 0; i < kN; ++i) a[i] = raw(va[i]), b[i] = raw(vb[i]);
  Raw<NL> x = a[0];
  Raw<NR> y = b[0];
  std::size_t i = 0;
  for (auto _ : s) {
    const std::size_t next = (i + 1) & kMask;
    double r[Out<C>::size];
    if constexpr (!C::feeds_left) {
      C::base(a[i].data(), y.data(), r);
      std::copy(r, r + NR, y.begin());
    } else if constexpr (C::mix == 0) {
      C::base(x.data(), b[i].data(), r);
      std::copy(r, r + NL, x.begin());
    } else {
      C::base(x.data(), b[i].data(), r);
      for (std::size_t k = 0; k < NL; ++k) x[k] = a[next][k] + C::mix * r[C::fed + k];
    }
    i = next;
  }
  benchmark::DoNotOptimize(x);
  benchmark::DoNotOptimize(y);
}

#define VERSOR_SHAPES(C)                                                                                \
  BENCHMARK(engine_aligned<C>)->Name("BM_" #C "_Aligned")->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.1); \
  BENCHMARK(base_aligned<C>)->Name("BM_" #C "_AlignedBaseline")->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.1); \
  BENCHMARK(engine_vector<C>)->Name("BM_" #C "_Vector")->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.1); \
  BENCHMARK(base_vector<C>)->Name("BM_" #C "_VectorBaseline")->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.1); \
  BENCHMARK(engine_chain<C>)->Name("BM_" #C "_Chain")->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.1); \
  BENCHMARK(base_chain<C>)->Name("BM_" #C "_ChainBaseline")->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.1)
VERSOR_SHAPES(MotMulMot);
VERSOR_SHAPES(RotMulRot);
VERSOR_SHAPES(ParMulPar);
VERSOR_SHAPES(RotorOnVector);
VERSOR_SHAPES(MotorOnPoint);
// the direct formula's three shapes (the engine's rows are MotorOnPoint's)
BENCHMARK(base_aligned<MotorOnPointDirect>)->Name("BM_MotorOnPoint_AlignedDirect")->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.1);
BENCHMARK(base_vector<MotorOnPointDirect>)->Name("BM_MotorOnPoint_VectorDirect")->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.1);
BENCHMARK(base_chain<MotorOnPointDirect>)->Name("BM_MotorOnPoint_ChainDirect")->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.1);
}  // namespace
