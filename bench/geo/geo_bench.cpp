// Benchmarks of the garden: the motor exponential and logarithm, double and float (the targets:
// Gen::mot ≤ 15 ns, Gen::log ≤ 22 ns, or 1.2× the floor of their transcendental calls), over random
// inputs cycled from arrays, with those floors measured in the same run: the calls each needs of the
// same inputs (exp: √ and sincos of θ; log: √ and atan2), with the kernels Gen uses
// (versor/geo/detail/trig.hpp), and one sincos and one atan2 of the C library beside them. `--summary`
// prints each function's median against its floor.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>
#include <versor/cga.hpp>

#include "../common/summary.hpp"

namespace {
using namespace versor::cga;
namespace detail = versor::geo::detail;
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
std::vector<versor::ga::cga_t::Mot<T>> random_motors() {
  std::vector<versor::ga::cga_t::Mot<T>> in;
  for (const auto& l : random_dual_lines<T>()) in.push_back(Gen::mot(l));
  return in;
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
  const auto in = random_motors<T>();
  std::size_t i = 0;
  for (auto _ : s) {
    auto l = Gen::log(in[i]);
    benchmark::DoNotOptimize(l);
    i = (i + 1) & kMask;
  }
}
// The floor under Gen::mot: θ = √(a·a) of the same dual lines, then Gen's sincos of θ.
template <class T>
void BM_MotFloor(benchmark::State& s) {
  const auto in = random_dual_lines<T>();
  std::size_t i = 0;
  for (auto _ : s) {
    const auto& l = in[i];
    const auto r = detail::sin_cos(std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]));
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
}
// The floor under Gen::log: sn = √(b·b) of the same motors, then Gen's atan2(sn, ⟨M⟩₀).
template <class T>
void BM_LogFloor(benchmark::State& s) {
  const auto in = random_motors<T>();
  std::size_t i = 0;
  for (auto _ : s) {
    const auto& m = in[i];
    const T r = detail::atan2(std::sqrt(m[1] * m[1] + m[2] * m[2] + m[3] * m[3]), m[0]);
    benchmark::DoNotOptimize(r);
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
// For comparison: one sin and one cos of the C library of θ ∈ [0, 3).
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
// The same with SLEEF's kernel, the one Gen::mot<double> calls.
void BM_SleefSinCosBaseline(benchmark::State& s) {
  const auto a = random_angles();
  std::size_t i = 0;
  for (auto _ : s) {
    auto r = detail::sin_cos(a[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
}
// One atan2 of (sin θ, cos θ), θ ∈ [0, 3), from the C library and from SLEEF.
template <bool Sleef>
void BM_Atan2Baseline(benchmark::State& s) {
  std::vector<double> y, x;
  for (double t : random_angles()) y.push_back(std::sin(t)), x.push_back(std::cos(t));
  std::size_t i = 0;
  for (auto _ : s) {
    double r = Sleef ? detail::atan2(y[i], x[i]) : std::atan2(y[i], x[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
}
#define VERSOR_GEO_BENCH(fn, name) BENCHMARK(fn)->Name(name)->Repetitions(5)->ReportAggregatesOnly(true)
VERSOR_GEO_BENCH(BM_GenMot<double>, "BM_GenMot");
VERSOR_GEO_BENCH(BM_GenLog<double>, "BM_GenLog");
VERSOR_GEO_BENCH(BM_GenMot<float>, "BM_GenMotFloat");
VERSOR_GEO_BENCH(BM_GenLog<float>, "BM_GenLogFloat");
VERSOR_GEO_BENCH(BM_MotFloor<double>, "BM_MotFloor");
VERSOR_GEO_BENCH(BM_LogFloor<double>, "BM_LogFloor");
VERSOR_GEO_BENCH(BM_MotFloor<float>, "BM_MotFloorFloat");
VERSOR_GEO_BENCH(BM_LogFloor<float>, "BM_LogFloorFloat");
VERSOR_GEO_BENCH(BM_SinCosBaseline, "BM_SinCosBaseline");
VERSOR_GEO_BENCH(BM_SleefSinCosBaseline, "BM_SleefSinCosBaseline");
VERSOR_GEO_BENCH(BM_Atan2Baseline<false>, "BM_Atan2Baseline");
VERSOR_GEO_BENCH(BM_Atan2Baseline<true>, "BM_SleefAtan2Baseline");

// Each function's median against its target: the lower of the fixed one and 1.2× its floor.
void print_summary(const versor::bench::Medians& rep) {
  struct Row {
    const char *label, *name, *floor;
    double fixed_ns;  // 0: none (float)
  };
  const Row rows[] = {{"Gen::mot", "BM_GenMot", "BM_MotFloor", 15},
                      {"Gen::log", "BM_GenLog", "BM_LogFloor", 22},
                      {"Gen::mot float", "BM_GenMotFloat", "BM_MotFloorFloat", 0},
                      {"Gen::log float", "BM_GenLogFloat", "BM_LogFloorFloat", 0}};
  std::printf("\nSummary (medians of 5 repetitions, ns per call, wall; floor = its sqrt and trig calls alone)\n");
  std::printf("%-16s %8s %8s %8s %10s %s\n", "function", "ns", "floor", "/ floor", "target", "");
  for (const Row& r : rows) {
    const double ns = rep.wall(r.name), floor = rep.wall(r.floor);
    if (ns < 0 || floor <= 0) continue;
    const double target = r.fixed_ns > 0 ? std::min(r.fixed_ns, 1.2 * floor) : 1.2 * floor;
    std::printf("%-16s %8.2f %8.2f %7.2fx %7s%.2f %s\n", r.label, ns, floor, ns / floor, "<= ", target,
                ns <= target ? "ok" : "MISSED");
  }
}
}  // namespace

int main(int argc, char** argv) { return versor::bench::run(argc, argv, print_summary); }
