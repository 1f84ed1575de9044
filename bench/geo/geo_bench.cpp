// Benchmarks of the garden: the motor exponential and logarithm, double and float (the targets:
// Gen::mot ≤ 15 ns, Gen::log ≤ 22 ns, or 1.2× the floor of their transcendental calls), over random
// inputs cycled from arrays, with those floors measured in the same run: one sincos and one atan2, of
// the C library and of SLEEF (the kernels Gen uses for double, versor/geo/detail/trig.hpp).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>
#include <versor/cga.hpp>

namespace {
using namespace versor::cga;
constexpr std::size_t kInputs = 1024, kMask = kInputs - 1;

template <class T = double>
std::vector<versor::ga::cga_t::Dll<T>> random_dual_lines() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<versor::ga::cga_t::Dll<T>> v(kInputs);
  for (auto& l : v) l = {T(u(rng)), T(u(rng)), T(u(rng)), T(2 * u(rng)), T(2 * u(rng)), T(2 * u(rng))};
  return v;
}

template <class T>
void BM_GenMot(benchmark::State& s) {
  const auto in = random_dual_lines<T>();
  std::size_t i = 0;
  for (auto _ : s) {
    auto m = Gen::mot(in[i]);
    benchmark::DoNotOptimize(m);
    i = (i + 1) & kMask;
  }
}
template <class T>
void BM_GenLog(benchmark::State& s) {
  std::vector<versor::ga::cga_t::Mot<T>> in;
  for (const auto& l : random_dual_lines<T>()) in.push_back(Gen::mot(l));
  std::size_t i = 0;
  for (auto _ : s) {
    auto l = Gen::log(in[i]);
    benchmark::DoNotOptimize(l);
    i = (i + 1) & kMask;
  }
}
std::vector<double> random_angles() {
  std::vector<double> a(kInputs);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0, 3);
  for (auto& x : a) x = u(rng);
  return a;
}
// Baseline in the same run: one sin and one cos of the same angles, the floor under Gen::mot.
void BM_SinCosBaseline(benchmark::State& s) {
  const auto a = random_angles();
  std::size_t i = 0;
  for (auto _ : s) {
    double c = std::cos(a[i]), sn = std::sin(a[i]);
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(sn);
    i = (i + 1) & kMask;
  }
}
// The same floor with SLEEF's kernel, the one Gen::mot<double> calls.
void BM_SleefSinCosBaseline(benchmark::State& s) {
  const auto a = random_angles();
  std::size_t i = 0;
  for (auto _ : s) {
    auto r = versor::geo::detail::sin_cos(a[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
}
// The floor under Gen::log: one atan2 of (sin θ, cos θ), θ ∈ [0, 3), from the C library and from SLEEF.
template <bool Sleef>
void BM_Atan2Baseline(benchmark::State& s) {
  std::vector<double> y, x;
  for (double t : random_angles()) y.push_back(std::sin(t)), x.push_back(std::cos(t));
  std::size_t i = 0;
  for (auto _ : s) {
    double r = Sleef ? versor::geo::detail::atan2(y[i], x[i]) : std::atan2(y[i], x[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
}
BENCHMARK(BM_GenMot<double>)->Name("BM_GenMot")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_GenLog<double>)->Name("BM_GenLog")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_GenMot<float>)->Name("BM_GenMotFloat")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_GenLog<float>)->Name("BM_GenLogFloat")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SinCosBaseline)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SleefSinCosBaseline)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Atan2Baseline<false>)->Name("BM_Atan2Baseline")->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Atan2Baseline<true>)->Name("BM_SleefAtan2Baseline")->Repetitions(5)->ReportAggregatesOnly(true);
}  // namespace

BENCHMARK_MAIN();
