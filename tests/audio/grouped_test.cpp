// The grouped voice loop (engine_grouped.cpp) against the per-voice loop it restructures
// (EngineConfig::grouped_voices = false): a few hundred moving voices of every waveform, with
// spread, directivity, air absorption, fades, releases (voices retiring mid-render), a voice going
// NaN and commands splitting blocks at odd samples, through every spatialiser, with sines at retarded
// time (the default), through delay lines, and with no propagation delay. Same formulae and the
// same order of additions into the bus, so the outputs must be the same bytes.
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
#include <versor/audio/vbap.hpp>
#include <versor/scsynth/orbit.hpp>

#include "layouts.hpp"

namespace va = versor::audio;

namespace {

constexpr int voices = 300;
constexpr float rate = 48000.0f;
// The per-voice loop mixes with code compiled for the build's instruction set; the grouped loop's
// per-sample loops run on the one asked for (isa_test.cpp compares those): here, the build's own.
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__) && defined(__AVX512DQ__)
constexpr auto build_isa = versor::ga::Isa::avx512;
#elif defined(__AVX2__) && defined(__FMA__)
constexpr auto build_isa = versor::ga::Isa::avx2;
#else
constexpr auto build_isa = versor::ga::Isa::scalar;
#endif

std::unique_ptr<va::Spatialiser> make(const std::string& kind) {
  if (kind.starts_with("stereo")) return std::make_unique<va::StereoPanner>();
  if (kind == "vbap") return std::make_unique<va::Vbap>(va::testing::cube());
  if (kind.starts_with("hoa3")) return std::make_unique<va::AmbisonicEncoder>(3);
  return std::make_unique<va::BinauralRenderer>(3, va::BinauralRenderer::default_sofa_path(), rate, 128);
}

// Interleaved output of 0.5 s of the scene.
std::vector<float> render(const std::string& kind, bool grouped, int* muted) {
  va::Engine e({.sample_rate = rate,
                .block_size = 128,
                .max_voices = voices,
                .max_sources = voices,
                .max_delay_s = 0.07f,
                .propagation_delay = !kind.ends_with("-nodelay"),
                .retarded_sines = !kind.ends_with("-delayline"),
                .command_queue_capacity = 4 * voices,
                .grouped_voices = grouped,
                .isa = build_isa},
               make(kind));
  auto& q = e.command_queue(0);
  const va::Waveform waves[] = {va::Waveform::sine,     va::Waveform::saw,         va::Waveform::sine,
                                va::Waveform::square,   va::Waveform::triangle,    va::Waveform::sine,
                                va::Waveform::fm,       va::Waveform::white_noise, va::Waveform::pink_noise};
  for (int v = 0; v < voices; ++v) {
    const auto o = versor::scsynth::orbit(v);
    const auto id = static_cast<std::uint32_t>(v);
    va::VoiceParams p{.waveform = waves[v % 9], .frequency = o.frequency, .gain_db = -30.0f, .fm_index = 2.0f};
    if (v % 11 == 0) p.fade_in = 0.05f;
    va::SourceParams s{.spread = v % 6 == 0 ? 0.3f : 0.0f, .air_absorption = v % 5 == 0,
                       .directivity = v % 4 == 0 ? 0.5f : 0.0f};
    EXPECT_TRUE(q.try_enqueue(va::Command::voice_on(id, 0, p, {0, 0, -1}, s)));
  }
  for (int v = 0; v < voices; v += 13) EXPECT_TRUE(q.try_enqueue(va::Command::fade(v, 3001 + 7 * v, 0.0f, 0.03f)));
  for (int v = 3; v < voices; v += 7) EXPECT_TRUE(q.try_enqueue(va::Command::voice_off(v, 5003 + 11 * v)));
  EXPECT_TRUE(q.try_enqueue(va::Command::set(18, 9001, va::VoiceParam::frequency, NAN)));
  for (int v = 1; v < voices; v += 29) EXPECT_TRUE(q.try_enqueue(va::Command::set_spread(v, 7777, 0.8f)));
  va::OfflineRenderer r(e, 60.0);
  std::vector<float> out;
  r.render(
      static_cast<std::int64_t>(0.5f * rate),
      [&](std::int64_t, std::int64_t t_end) { versor::scsynth::publish_orbits(e, voices, t_end, true); },
      [&](const float* const* o, int n) {
        for (int i = 0; i < n; ++i)
          for (int c = 0; c < e.output_channels(); ++c) out.push_back(o[c][i]);
      });
  *muted = static_cast<int>(e.meters().read().muted_non_finite);
  return out;
}

class Grouped : public ::testing::TestWithParam<std::string> {};

TEST_P(Grouped, GivesThePerVoiceLoopsBytes) {
  int muted_grouped = 0, muted_voice = 0;
  const auto a = render(GetParam(), true, &muted_grouped);
  const auto b = render(GetParam(), false, &muted_voice);
  ASSERT_EQ(a.size(), b.size());
  float peak = 0, diff = 0;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    peak = std::max(peak, std::fabs(b[i]));
    diff = std::max(diff, std::fabs(a[i] - b[i]));
    differing += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
  }
  EXPECT_GT(peak, 0.01f);  // the scene sounds
  EXPECT_EQ(muted_grouped, 1);
  EXPECT_EQ(muted_voice, 1);
  EXPECT_EQ(differing, 0u) << "max difference " << diff << " against a peak of " << peak;
}

INSTANTIATE_TEST_SUITE_P(Spatialisers, Grouped, ::testing::Values("stereo", "vbap", "hoa3", "binaural", "stereo-nodelay",
                                                                  "hoa3-delayline"));

}  // namespace
