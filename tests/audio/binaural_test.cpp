// Binaural output of the default SOFA file: a source on the left is louder in the left ear (and
// arrives there first), on the right the other way; a bad SOFA path is one clear error. The engine
// runs under the allocation hook, so FFTW's execution is checked too.
#include <gtest/gtest.h>
#include <mysofa.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>
#include <versor/audio/binaural.hpp>
#include <versor/audio/engine.hpp>
#include <versor/audio/offline.hpp>

#include "spectrum.hpp"

namespace va = versor::audio;

namespace {

struct Ears {
  double left = 0, right = 0;
  int first_left = -1, first_right = -1;
};

Ears render(const va::Vec& engine_position) {
  va::Engine e({.max_voices = 2, .distance = {va::DistanceLaw::none}, .propagation_delay = false},
               std::make_unique<va::BinauralRenderer>(3, va::BinauralRenderer::default_sofa_path(), 48000.0f, 128));
  va::VoiceParams p{.waveform = va::Waveform::pink_noise, .gain_db = -6.0f, .attack = 0.0f};
  EXPECT_TRUE(e.command_queue(0).try_enqueue(va::Command::voice_on(0, 0, p, engine_position)));
  std::vector<float> l(128), r(128);
  float* out[2] = {l.data(), r.data()};
  Ears ears;
  for (int b = 0; b < 375; ++b) {  // 1 s
    e.process(out, 128);
    for (int i = 0; i < 128; ++i) {
      ears.left += l[i] * l[i];
      ears.right += r[i] * r[i];
      if (ears.first_left < 0 && std::fabs(l[i]) > 1e-3f) ears.first_left = b * 128 + i;
      if (ears.first_right < 0 && std::fabs(r[i]) > 1e-3f) ears.first_right = b * 128 + i;
    }
  }
  return ears;
}

TEST(Binaural, ASourceOnTheLeftIsLouderInTheLeftEar) {
  const Ears left = render({-2, 0, 0});  // engine axes: x right, so -x is the listener's left
  const double db = 10 * std::log10(left.left / left.right);
  RecordProperty("left_minus_right_db", std::to_string(db));
  EXPECT_GT(db, 6.0);
  EXPECT_LE(left.first_left, left.first_right);
  const Ears right = render({2, 0, 0});
  EXPECT_GT(10 * std::log10(right.right / right.left), 6.0);
  const Ears front = render({0, 0, -2});
  EXPECT_NEAR(10 * std::log10(front.left / front.right), 0.0, 1.5);  // ahead: about even
}

TEST(Binaural, AMissingOrBrokenSofaFileIsOneClearError) {
  try {
    va::BinauralRenderer b(3, "/nonexistent/hrtf.sofa", 48000.0f, 128);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "SOFA file '/nonexistent/hrtf.sofa': no such file");
  }
  try {
    va::BinauralRenderer b(3, std::string(VERSOR_SOURCE_DIR) + "/patches/layouts/cube.toml", 48000.0f, 128);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cube.toml': "), std::string::npos) << e.what();
  }
}

TEST(Binaural, FiltersCoverTheHrir) {
  va::BinauralRenderer b(3, va::BinauralRenderer::default_sofa_path(), 48000.0f, 128);
  EXPECT_EQ(b.bus_channels(), 16 + 8);  // the bed, then 8 direct slots
  EXPECT_EQ(b.direct_slots(), 8);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(b.direct_channel(k), 16 + k);
  EXPECT_EQ(b.output_channels(), 2);
  EXPECT_GT(b.hrir_length(), 64);
  EXPECT_EQ(b.partitions(), (b.hrir_length() + 127) / 128);
  va::BinauralRenderer bed_only(3, va::BinauralRenderer::default_sofa_path(), 48000.0f, 128, 50, 0);
  EXPECT_EQ(bed_only.bus_channels(), 16);
}

// ---- The cues against the SOFA set's own ----

// ITD: the lag of the interaural cross-correlation's maximum within ±1 ms (a parabola through it
// and its neighbours for the fraction), positive when the left ear leads; ILD: the energy ratio.
// The same estimator for a measured HRIR pair and for the ears' signals of a rendered white noise
// (whose cross-correlation is the pair's).
struct Cues {
  double itd_ms = 0, ild_db = 0;
};
Cues cues(const std::vector<float>& l, const std::vector<float>& r) {
  const int n = static_cast<int>(l.size()), max_lag = 48;
  std::vector<double> c(2 * max_lag + 1);
  for (int lag = -max_lag; lag <= max_lag; ++lag) {
    double sum = 0;
    for (int i = std::max(0, -lag); i < std::min(n, n - lag); ++i) sum += double(l[i]) * r[i + lag];
    c[lag + max_lag] = sum;
  }
  int best = 0;
  for (int k = 1; k < static_cast<int>(c.size()); ++k)
    if (c[k] > c[best]) best = k;
  double frac = 0;
  if (best > 0 && best + 1 < static_cast<int>(c.size()))
    frac = 0.5 * (c[best - 1] - c[best + 1]) / (c[best - 1] - 2 * c[best] + c[best + 1]);
  double el = 0, er = 0;
  for (int i = 0; i < n; ++i) el += double(l[i]) * l[i], er += double(r[i]) * r[i];
  return {1e3 * (best - max_lag + frac) / 48000.0, 10 * std::log10(el / er)};
}

// The SOFA set read here with libmysofa at 48 kHz: each measured direction (ADM axes) and its pair.
struct Measured {
  va::Vec direction;
  double azimuth, elevation;
  Cues cues;
};
std::vector<Measured> sofa_set() {
  int length = 0, err = 0;
  MYSOFA_EASY* easy = mysofa_open(va::BinauralRenderer::default_sofa_path().c_str(), 48000.0f, &length, &err);
  EXPECT_NE(easy, nullptr);
  std::vector<Measured> set;
  if (!easy) return set;
  std::vector<float> l(static_cast<std::size_t>(length)), r(l.size());
  for (unsigned m = 0; m < easy->hrtf->M; ++m) {
    const float* p = &easy->hrtf->SourcePosition.values[3 * m];
    float sph[3] = {p[0], p[1], p[2]};
    mysofa_c2s(sph);  // azimuth, elevation (degrees), radius
    float dl = 0, dr = 0;
    mysofa_getfilter_float_nointerp(easy, p[0], p[1], p[2], l.data(), r.data(), &dl, &dr);
    set.push_back({unit(va::Vec(p[0], p[1], p[2])), sph[0], sph[1], cues(l, r)});
  }
  mysofa_close(easy);
  return set;
}

// Renders white noise from each direction in turn (2 m away, no delay or law), 0.3 s each, and
// gives the cues of the last 0.25 s of each.
std::vector<Cues> rendered_cues(const std::vector<va::Vec>& directions, int direct_sources) {
  va::Engine e({.max_voices = 2, .distance = {va::DistanceLaw::none}, .propagation_delay = false},
               std::make_unique<va::BinauralRenderer>(3, va::BinauralRenderer::default_sofa_path(), 48000.0f, 128, 50,
                                                      direct_sources));
  va::VoiceParams p{.waveform = va::Waveform::white_noise, .gain_db = -6.0f, .attack = 0.0f};
  EXPECT_TRUE(e.command_queue(0).try_enqueue(va::Command::voice_on(0, 0, p, 2.0f * va::adm_to_engine(directions[0]))));
  std::vector<float> l(128), r(128);
  float* out[2] = {l.data(), r.data()};
  std::vector<Cues> result;
  for (const va::Vec& u : directions) {
    auto& f = e.snapshots().writer();
    f.time = e.now(), f.count = 1, f.sources[0] = {.id = 0, .position = 2.0f * va::adm_to_engine(u)};
    e.snapshots().publish();
    std::vector<float> ears[2];
    for (int b = 0; b < 112; ++b) {  // 0.3 s
      e.process(out, 128);
      if (b < 18) continue;  // the move and the convolution's tail
      ears[0].insert(ears[0].end(), l.begin(), l.end());
      ears[1].insert(ears[1].end(), r.begin(), r.end());
    }
    result.push_back(cues(ears[0], ears[1]));
  }
  return result;
}

// A source at measured directions — the horizon every 30°, and 30° below, 20°, 40° and 60° above —
// has the set's own interaural time and level differences, within 10 % (0.02 ms near zero) and
// 1.5 dB: it takes a direct path of the HRIRs themselves. The Ambisonic bed alone (no direct
// sources) does not: at 90° it gave an ITD of 0.51 ms and an ILD of 15.8 dB against 0.72 ms, 11.8 dB.
TEST(Binaural, ANearSourceHasTheSofaSetsOwnCues) {
  const auto set = sofa_set();
  ASSERT_GT(set.size(), 100u);
  std::vector<const Measured*> picked;
  for (const Measured& m : set) {
    const double az = std::fmod(m.azimuth + 360.0, 360.0);
    const bool on_grid = std::fabs(std::remainder(az, 30.0)) < 0.01;
    for (double el : {-30.0, 0.0, 20.0, 40.0, 60.0})
      if (on_grid && std::fabs(m.elevation - el) < 0.01) picked.push_back(&m);
  }
  ASSERT_GE(picked.size(), 40u);
  std::vector<va::Vec> dirs;
  for (const Measured* m : picked) dirs.push_back(m->direction);
  const auto heard = rendered_cues(dirs, 8);
  double worst_itd = 0, worst_ild = 0;
  for (std::size_t i = 0; i < picked.size(); ++i) {
    const Cues want = picked[i]->cues;
    EXPECT_NEAR(heard[i].itd_ms, want.itd_ms, std::max(0.1 * std::fabs(want.itd_ms), 0.02))
        << "azimuth " << picked[i]->azimuth << ", elevation " << picked[i]->elevation;
    EXPECT_NEAR(heard[i].ild_db, want.ild_db, 1.5)
        << "azimuth " << picked[i]->azimuth << ", elevation " << picked[i]->elevation;
    worst_itd = std::max(worst_itd, std::fabs(heard[i].itd_ms - want.itd_ms));
    worst_ild = std::max(worst_ild, std::fabs(heard[i].ild_db - want.ild_db));
  }
  RecordProperty("worst_itd_ms", std::to_string(worst_itd));
  RecordProperty("worst_ild_db", std::to_string(worst_ild));
  std::printf("direct path against the SOFA set at %zu measured directions: ITD within %.4f ms, ILD within %.3f dB\n",
              picked.size(), worst_itd, worst_ild);
  // The bed alone, at 90° on the horizon: far from the set's cues.
  for (const Measured* m : picked)
    if (std::fabs(m->azimuth - 90) < 0.01 && std::fabs(m->elevation) < 0.01) {
      const Cues bed = rendered_cues({m->direction}, 0)[0];
      std::printf("bed alone at 90°: ITD %.3f ms, ILD %.2f dB; the set: %.3f ms, %.2f dB\n", bed.itd_ms, bed.ild_db,
                  m->cues.itd_ms, m->cues.ild_db);
      EXPECT_GT(std::fabs(bed.itd_ms - m->cues.itd_ms), 0.1 * m->cues.itd_ms);
      EXPECT_GT(std::fabs(bed.ild_db - m->cues.ild_db), 1.5);
    }
}

// Between measurements the cues are interpolated: halfway between two neighbours on the horizon
// (2.5° from each, 5° apart) the ITD and ILD lie between theirs (to 0.01 ms, 0.3 dB).
TEST(Binaural, BetweenMeasurementsTheCuesLieBetweenTheirs) {
  const auto set = sofa_set();
  auto find = [&](double az, double el) -> const Measured* {
    for (const Measured& m : set)
      if (std::fabs(m.azimuth - az) < 0.01 && std::fabs(m.elevation - el) < 0.01) return &m;
    return nullptr;
  };
  std::vector<std::pair<const Measured*, const Measured*>> pairs;
  std::vector<va::Vec> dirs;
  for (double az : {20.0, 45.0, 70.0, 110.0, 135.0, 160.0}) {
    const Measured *a = find(az, 0), *b = find(az + 5, 0);
    if (!a || !b) continue;
    pairs.push_back({a, b});
    dirs.push_back(va::adm_direction(static_cast<float>(az + 2.5), 0));
  }
  ASSERT_GE(pairs.size(), 4u);
  const auto heard = rendered_cues(dirs, 8);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Cues a = pairs[i].first->cues, b = pairs[i].second->cues;
    EXPECT_GE(heard[i].itd_ms, std::min(a.itd_ms, b.itd_ms) - 0.01) << pairs[i].first->azimuth;
    EXPECT_LE(heard[i].itd_ms, std::max(a.itd_ms, b.itd_ms) + 0.01) << pairs[i].first->azimuth;
    EXPECT_GE(heard[i].ild_db, std::min(a.ild_db, b.ild_db) - 0.3) << pairs[i].first->azimuth;
    EXPECT_LE(heard[i].ild_db, std::max(a.ild_db, b.ild_db) + 0.3) << pairs[i].first->azimuth;
  }
}

}  // namespace

namespace {

// The energy above 5 kHz relative to all of it, in dB, of a signal (a click is broadband).
double high_band_db(const std::vector<float>& x) {
  const auto p = va::testing::power_spectrum(x);
  double all = 0, high = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    all += p[k];
    if (k * 48000.0 / static_cast<double>(x.size()) > 5000) high += p[k];
  }
  return 10 * std::log10(high / all);
}

// A 500 Hz sine circling the head at 2 m once a second (a direct path, its filter and delays
// changing every block): its energy above 5 kHz stays below −85 dB of the total, where a click
// at the block boundaries would put it (measured: −101.7 dB crossfaded and with the delays ramped;
// −64.8 dB switching filters at block boundaries, −56.7 dB stepping the delays; −135.1 held still,
// −137.8 before the ears went through the FFT in pairs: rounding).
TEST(Binaural, AMovingSourceGlidesFromFilterToFilter) {
  auto render = [](bool moving) {
    va::Engine e({.max_voices = 2, .distance = {va::DistanceLaw::none}, .propagation_delay = false},
                 std::make_unique<va::BinauralRenderer>(3, va::BinauralRenderer::default_sofa_path(), 48000.0f, 128));
    va::VoiceParams p{.frequency = 500.0f, .gain_db = -6.0f, .attack = 0.0f};
    EXPECT_TRUE(e.command_queue(0).try_enqueue(va::Command::voice_on(0, 0, p, {0, 0, -2})));
    va::OfflineRenderer r(e, 60.0);
    std::vector<float> left;
    r.render(
        2 * 48000,
        [&](std::int64_t, std::int64_t t_end) {
          const float a = moving ? 2 * std::numbers::pi_v<float> * static_cast<float>(t_end) / 48000.0f : 1.0f;
          auto& f = e.snapshots().writer();
          f.time = t_end, f.count = 1, f.sources[0] = {.id = 0, .position = {2 * std::sin(a), 0, -2 * std::cos(a)}};
          e.snapshots().publish();
        },
        [&](const float* const* out, int n) { left.insert(left.end(), out[0], out[0] + n); });
    EXPECT_EQ(e.direct_slot_of(0), 0);
    return std::vector<float>(left.begin() + 4800, left.end());
  };
  const double still = high_band_db(render(false)), moving = high_band_db(render(true));
  std::printf("energy above 5 kHz: still %.1f dB, moving %.1f dB\n", still, moving);
  EXPECT_LT(moving, -85.0);
  EXPECT_LT(still, -120.0);
}

// One direct slot, a 500 Hz sine at 2 m, 60° left, and a silent source that comes nearer (1 m) for
// half a second and goes back (3 m): the sine leaves the direct path for the bed and comes back,
// crossfading over 20 ms each time — its energy above 5 kHz stays below −100 dB (measured −109.6;
// crossfading within one block, −91.9).
TEST(Binaural, LeavingAndTakingADirectPathCrossfades) {
  va::Engine e(
      {.max_voices = 2, .distance = {va::DistanceLaw::none}, .propagation_delay = false},
      std::make_unique<va::BinauralRenderer>(3, va::BinauralRenderer::default_sofa_path(), 48000.0f, 128, 50, 1));
  auto place = [&](float other) {
    auto& f = e.snapshots().writer();
    f.time = e.now(), f.count = 2;
    f.sources[0] = {.id = 0, .position = 2.0f * va::adm_to_engine(va::adm_direction(60, 0))};
    f.sources[1] = {.id = 1, .position = {0, 0, -other}};
    e.snapshots().publish();
  };
  place(3.0f);
  ASSERT_TRUE(e.command_queue(0).try_enqueue(va::Command::voice_on(0, 0, {.frequency = 500.0f, .attack = 0.0f})));
  ASSERT_TRUE(e.command_queue(0).try_enqueue(va::Command::voice_on(1, 0, {.gain_db = -400.0f})));  // silent
  std::vector<float> l(128), r(128), left;
  float* out[2] = {l.data(), r.data()};
  std::vector<int> held;
  for (int b = 0; b < 3 * 188; ++b) {
    if (b == 188) place(1.0f);
    if (b == 2 * 188) place(3.0f);
    e.process(out, 128);
    left.insert(left.end(), l.begin(), l.end());
    if (b % 188 == 150) held.push_back(e.direct_slot_of(0));
  }
  EXPECT_EQ(held, (std::vector<int>{0, -1, 0}));
  const double high = high_band_db(std::vector<float>(left.begin() + 4800, left.end()));
  std::printf("energy above 5 kHz through two crossfades: %.1f dB\n", high);
  EXPECT_LT(high, -100.0);
}

// Ten sources 1 … 10 m away and 8 direct slots: the 8 nearest take them. When the farthest comes
// to 0.5 m it takes one and the then farthest holder (8 m) gives its up (after its crossfade).
TEST(Binaural, TheNearestSourcesTakeTheDirectPaths) {
  va::Engine e({.max_voices = 16, .max_sources = 16, .distance = {va::DistanceLaw::none}, .propagation_delay = false},
               std::make_unique<va::BinauralRenderer>(3, va::BinauralRenderer::default_sofa_path(), 48000.0f, 128));
  auto place = [&](float far) {
    auto& f = e.snapshots().writer();
    f.time = e.now(), f.count = 10;
    for (std::uint32_t id = 0; id < 10; ++id) {
      const float d = id == 9 ? far : static_cast<float>(id + 1);
      f.sources[id] = {.id = id, .position = {d * std::sin(0.6f * id), 0, -d * std::cos(0.6f * id)}};
    }
    e.snapshots().publish();
  };
  place(10.0f);
  for (std::uint32_t id = 0; id < 10; ++id)
    ASSERT_TRUE(e.command_queue(0).try_enqueue(va::Command::voice_on(id, 0, {.waveform = va::Waveform::pink_noise})));
  std::vector<float> l(128), r(128);
  float* out[2] = {l.data(), r.data()};
  for (int b = 0; b < 4; ++b) e.process(out, 128);
  for (std::uint32_t id = 0; id < 10; ++id) EXPECT_EQ(e.direct_slot_of(id) >= 0, id < 8) << id;
  place(0.5f);
  for (int b = 0; b < 20; ++b) e.process(out, 128);  // 20 ms crossfades out and in
  for (std::uint32_t id = 0; id < 10; ++id) EXPECT_EQ(e.direct_slot_of(id) >= 0, id < 7 || id == 9) << id;
}

}  // namespace
