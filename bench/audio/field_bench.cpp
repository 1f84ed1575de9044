// field_bench: the costs of sound fields (field.hpp, field_matrix.hpp), Google Benchmark.
//   field_bench                                   # every case
//   field_bench --benchmark_filter=BoostMatrix    # one family
// Targets (docs/audio.md, Sound fields): the order-3 rotation matrix from a rotor ≤ 5 µs, the order-3 boost
// matrix ≤ 50 µs, a 16 × 16 matrix applied to 128 samples ≤ 2 µs, and a field from disk whose versor
// changes every block ≤ 5 % of one core at 48 kHz (FieldFromDisk: one iteration is 10 s of audio, its CPU
// time the process's, the reader thread included, so CPU ms / 100 is the percentage of one core).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <vector>
#include <versor/audio/ambisonics.hpp>
#include <versor/audio/binaural.hpp>
#include <versor/audio/engine.hpp>
#include <versor/audio/field.hpp>
#include <versor/audio/sound_file.hpp>

namespace va = versor::audio;
namespace hoa = versor::audio::hoa;
using RotD = versor::ga::cga_t::Rot<double>;
using VecD = versor::ga::cga_t::Vec<double>;

namespace {

RotD rotor(double angle) {  // about (1, 2, 3)/√14, engine axes
  const double c = std::cos(angle / 2), s = std::sin(angle / 2) / std::sqrt(14.0);
  return RotD(c, -3 * s, 2 * s, -1 * s);
}

// The rotor → Λ → the (N+1)² rotation: everything a field does for a rotor each block.
void RotationMatrix(benchmark::State& state) {
  const int order = static_cast<int>(state.range(0));
  std::vector<double> m(256);
  double angle = 0.1;
  for (auto _ : state) {
    const va::Lorentz l = va::lorentz_of(va::sphere_rotor(rotor(angle)));
    hoa::rotation_matrix(order, va::rotation_part(l), m.data());
    benchmark::DoNotOptimize(m.data());
    angle += 1e-3;
  }
}
BENCHMARK(RotationMatrix)->DenseRange(1, 3);

// A boost composed with a rotor → Λ → the projection on the design the rapidity needs (range: φ in
// hundredths; 50 → t21, 100 → t31, 130 → t41).
void BoostMatrix(benchmark::State& state) {
  const double phi = static_cast<double>(state.range(0)) / 100;
  hoa::SphereMapper mapper(3);
  std::vector<double> m(256);
  double angle = 0.1;
  int degree = 0;
  for (auto _ : state) {
    const va::Lorentz l = va::lorentz_of(
        va::sphere_normalised(va::SphereVersor(va::sphere_rotor(rotor(angle)) * va::sphere_boost(VecD(0, 0, -phi)))));
    degree = mapper.design_for(l, hoa::Weight::dominance);
    mapper.matrix(l, hoa::Weight::dominance, m.data());
    benchmark::DoNotOptimize(m.data());
    angle += 1e-3;
  }
  state.counters["design_degree"] = degree;
}
BENCHMARK(BoostMatrix)->Arg(10)->Arg(50)->Arg(100)->Arg(130);

struct Planar {
  std::vector<float> storage;
  std::vector<float*> p;
  Planar(int channels, int n) : storage(static_cast<std::size_t>(channels * n), 0.25f) {
    for (int c = 0; c < channels; ++c) p.push_back(&storage[static_cast<std::size_t>(c * n)]);
  }
};

std::vector<float> dense_matrix() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> m(256);
  for (float& x : m) x = u(rng);
  return m;
}

// A dense 16 × 16 matrix on a block of 128 (a boost's: no zero entries).
void ApplyMatrix(benchmark::State& state) {
  const auto m = dense_matrix();
  Planar in(16, 128), out(16, 128);
  for (auto _ : state) {
    hoa::apply_matrix(m.data(), 16, 16, in.p.data(), out.p.data(), 128);
    benchmark::DoNotOptimize(out.storage.data());
  }
}
BENCHMARK(ApplyMatrix);

// The same, the matrix ramped from one block's to the next (what a moving field costs per block).
void ApplyRamped(benchmark::State& state) {
  const auto a = dense_matrix();
  auto b = a;
  for (float& x : b) x *= 0.9f;
  Planar in(16, 128), out(16, 128);
  for (auto _ : state) {
    hoa::apply_ramped(a.data(), b.data(), 16, 16, in.p.data(), out.p.data(), 128);
    benchmark::DoNotOptimize(out.storage.data());
  }
}
BENCHMARK(ApplyRamped);

std::string field_file() {
  const auto path = std::filesystem::temp_directory_path() / "versor_field_bench.wav";
  if (std::filesystem::exists(path)) return path.string();
  va::SoundFileWriter w(path.string(), 16, 48000, 4096, va::ambisonic_labels(3));
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-0.1f, 0.1f);
  std::vector<float> block(16 * 4800);
  for (int s = 0; s < 100; ++s) {  // 10 s
    for (float& x : block) x = u(rng);
    w.write_interleaved(block.data(), 4800);
  }
  w.close();
  return path.string();
}

// One order-3 field from a 10 s AmbiX file on disk, its versor (a spin and a varying boost) set every block,
// into AmbiX out (range 0: the field alone) or binaural (range 1: with the renderer's bed).
void FieldFromDisk(benchmark::State& state) {
  const std::string path = field_file();
  const bool binaural = state.range(0) == 1;
  std::unique_ptr<va::Spatialiser> sp;
  if (binaural)
    sp = std::make_unique<va::BinauralRenderer>(3, va::BinauralRenderer::default_sofa_path(), 48000.0f, 128, 50, 0);
  else
    sp = std::make_unique<va::AmbisonicEncoder>(3);
  va::Engine e({.max_voices = 1}, std::move(sp));
  va::SoundField field(std::make_unique<va::AmbixStream>(path, 48000, true));
  e.attach_field(&field);
  Planar out(e.output_channels(), 128);
  const int blocks = 3750;  // 10 s
  for (auto _ : state) {
    for (int b = 0; b < blocks; ++b) {
      const double phi = 0.4 + 0.3 * std::sin(0.01 * b);
      field.set(va::SphereVersor(va::sphere_rotor(rotor(0.02 * b)) * va::sphere_boost(VecD(0, 0, -phi))), 0.5f,
                e.now() + 128);
      e.wait_for_fields(128);
      e.process(out.p.data(), 128);
    }
    benchmark::DoNotOptimize(out.storage.data());
  }
  state.counters["underruns"] = static_cast<double>(field.stream()->underruns());
  e.detach_field(&field);
}
BENCHMARK(FieldFromDisk)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
