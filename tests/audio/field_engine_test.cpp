// Sound fields played by the engine (field.hpp): an AmbiX file through binaural, stereo and AmbiX out,
// turned and boosted; errors; underruns. Everything runs under the allocation hook (alloc_hook.cpp).
#include <gtest/gtest.h>
#include <mysofa.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>
#include <versor/audio/ambisonics.hpp>
#include <versor/audio/binaural.hpp>
#include <versor/audio/engine.hpp>
#include <versor/audio/field.hpp>
#include <versor/audio/offline.hpp>
#include <versor/audio/sound_file.hpp>
#include <versor/audio/stereo.hpp>

namespace va = versor::audio;
namespace hoa = versor::audio::hoa;
namespace fs = std::filesystem;
using RotD = versor::ga::cga_t::Rot<double>;
using VecD = versor::ga::cga_t::Vec<double>;

namespace {

constexpr double pi = std::numbers::pi;

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "versor_field_test";
  fs::create_directories(dir);
  return dir / name;
}

// White noise from the ADM direction u, encoded in AmbiX of the order, `seconds` long, into a file.
fs::path write_plane_wave(const std::string& name, int order, const va::Vec& u, double seconds, int rate = 48000,
                          int channels = 0) {
  const fs::path path = temp_file(name);
  const int k = channels ? channels : hoa::channels(order);
  va::SoundFileWriter w(path.string(), k, rate, 4096, channels ? va::ChannelLabels{} : va::ambisonic_labels(order));
  float y[16] = {};
  va::hoa::sn3d(order, u, y);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> noise(-0.25f, 0.25f);
  const int frames = static_cast<int>(seconds * rate);
  std::vector<float> data(static_cast<std::size_t>(k * frames));
  for (int i = 0; i < frames; ++i) {
    const float s = noise(rng);
    for (int c = 0; c < k; ++c) data[static_cast<std::size_t>(i * k + c)] = (c < 16 ? y[c] : 0.0f) * s;
  }
  w.write_interleaved(data.data(), frames);
  w.close();
  return path;
}

struct Cues {
  double itd_ms = 0, ild_db = 0;
};
// The lag of the interaural cross-correlation's maximum within ±1 ms (a parabola for the fraction), and
// the energy ratio — the estimator of binaural_test.cpp.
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

// The SOFA set's own cues at the measurement nearest the ADM direction u (libmysofa, here).
Cues sofa_cues(const va::Vec& u) {
  int length = 0, err = 0;
  MYSOFA_EASY* easy = mysofa_open(va::BinauralRenderer::default_sofa_path().c_str(), 48000.0f, &length, &err);
  EXPECT_NE(easy, nullptr);
  if (!easy) return {};
  std::vector<float> l(static_cast<std::size_t>(length)), r(l.size());
  float dl = 0, dr = 0;
  mysofa_getfilter_float_nointerp(easy, u[0], u[1], u[2], l.data(), r.data(), &dl, &dr);
  mysofa_close(easy);
  return cues(l, r);
}

// exp(−θ/2 B) about the unit engine axis a (docs/algebra.md).
RotD rotor(double ax, double ay, double az, double angle) {
  const double c = std::cos(angle / 2), s = std::sin(angle / 2);
  return RotD(c, -s * az, s * ay, -s * ax);
}

// Renders `blocks` blocks; keeps the ears after the first `skip`.
std::vector<std::vector<float>> run(va::Engine& e, int blocks, int skip,
                                    const std::function<void(int)>& each = nullptr) {
  const int no = e.output_channels();
  std::vector<std::vector<float>> buffers(static_cast<std::size_t>(no), std::vector<float>(128));
  std::vector<float*> out;
  for (auto& b : buffers) out.push_back(b.data());
  std::vector<std::vector<float>> kept(static_cast<std::size_t>(no));
  for (int b = 0; b < blocks; ++b) {
    if (each) each(b);
    e.wait_for_fields(128);
    e.process(out.data(), 128);
    if (b < skip) continue;
    for (int c = 0; c < no; ++c)
      kept[static_cast<std::size_t>(c)].insert(kept[static_cast<std::size_t>(c)].end(),
                                               buffers[static_cast<std::size_t>(c)].begin(),
                                               buffers[static_cast<std::size_t>(c)].end());
  }
  return kept;
}

std::unique_ptr<va::Engine> binaural_engine() {
  return std::make_unique<va::Engine>(
      va::EngineConfig{.max_voices = 2, .distance = {va::DistanceLaw::none}, .propagation_delay = false},
      std::make_unique<va::BinauralRenderer>(3, va::BinauralRenderer::default_sofa_path(), 48000.0f, 128, 50, 0));
}

double rms_difference(const std::vector<float>& a, const std::vector<float>& b, double* level = nullptr) {
  double d = 0, s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * double(a[i] - b[i]), s += double(b[i]) * b[i];
  if (level) *level = std::sqrt(s / a.size());
  return std::sqrt(d / std::max(s, 1e-30));
}

}  // namespace

// An AmbiX file of noise from the front, played through binaural and turned by a quarter turn about the
// vertical, is heard on the left: its ears are those of the same noise encoded on the left (to 1e-4),
// and its interaural cues lead and are louder on the left, near the SOFA set's at 90° (within what the
// order-3 bed reaches there: ITD 0.51 of 0.72 ms, docs/audio.md); unturned it is heard in front.
TEST(FieldPlayback, AQuarterTurnMovesAnAmbixSourceFromFrontToLeft) {
  const auto front = write_plane_wave("front.wav", 3, va::adm_direction(0, 0), 1.0);
  const auto left = write_plane_wave("left.wav", 3, va::adm_direction(90, 0), 1.0);
  const auto play = [](const fs::path& file, const RotD& r) {
    auto e = binaural_engine();
    va::SoundField field(std::make_unique<va::AmbixStream>(file.string(), 48000, false));
    field.set(va::sphere_rotor(r), 1.0f, 0);
    EXPECT_TRUE(e->attach_field(&field));
    auto ears = run(*e, 150, 20);
    e->detach_field(&field);
    return ears;
  };
  const auto turned = play(front, rotor(0, 1, 0, pi / 2));
  const auto straight = play(front, RotD(1, 0, 0, 0));
  const auto reference = play(left, RotD(1, 0, 0, 0));
  double level = 0;
  EXPECT_LT(rms_difference(turned[0], reference[0], &level), 1e-4);
  EXPECT_LT(rms_difference(turned[1], reference[1]), 1e-4);
  EXPECT_GT(level, 1e-3);
  const Cues heard = cues(turned[0], turned[1]), ahead = cues(straight[0], straight[1]);
  const Cues set = sofa_cues(va::adm_direction(90, 0)), set_front = sofa_cues(va::adm_direction(0, 0));
  std::printf(
      "turned: ITD %.3f ms, ILD %.2f dB; the set at 90°: %.3f ms, %.2f dB; ahead %.3f ms, %.2f dB (set %.3f, %.2f)\n",
      heard.itd_ms, heard.ild_db, set.itd_ms, set.ild_db, ahead.itd_ms, ahead.ild_db, set_front.itd_ms,
      set_front.ild_db);
  EXPECT_GT(set.itd_ms, 0.5);  // the set's left leads: the estimator's sign
  EXPECT_NEAR(heard.itd_ms, set.itd_ms, 0.3 * set.itd_ms);
  EXPECT_GT(heard.ild_db, 0.5 * set.ild_db);
  EXPECT_NEAR(ahead.itd_ms, set_front.itd_ms, 0.03);
  EXPECT_NEAR(ahead.ild_db, set_front.ild_db, 1.5);
}

// Turned and boosted every block, under the allocation hook: the output stays finite, and once the path
// lands the block's matrix is g M(V) of the last state.
TEST(FieldPlayback, AFieldMovingEveryBlockNeverAllocatesAndLandsOnItsMatrix) {
  const auto file = write_plane_wave("moving.wav", 3, va::adm_direction(30, 10), 1.0);
  auto e = binaural_engine();
  va::SoundField field(std::make_unique<va::AmbixStream>(file.string(), 48000, true));
  ASSERT_TRUE(e->attach_field(&field));
  va::SphereVersor last;
  const auto ears = run(*e, 300, 0, [&](int b) {
    last =
        va::SphereVersor(va::sphere_rotor(rotor(0, 1, 0, 0.05 * b)) * va::sphere_boost(VecD(0, 0, -0.01 * (b % 50))));
    field.set(last, 0.5f, e->now() + 128);
  });
  for (const auto& ch : ears)
    for (float x : ch) ASSERT_TRUE(std::isfinite(x));
  hoa::SphereMapper mapper(3);
  std::vector<double> m(256);
  mapper.matrix(va::lorentz_of(va::sphere_normalised(last)), hoa::Weight::dominance, m.data());
  const auto& t = field.last_matrix();
  for (int i = 0; i < 256; ++i)
    EXPECT_NEAR(t[static_cast<std::size_t>(i)], 0.5 * m[static_cast<std::size_t>(i)], 1e-5) << i;
  EXPECT_EQ(field.stream()->underruns(), 0u);
  e->detach_field(&field);
}

// Through stereo the field is decoded to virtual sources and panned: a field from the left is left,
// from the front centred, and its level is that of a plane wave (power 1 over the sphere on average).
TEST(FieldPlayback, StereoHearsTheFieldWhereItIs) {
  const auto play = [](const va::Vec& u) {
    const auto file = write_plane_wave("stereo.wav", 2, u, 0.5);
    va::Engine e({.max_voices = 2}, std::make_unique<va::StereoPanner>());
    va::SoundField field(std::make_unique<va::AmbixStream>(file.string(), 48000, false));
    EXPECT_TRUE(e.attach_field(&field));
    auto out = run(e, 100, 10);
    e.detach_field(&field);
    double l = 0, r = 0;
    for (std::size_t i = 0; i < out[0].size(); ++i)
      l += out[0][i] * double(out[0][i]), r += out[1][i] * double(out[1][i]);
    return 10 * std::log10(l / r);
  };
  const double left = play(va::adm_direction(90, 0)), ahead = play(va::adm_direction(0, 0));
  std::printf("stereo: left field %.2f dB L/R, front %.2f dB\n", left, ahead);
  EXPECT_GT(left, 10.0);
  EXPECT_NEAR(ahead, 0.0, 0.2);
}

// The engine's own bus as the field: on AmbiX out a voice in front, the bus turned a quarter turn, reads
// as a plane wave from the left (W = Y, X = Z = 0).
TEST(FieldPlayback, TheEnginesBusTurnedMovesItsVoices) {
  va::Engine e({.max_voices = 2, .distance = {va::DistanceLaw::none}, .propagation_delay = false},
               std::make_unique<va::AmbisonicEncoder>(3));
  va::SoundField bus(3);
  bus.set(va::sphere_rotor(rotor(0, 1, 0, pi / 2)), 1.0f, 0);
  ASSERT_TRUE(e.attach_field(&bus));
  ASSERT_TRUE(e.command_queue(0).try_enqueue(
      va::Command::voice_on(0, 0, {.waveform = va::Waveform::white_noise, .attack = 0.0f}, va::Vec(0, 0, -2))));
  const auto out = run(e, 20, 4);
  double w = 0, y = 0, x = 0, z = 0;
  for (std::size_t i = 0; i < out[0].size(); ++i)
    w += std::fabs(out[0][i]), y += std::fabs(out[1][i] - out[0][i]), z += std::fabs(out[2][i]),
        x += std::fabs(out[3][i]);
  EXPECT_GT(w, 1.0);
  EXPECT_LT(y / w, 1e-5);
  EXPECT_LT(x / w, 1e-5);
  EXPECT_LT(z / w, 1e-5);
  e.detach_field(&bus);
  va::Engine stereo({}, std::make_unique<va::StereoPanner>());
  va::SoundField on_stereo(3);
  EXPECT_THROW(stereo.attach_field(&on_stereo), std::invalid_argument);
}

// Bad files are one clear error each, naming the file.
TEST(FieldPlayback, BadFilesAreClearErrors) {
  const auto expect_error = [](const std::string& path, int rate, const std::string& part) {
    try {
      va::AmbixStream s(path, rate, false);
      ADD_FAILURE() << "no error for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  expect_error(temp_file("missing.wav").string(), 48000, "cannot read it");
  expect_error(write_plane_wave("five.wav", 1, va::adm_direction(0, 0), 0.1, 48000, 5).string(), 48000,
               "it has 5 channels; an AmbiX bed of order 1, 2 or 3 has (N+1)² = 4, 9 or 16");
  expect_error(write_plane_wave("rate.wav", 1, va::adm_direction(0, 0), 0.1, 44100).string(), 48000,
               "its sample rate is 44100 Hz, the engine's 48000 Hz");
}

// The audio thread never waits for the disk: taking more than the reader has put in the ring gives silence
// for the rest and counts an underrun (the reader sleeps 2 ms when the ring is full, so a second block
// taken at once finds it short); a file played to its end is not an underrun.
TEST(FieldPlayback, AnUnderrunIsCountedNotWaitedFor) {
  const auto file = write_plane_wave("long.wav", 1, va::adm_direction(0, 0), 2.0);
  va::AmbixStream s(file.string(), 48000, false, 0.1);  // 4800 frames, filled in chunks of 1024: 4096
  std::vector<float> storage(4 * 8192);
  float* out[4] = {&storage[0], &storage[8192], &storage[16384], &storage[24576]};
  s.pull(out, 4096);
  EXPECT_EQ(s.underruns(), 0u);
  for (int k = 0; k < 3; ++k) s.pull(out, 4096);
  EXPECT_GE(s.underruns(), 1u);
  EXPECT_GT(s.frames_missed(), 0u);
  const auto short_file = write_plane_wave("short.wav", 1, va::adm_direction(0, 0), 0.05);
  va::AmbixStream t(short_file.string(), 48000, false);
  t.wait_ready(4800);
  t.pull(out, 4800);
  EXPECT_TRUE(t.ended());
  EXPECT_EQ(t.underruns(), 0u);
  EXPECT_NE(out[0][2399], 0.0f);  // the file's last frame
  EXPECT_EQ(out[0][2400], 0.0f);  // past its 2400 frames: silence
  EXPECT_NE(out[0][100], 0.0f);
}
