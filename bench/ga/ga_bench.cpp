// Benchmarks of the algebra engine: ns per operation of the specialised products and sandwiches, the
// same through the reference model, one motor on a million points (and the direct formula on the same
// points), and a five-joint chain; shapes_bench.cpp adds the straight-line baselines in three shapes.
//
// Inputs are random values in arrays (not known at compile time), cycled through, so every
// iteration does the full work. `--summary` prints a table of medians (of 5 repetitions) against the
// engine's targets (per operation, and at least 100x the reference model), with the speed-up, then
// each hot product's ratio to its baseline (docs/algebra.md, "Speed against straight-line code").
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>
#include <versor/cga.hpp>

#include "../common/inputs.hpp"
#include "../common/summary.hpp"
#include "cga_inputs.hpp"
#include "direct.hpp"
#include "versor/ga/batch_isa.hpp"
#include "versor/ga/reference.hpp"

namespace {
using namespace versor::cga;
namespace ref = versor::ga::reference;

constexpr std::size_t kInputs = 1024;  // a power of two, cycled
constexpr std::size_t kMask = kInputs - 1;

template <class X>
std::vector<X> random_values(unsigned seed) {
  return versor::bench::random_values<X>(seed, kInputs);
}
std::vector<Pnt> random_points(unsigned seed) { return ga_bench::random_points(seed, kInputs); }
std::vector<Rot> random_rotors(unsigned seed) { return ga_bench::random_rotors(seed, kInputs); }
std::vector<Mot> random_motors(unsigned seed) { return ga_bench::random_motors(seed, kInputs); }
template <class X>
std::vector<ref::Multivector> to_reference(const std::vector<X>& xs) {
  std::vector<ref::Multivector> out;
  for (const auto& x : xs) {
    ref::Multivector m;
    for (std::size_t k = 0; k < X::size; ++k) m.add(X::blades[k], x.c[k]);
    out.push_back(m);
  }
  return out;
}

// Binary operation over cycled inputs.
template <class Op, class A, class B>
void run_binary(benchmark::State& state, const std::vector<A>& a, const std::vector<B>& b, Op op) {
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = op(a[i], b[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
}

// --- specialised ----------------------------------------------------------------------------------
void BM_PntWedgePnt(benchmark::State& s) {
  run_binary(s, random_points(1), random_points(2), [](const Pnt& a, const Pnt& b) { return a ^ b; });
}
void BM_PntWedgePntWedgePnt(benchmark::State& s) {
  const auto c = random_points(3);
  std::size_t i = 0;
  run_binary(s, random_points(1), random_points(2),
             [&](const Pnt& a, const Pnt& b) { return a ^ b ^ c[(i++) & kMask]; });
}
void BM_ParMulPar(benchmark::State& s) {
  run_binary(s, random_values<Par>(1), random_values<Par>(2), [](const Par& a, const Par& b) { return a * b; });
}
void BM_MotMulMot(benchmark::State& s) {
  run_binary(s, random_motors(1), random_motors(2), [](const Mot& a, const Mot& b) { return a * b; });
}
void BM_RotMulRot(benchmark::State& s) {
  run_binary(s, random_rotors(1), random_rotors(2), [](const Rot& a, const Rot& b) { return a * b; });
}
void BM_RotorOnVector(benchmark::State& s) {
  run_binary(s, random_rotors(1), random_values<Vec>(2), [](const Rot& r, const Vec& v) { return v.spin(r); });
}
void BM_MotorOnPoint(benchmark::State& s) {
  run_binary(s, random_motors(1), random_points(2), [](const Mot& m, const Pnt& p) { return p.spin(m); });
}

// --- the same through the reference model ----------------------------------------------------------
const ref::Metric kMetric = ref::Metric::conformal(3);
void BM_Reference_PntWedgePnt(benchmark::State& s) {
  run_binary(s, to_reference(random_points(1)), to_reference(random_points(2)),
             [](const auto& a, const auto& b) { return ref::outer(a, b, kMetric); });
}
void BM_Reference_PntWedgePntWedgePnt(benchmark::State& s) {
  const auto c = to_reference(random_points(3));
  std::size_t i = 0;
  run_binary(s, to_reference(random_points(1)), to_reference(random_points(2)), [&](const auto& a, const auto& b) {
    return ref::outer(ref::outer(a, b, kMetric), c[(i++) & kMask], kMetric);
  });
}
void BM_Reference_ParMulPar(benchmark::State& s) {
  run_binary(s, to_reference(random_values<Par>(1)), to_reference(random_values<Par>(2)),
             [](const auto& a, const auto& b) { return ref::geometric(a, b, kMetric); });
}
void BM_Reference_MotMulMot(benchmark::State& s) {
  run_binary(s, to_reference(random_motors(1)), to_reference(random_motors(2)),
             [](const auto& a, const auto& b) { return ref::geometric(a, b, kMetric); });
}
void BM_Reference_RotMulRot(benchmark::State& s) {
  run_binary(s, to_reference(random_rotors(1)), to_reference(random_rotors(2)),
             [](const auto& a, const auto& b) { return ref::geometric(a, b, kMetric); });
}
// sandwich in the reference: grade-1 part of R v R̃
void BM_Reference_RotorOnVector(benchmark::State& s) {
  run_binary(s, to_reference(random_rotors(1)), to_reference(random_values<Vec>(2)), [](const auto& r, const auto& v) {
    return ref::grade(ref::geometric(ref::geometric(r, v, kMetric), ref::reverse(r), kMetric), 1);
  });
}
void BM_Reference_MotorOnPoint(benchmark::State& s) {
  run_binary(s, to_reference(random_motors(1)), to_reference(random_points(2)), [](const auto& m, const auto& p) {
    return ref::grade(ref::geometric(ref::geometric(m, p, kMetric), ref::reverse(m), kMetric), 1);
  });
}

// --- one motor on a million points, in place: three arrays, and blocks of 8 x, 8 y, 8 z ------------
constexpr std::size_t kPoints = 1'000'000;
// The same million points (seed 9) as three arrays and as blocks of 8.
struct PointArrays {
  std::vector<double> x, y, z;
};
PointArrays random_point_arrays() {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-10, 10);
  PointArrays p{std::vector<double>(kPoints), std::vector<double>(kPoints), std::vector<double>(kPoints)};
  for (std::size_t i = 0; i < kPoints; ++i) p.x[i] = u(rng), p.y[i] = u(rng), p.z[i] = u(rng);
  return p;
}
std::vector<versor::ga::PointBlock<double>> random_point_blocks() {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<versor::ga::PointBlock<double>> blocks(kPoints / 8);
  for (auto& b : blocks)
    for (std::size_t l = 0; l < 8; ++l) b.x[l] = u(rng), b.y[l] = u(rng), b.z[l] = u(rng);
  return blocks;
}
// Times move(motor) over the million points, the motors cycled; ns per point as a counter.
template <class Move>
void time_million_points(benchmark::State& s, Move move) {
  const auto motors = random_motors(4);
  std::size_t k = 0;
  for (auto _ : s) {
    move(motors[k++ & kMask]);
    benchmark::ClobberMemory();
  }
  s.counters["ns_per_point"] = benchmark::Counter(
      static_cast<double>(kPoints) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
void BM_MotorOnMillionPointBlocks(benchmark::State& s) {
  auto blocks = random_point_blocks();
  time_million_points(s, [&](const Mot& m) { versor::ga::transform_points(m, blocks.data(), blocks.size()); });
}
void BM_MotorOnMillionPoints(benchmark::State& s) {
  auto p = random_point_arrays();
  time_million_points(
      s, [&](const Mot& m) { versor::ga::transform_points(m, p.x.data(), p.y.data(), p.z.data(), kPoints); });
}

// The direct formula x ↦ Q x + d (direct.hpp) on the same points in the same two layouts.
void BM_DirectOnMillionPoints(benchmark::State& s) {
  auto p = random_point_arrays();
  time_million_points(
      s, [&](const Mot& m) { direct::Rigid(m.c.data()).apply(p.x.data(), p.y.data(), p.z.data(), kPoints); });
}
void BM_DirectOnMillionPointBlocks(benchmark::State& s) {
  auto blocks = random_point_blocks();
  time_million_points(s, [&](const Mot& m) {
    const direct::Rigid map(m.c.data());
    for (auto& b : blocks) map.apply(b.x, b.y, b.z, 8);
  });
}

// The run-time-dispatched batch transform (batch_isa.hpp) on each instruction-set path the CPU has
// (its argument: 0 scalar, 1 avx2, 2 avx512), same points, same layout as BM_MotorOnMillionPoints.
void BM_IsaOnMillionPoints(benchmark::State& s) {
  const auto isa = static_cast<versor::ga::Isa>(s.range(0));
  if (!versor::ga::isa_supported(isa)) {
    s.SkipWithError("this CPU lacks the instruction set");
    return;
  }
  auto p = random_point_arrays();
  time_million_points(
      s, [&](const Mot& m) { versor::ga::transform_points_isa(isa, m, p.x.data(), p.y.data(), p.z.data(), kPoints); });
}

// --- five joint motors composed and applied to a point (the ga-benchmark kinematic chain) ------------
// Joint i turns by angle a_i about its axis (alternately e3, e2, e2, e1, e3) at the end of its link
// (a fixed translator): M = Π_i L_i R_i(a_i), then the end point is M p M̃.
void BM_FiveJointChain(benchmark::State& s) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::vector<std::array<double, 5>> angles(kInputs);
  for (auto& a : angles)
    for (auto& x : a) x = angle(rng);
  const Trs links[5] = {Trs(1, 0, 0, -0.5 * 0.2), Trs(1, -0.5 * 0.3, 0, 0), Trs(1, -0.5 * 0.25, 0, 0),
                        Trs(1, 0, -0.5 * 0.1, 0), Trs(1, 0, 0, -0.5 * 0.05)};
  const Biv axes[5] = {Biv(1, 0, 0), Biv(0, -1, 0), Biv(0, -1, 0), Biv(0, 0, 1),
                       Biv(1, 0, 0)};  // e12, e31, e31, e23, e12
  const Pnt tip = point(0.1, 0, 0);
  std::size_t i = 0;
  for (auto _ : s) {
    const auto& a = angles[i];
    Mot m(1, 0, 0, 0, 0, 0, 0, 0);
    for (int j = 0; j < 5; ++j) {
      const double h = 0.5 * a[static_cast<std::size_t>(j)];
      const double sn = std::sin(h);
      const Rot r(std::cos(h), -sn * axes[j][0], -sn * axes[j][1], -sn * axes[j][2]);
      m = m * (links[j] * r);
    }
    const Pnt end = tip.spin(m);
    benchmark::DoNotOptimize(end);
    i = (i + 1) & kMask;
  }
}

// Reference-model chain, for the speed-up column.
void BM_Reference_FiveJointChain(benchmark::State& s) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  const auto tip = to_reference(std::vector<Pnt>{point(0.1, 0, 0)})[0];
  const auto links = to_reference(std::vector<Trs>{Trs(1, 0, 0, -0.1), Trs(1, -0.15, 0, 0), Trs(1, -0.125, 0, 0),
                                                   Trs(1, 0, -0.05, 0), Trs(1, 0, 0, -0.025)});
  const versor::ga::Mask planes[5] = {3, 5, 5, 6, 3};
  for (auto _ : s) {
    ref::Multivector m(1.0);
    for (int j = 0; j < 5; ++j) {
      const double h = 0.5 * angle(rng);
      ref::Multivector r(std::cos(h));
      r.add(planes[j], -std::sin(h));
      m = ref::geometric(m, ref::geometric(links[static_cast<std::size_t>(j)], r, kMetric), kMetric);
    }
    auto end = ref::grade(ref::geometric(ref::geometric(m, tip, kMetric), ref::reverse(m), kMetric), 1);
    benchmark::DoNotOptimize(end);
  }
}

#define VERSOR_BENCH(fn) BENCHMARK(fn)->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.1)
VERSOR_BENCH(BM_PntWedgePnt);
VERSOR_BENCH(BM_PntWedgePntWedgePnt);
VERSOR_BENCH(BM_ParMulPar);
VERSOR_BENCH(BM_MotMulMot);
VERSOR_BENCH(BM_RotMulRot);
VERSOR_BENCH(BM_RotorOnVector);
VERSOR_BENCH(BM_MotorOnPoint);
VERSOR_BENCH(BM_FiveJointChain);
VERSOR_BENCH(BM_MotorOnMillionPoints)->Unit(benchmark::kMillisecond);
VERSOR_BENCH(BM_MotorOnMillionPointBlocks)->Unit(benchmark::kMillisecond);
VERSOR_BENCH(BM_DirectOnMillionPoints)->Unit(benchmark::kMillisecond);
VERSOR_BENCH(BM_DirectOnMillionPointBlocks)->Unit(benchmark::kMillisecond);
VERSOR_BENCH(BM_IsaOnMillionPoints)->Name("BM_IsaOnMillionPoints_scalar")->Arg(0)->Unit(benchmark::kMillisecond);
VERSOR_BENCH(BM_IsaOnMillionPoints)->Name("BM_IsaOnMillionPoints_avx2")->Arg(1)->Unit(benchmark::kMillisecond);
VERSOR_BENCH(BM_IsaOnMillionPoints)->Name("BM_IsaOnMillionPoints_avx512")->Arg(2)->Unit(benchmark::kMillisecond);
VERSOR_BENCH(BM_Reference_PntWedgePnt);
VERSOR_BENCH(BM_Reference_PntWedgePntWedgePnt);
VERSOR_BENCH(BM_Reference_ParMulPar);
VERSOR_BENCH(BM_Reference_MotMulMot);
VERSOR_BENCH(BM_Reference_RotMulRot);
VERSOR_BENCH(BM_Reference_RotorOnVector);
VERSOR_BENCH(BM_Reference_MotorOnPoint);
VERSOR_BENCH(BM_Reference_FiveJointChain);

// Each hot product against its straight-line scalar baseline (shapes_bench.cpp) in three shapes: the
// ratio engine / baseline, target <= 1.0 (a ratio within 3 % is noise on this shared machine: "~"). CPU
// time, not wall: other processes on the machine preempt a run, and CPU time leaves that out.
void print_shapes(const versor::bench::Medians& rep) {
  struct Row {
    const char* label;
    const char* name;
  };
  const Row rows[] = {{"Mot * Mot", "MotMulMot"},       {"Rot * Rot", "RotMulRot"},
                      {"Par * Par", "ParMulPar"},       {"rotor on vector", "RotorOnVector"},
                      {"motor on point", "MotorOnPoint"}};
  std::printf("\nAgainst the straight-line scalar baseline (CPU ns per operation, medians; ratio = engine / baseline)\n");
  std::printf("%-18s %-8s %9s %9s %7s %s\n", "operation", "shape", "engine", "baseline", "ratio", "");
  auto line = [&](const char* label, const char* shape, double e, double b) {
    const double ratio = e > 0 && b > 0 ? e / b : 0;
    const char* verdict = ratio == 0 ? "no data" : ratio <= 1.0 ? "ok" : ratio <= 1.03 ? "~ (noise)" : "MISSED";
    std::printf("%-18s %-8s %9.2f %9.2f %7.2f %s\n", label, shape, e, b, ratio, verdict);
  };
  for (const Row& r : rows)
    for (const char* shape : {"Aligned", "Vector", "Chain"}) {
      const std::string base = std::string("BM_") + r.name + "_" + shape;
      line(r.label, shape, rep.cpu(base), rep.cpu(base + "Baseline"));
    }
  for (const char* shape : {"Aligned", "Vector", "Chain"}) {
    const std::string base = std::string("BM_MotorOnPoint_") + shape;
    line("motor on point", (std::string(shape) + "*").c_str(), rep.cpu(base), rep.cpu(base + "Direct"));
  }
  std::printf("(* against the direct formula M = T R written by hand, direct.hpp)\n");
}

void print_summary(const versor::bench::Medians& rep) {
  struct Row {
    const char* label;
    const char* name;
    double target_ns;  // 0: no target
  };
  const Row rows[] = {
      {"Pnt ^ Pnt", "BM_PntWedgePnt", 0},
      {"Pnt ^ Pnt ^ Pnt", "BM_PntWedgePntWedgePnt", 0},
      {"Par * Par", "BM_ParMulPar", 0},
      {"Mot * Mot", "BM_MotMulMot", 6},
      {"Rot * Rot", "BM_RotMulRot", 0},
      {"rotor on vector (R v R~)", "BM_RotorOnVector", 0},
      {"motor on point (M p M~)", "BM_MotorOnPoint", 6},
      {"five-joint chain", "BM_FiveJointChain", 250},
  };
  auto get = [&](const std::string& n) { return rep.wall(n); };
  std::printf("\nSummary (medians of 5 repetitions, ns per operation, double)\n");
  std::printf("%-28s %12s %14s %10s %10s %s\n", "operation", "specialised", "reference", "speed-up", "target", "");
  for (const Row& r : rows) {
    const double ns = get(r.name), rns = get(std::string("BM_Reference_") + (r.name + 3));
    const double speedup = rns > 0 && ns > 0 ? rns / ns : 0;
    char target[32] = "";
    if (r.target_ns > 0) std::snprintf(target, sizeof target, "<= %.0f", r.target_ns);
    const bool ok = (r.target_ns == 0 || ns <= r.target_ns) && speedup >= 100;
    std::printf("%-28s %12.2f %14.1f %9.0fx %10s %s\n", r.label, ns, rns, speedup, target, ok ? "ok" : "MISSED");
  }
  const double arrays = rep.counter("BM_MotorOnMillionPoints", "ns_per_point");
  const double blocks = rep.counter("BM_MotorOnMillionPointBlocks", "ns_per_point");
  const double direct_arrays = rep.counter("BM_DirectOnMillionPoints", "ns_per_point");
  const double direct_blocks = rep.counter("BM_DirectOnMillionPointBlocks", "ns_per_point");
  if (arrays > 0)
    std::printf("%-28s %12.3f %14s %10s %10s (direct formula %.3f: %.2fx)\n", "motor on 1e6 points, 3 arrays", arrays,
                "", "", "(/pt)", direct_arrays, direct_arrays > 0 ? arrays / direct_arrays : 0);
  if (blocks > 0)
    std::printf("%-28s %12.3f %14s %10s %10s %s (direct formula %.3f: %.2fx)\n", "motor on 1e6 points, blocks", blocks,
                "", "", "<= 0.65", blocks <= 0.65 ? "ok" : "MISSED", direct_blocks,
                direct_blocks > 0 ? blocks / direct_blocks : 0);
  for (int isa = 0; isa < 3; ++isa)
    if (const double ns = rep.counter(std::string("BM_IsaOnMillionPoints_") +
                                          versor::ga::isa_name(static_cast<versor::ga::Isa>(isa)),
                                      "ns_per_point");
        ns > 0)
      std::printf("%-28s %12.3f\n",
                  (std::string("  ... dispatched, ") + versor::ga::isa_name(static_cast<versor::ga::Isa>(isa))).c_str(), ns);
  std::printf("(speed-up: reference model time / specialised time; target >= 100x)\n");
  print_shapes(rep);
}
}  // namespace

int main(int argc, char** argv) { return versor::bench::run(argc, argv, print_summary); }
