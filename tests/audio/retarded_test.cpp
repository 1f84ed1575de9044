// A moving source is heard from where it was when the sound left it: level, direction and air
// absorption at the emission time, the same retarded time as the phase. Against the analytic
// solution for a source at constant velocity: heard at t, emitted at t_e with
//   c (t − t_e) = |p(t_e)|,  p(t) = p0 + v t,
// i.e. with X = p(t) and s = t − t_e:  (c² − |v|²) s² + 2 (X·v) s − |X|² = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>
#include <versor/audio/engine.hpp>
#include <versor/audio/offline.hpp>
#include <versor/audio/stereo.hpp>

namespace va = versor::audio;

namespace {
constexpr double fs = 48000.0, c = 343.0, pi = std::numbers::pi;

struct Motion {  // ADM axes, metres and m/s
  double x0, y0, vx, vy;
};

// s = t − t_e for the source heard at t.
double retarded_delay(const Motion& m, double t) {
  const double x = m.x0 + m.vx * t, y = m.y0 + m.vy * t, xv = x * m.vx + y * m.vy, v2 = m.vx * m.vx + m.vy * m.vy;
  return (-xv + std::sqrt(xv * xv + (c * c - v2) * (x * x + y * y))) / (c * c - v2);
}

// Renders a source on `m` (a sine of f Hz at 0 dB from sample 0, inverse law from 1 m) for `frames`,
// stereo; `air` turns on air absorption. Snapshots at 60 fps carry the exact position and velocity.
std::vector<std::vector<float>> render(const Motion& m, double f, int frames, bool retarded_sines, bool air,
                                       float max_delay_s = 0.3f, std::optional<versor::ga::Isa> isa = {}) {
  va::Engine e({.max_voices = 2, .max_delay_s = max_delay_s, .retarded_sines = retarded_sines, .isa = isa},
               std::make_unique<va::StereoPanner>());
  va::VoiceParams p{.frequency = static_cast<float>(f), .gain_db = 0.0f, .attack = 0.0f, .decay = 0.0f};
  auto engine_position = [&](double t) {  // engine = (−y_a, z_a, −x_a)
    return va::Vec(static_cast<float>(-(m.y0 + m.vy * t)), 0.0f, static_cast<float>(-(m.x0 + m.vx * t)));
  };
  EXPECT_TRUE(
      e.command_queue(0).try_enqueue(va::Command::voice_on(0, 0, p, engine_position(0), {.air_absorption = air})));
  va::OfflineRenderer r(e, 60.0);
  std::vector<std::vector<float>> out(2);
  r.render(
      frames,
      [&](std::int64_t, std::int64_t t_end) {
        auto& fr = e.snapshots().writer();
        fr.time = t_end, fr.count = 1;
        fr.sources[0] = {.id = 0,
                         .position = engine_position(static_cast<double>(t_end) / fs),
                         .velocity = va::Vec(static_cast<float>(-m.vy), 0.0f, static_cast<float>(-m.vx))};
        e.snapshots().publish();
      },
      [&](const float* const* o, int n) {
        for (int ch = 0; ch < 2; ++ch) out[ch].insert(out[ch].end(), o[ch], o[ch] + n);
      });
  return out;
}

// A source passing 3 m to the left at 20 m/s, from 20 m ahead to 20 m behind: every heard sample,
// in both ears, is (1/R_e) g(u_e) sin 2πf t_e with R_e = c s, u_e = p(t_e)/R_e and g the equal-power
// pan of u_e's lateral component. Level, direction and phase all at the emission time (the level at
// the current position is 0.5 dB off approaching at t = 1 s, and d/(c + v·u) misses the delay of
// oblique motion by (v/c)² of itself).
void passing(bool retarded_sines, std::optional<versor::ga::Isa> isa = {}) {
  const Motion m{20.0, 3.0, -20.0, 0.0};
  const double f = 250.0;
  const auto out = render(m, f, static_cast<int>(2 * fs), retarded_sines, false, 0.3f, isa);
  double worst = 0;
  for (int i = static_cast<int>(0.2 * fs); i < static_cast<int>(1.9 * fs); ++i) {
    const double t = i / fs, s = retarded_delay(m, t), te = t - s;
    const double y = m.y0 + m.vy * te, r = c * s;
    const double theta = pi / 4 * (1 - y / r), wave = std::sin(2 * pi * f * te) / r;
    worst = std::max(worst, std::fabs(out[0][i] - std::cos(theta) * wave) * r);
    worst = std::max(worst, std::fabs(out[1][i] - std::sin(theta) * wave) * r);
  }
  // Relative to the level 1/R_e; measured 7.8e-4, the delay's linear ramp across a block (before:
  // 0.060, the level and direction of the current position and the delay d/(c + v·u)).
  EXPECT_LT(worst, 1e-3) << (retarded_sines ? "retarded sines" : "delay line") << " on "
                         << versor::ga::isa_name(isa.value_or(versor::ga::chosen_isa()));
}
TEST(Retarded, APassingSourceIsHeardFromWhereItWasWhenTheSoundLeftIt) {
  passing(true);
  passing(false);
}
// The same on every instruction set the CPU has (the per-sample loops: audio/src/kernels.hpp).
TEST(Retarded, EveryInstructionSetHearsThePassingSourceSo) {
  for (auto isa : {versor::ga::Isa::scalar, versor::ga::Isa::avx2, versor::ga::Isa::avx512})
    if (versor::ga::isa_supported(isa)) passing(true, isa);
}

// The one-pole air low-pass of distance d (distance.hpp) at the heard frequency.
double air_response(double d, double heard_hz) {
  const double fc = std::min(54772.0 / std::sqrt(d), 0.45 * fs), a = 1 - std::exp(-2 * pi * fc / fs);
  return std::abs(a / (1.0 - (1.0 - a) * std::exp(std::complex<double>(0, -2 * pi * heard_hz / fs))));
}

// Amplitude of the sine of frequency hz in x[from, from + n) by least squares (n whole periods).
double amplitude(const std::vector<float>& x, int from, int n, double hz) {
  double a = 0, b = 0;
  for (int i = from; i < from + n; ++i) {
    a += x[i] * std::sin(2 * pi * hz * i / fs);
    b += x[i] * std::cos(2 * pi * hz * i / fs);
  }
  return 2.0 / n * std::hypot(a, b);
}

// Receding straight ahead from 60 m at 60 m/s: at t = 1 s the sound heard left 0.27 s earlier from
// R_e = 103.6 m (not the 120 m the source has reached), so air absorption filters it as at R_e:
// the ratio of the renders with and without air is the one-pole's response at R_e and the heard
// frequency f/(1 + v/c): −3.831 dB, measured −3.833 (before: −4.274, the air of the current distance).
TEST(Retarded, AirAbsorptionIsThatOfTheEmissionDistance) {
  const Motion m{60.0, 0.0, 60.0, 0.0};
  const double f = 8000.0, heard = f / (1 + 60.0 / c);
  const auto dry = render(m, f, static_cast<int>(1.2 * fs), true, false, 0.5f);
  const auto wet = render(m, f, static_cast<int>(1.2 * fs), true, true, 0.5f);
  const double t = 1.0, r_e = c * retarded_delay(m, t);
  const int n = static_cast<int>(std::lround(20 * fs / heard)) * 12;  // whole periods, ~30 ms around t
  const int from = static_cast<int>(t * fs) - n / 2;
  const double ratio_db = 20 * std::log10(amplitude(wet[0], from, n, heard) / amplitude(dry[0], from, n, heard));
  EXPECT_NEAR(ratio_db, 20 * std::log10(air_response(r_e, heard)), 0.02) << "R_e = " << r_e;
  EXPECT_GT(std::fabs(20 * std::log10(air_response(r_e, heard) / air_response(120.0, heard))), 0.2);
}

}  // namespace
