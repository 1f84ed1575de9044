// The per-sample loops on every instruction set this CPU has (EngineConfig::isa; audio/src/kernels.hpp):
// a scene of moving voices of every waveform through stereo, HOA-3 and binaural, rendered on each path.
// AVX2 and AVX-512 compute the same products in the same order with the same fused multiply-adds, so
// they give the same bytes; the baseline x86-64 path (SSE2) has no FMA, so its roundings differ, most in
// the delay τ (emission_geometry): its float resolution at the longest delay, 0.07 s = 3,360 samples, is
// 2.4e-4 samples, which moves a voice of f ≤ 455 Hz (this scene's) by 2π f δτ/fs ≤ 1.4e-5 rad. The
// path is held to 5e-5 of the peak, −86 dB (measured: 1.5e-5 of it in all three; 3.7e-7 while the
// geometry was not among the per-instruction-set loops). Each path against the analytic solution:
// retarded_test.cpp, Retarded.EveryInstructionSetHearsThePassingSourceSo.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>
#include <versor/audio/ambisonics.hpp>
#include <versor/audio/binaural.hpp>
#include <versor/audio/engine.hpp>
#include <versor/audio/offline.hpp>
#include <versor/audio/stereo.hpp>
#include <versor/scsynth/orbit.hpp>

namespace va = versor::audio;
using versor::ga::Isa;

namespace {

constexpr int voices = 96;
constexpr float rate = 48000.0f;

std::unique_ptr<va::Spatialiser> make(const std::string& kind) {
  if (kind == "stereo") return std::make_unique<va::StereoPanner>();
  if (kind == "hoa3") return std::make_unique<va::AmbisonicEncoder>(3);
  return std::make_unique<va::BinauralRenderer>(3, va::BinauralRenderer::default_sofa_path(), rate, 128);
}

// Interleaved output of 0.4 s of the scene on the given path.
std::vector<float> render(const std::string& kind, Isa isa) {
  va::Engine e({.sample_rate = rate,
                .block_size = 128,
                .max_voices = voices,
                .max_sources = voices,
                .max_delay_s = 0.07f,
                .command_queue_capacity = 4 * voices,
                .isa = isa},
               make(kind));
  EXPECT_EQ(e.isa(), isa);
  auto& q = e.command_queue(0);
  const va::Waveform waves[] = {va::Waveform::sine, va::Waveform::saw, va::Waveform::sine, va::Waveform::fm};
  for (int v = 0; v < voices; ++v) {
    const auto o = versor::scsynth::orbit(v);
    va::VoiceParams p{.waveform = waves[v % 4], .frequency = o.frequency, .gain_db = -20.0f, .fm_index = 2.0f};
    if (v % 7 == 0) p.fade_in = 0.05f;
    EXPECT_TRUE(q.try_enqueue(va::Command::voice_on(static_cast<std::uint32_t>(v), 0, p, {0, 0, -1}, {})));
  }
  for (int v = 0; v < voices; v += 9) EXPECT_TRUE(q.try_enqueue(va::Command::fade(v, 3001 + 7 * v, 0.0f, 0.03f)));
  va::OfflineRenderer r(e, 60.0);
  std::vector<float> out;
  r.render(
      static_cast<std::int64_t>(0.4f * rate),
      [&](std::int64_t, std::int64_t t_end) { versor::scsynth::publish_orbits(e, voices, t_end, false); },
      [&](const float* const* o, int n) {
        for (int i = 0; i < n; ++i)
          for (int c = 0; c < e.output_channels(); ++c) out.push_back(o[c][i]);
      });
  return out;
}

TEST(Isa, TheEngineRunsTheChosenPathUnlessToldAnother) {
  va::Engine e({}, std::make_unique<va::StereoPanner>());
  EXPECT_EQ(e.isa(), versor::ga::chosen_isa());
  EXPECT_TRUE(versor::ga::isa_supported(Isa::scalar));
  va::Engine s({.isa = Isa::scalar}, std::make_unique<va::StereoPanner>());
  EXPECT_EQ(s.isa(), Isa::scalar);
}

class EveryPath : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPath, SoundsTheSame) {
  const auto scalar = render(GetParam(), Isa::scalar);
  float peak = 0;
  for (float x : scalar) peak = std::max(peak, std::fabs(x));
  EXPECT_GT(peak, 0.01f);          // the scene sounds
  std::vector<float> vector_path;  // the first of AVX2, AVX-512 this CPU has
  int paths = 0;
  for (Isa isa : {Isa::avx2, Isa::avx512}) {
    if (!versor::ga::isa_supported(isa)) continue;
    ++paths;
    const auto out = render(GetParam(), isa);
    ASSERT_EQ(out.size(), scalar.size());
    float diff = 0;
    for (std::size_t i = 0; i < out.size(); ++i) diff = std::max(diff, std::fabs(out[i] - scalar[i]));
    EXPECT_LE(diff, 5e-5f * peak) << versor::ga::isa_name(isa) << " against scalar, peak " << peak;
    if (vector_path.empty()) {
      vector_path = out;
    } else {
      EXPECT_EQ(std::memcmp(out.data(), vector_path.data(), out.size() * sizeof(float)), 0) << "avx512 and avx2 differ";
    }
  }
  if (paths == 0) GTEST_SKIP() << "this CPU has neither AVX2 nor AVX-512: the scalar path alone ran";
}

INSTANTIATE_TEST_SUITE_P(Spatialisers, EveryPath, ::testing::Values("stereo", "hoa3", "binaural"));

}  // namespace
