// Two-operator FM (phase modulation, Chowning): y = sin(2π φc + I sin(2π φm)), fm = ratio · fc.
// Its spectrum has lines at fc + k fm with amplitudes J_k(I) (Bessel functions of the first kind).
//
//   versor::audio::Fm2 fm;
//   fm.init(48000.0f);
//   fm.set_frequency(220.0f); fm.set_ratio(2.0f); fm.set_index(1.5f);
//   float x = fm.process();
#pragma once
#include <cmath>
#include <numbers>
#include <versor/audio/gain.hpp>

namespace versor::audio {

class Fm2 {
 public:
  void init(float sample_rate) noexcept {
    sample_rate_ = sample_rate;
    carrier_ = modulator_ = 0.0;
    set_frequency(440.0f);
  }
  void set_frequency(float hz) noexcept { hz_ = hz; }
  void set_ratio(float r) noexcept { ratio_ = r; }
  void set_index(float i) noexcept { index_ = i; }
  [[nodiscard]] float frequency() const noexcept { return hz_; }

  [[nodiscard]] float process() noexcept {
    const float y = sin_turns(static_cast<float>(carrier_) +
                              index_ / (2 * std::numbers::pi_v<float>)*sin_turns(static_cast<float>(modulator_)));
    step(hz_ / sample_rate_);
    return y;
  }
  // A block with the carrier frequency moving linearly to hz_end.
  // Each sample's phases from its index, so the loop vectorises: with S(i) = i·inc0 + ½ i(i-1)·dinc
  // (the carrier's advance over i samples), φc(i) = frac(φc + S(i)), φm(i) = frac(φm + ratio·S(i)).
  void process_block(float* out, int n, float hz_end) noexcept {
    const float inc0 = hz_ / sample_rate_;
    const float dinc = n > 0 ? (hz_end - hz_) / sample_rate_ / static_cast<float>(n) : 0.0f;
    const double c0 = carrier_, m0 = modulator_, ratio = ratio_;
    const float k = index_ / (2 * std::numbers::pi_v<float>);
    for (int i = 0; i < n; ++i) {
      const double fi = i, advance = fi * inc0 + 0.5 * fi * (fi - 1.0) * dinc;
      const double c = c0 + advance, m = m0 + ratio * advance;
      out[i] =
          sin_turns(static_cast<float>(c - floor_small(c)) + k * sin_turns(static_cast<float>(m - floor_small(m))));
    }
    const double nd = n, advance = nd * inc0 + 0.5 * nd * (nd - 1.0) * dinc;
    carrier_ = c0 + advance;
    carrier_ -= std::floor(carrier_);
    modulator_ = m0 + ratio * advance;
    modulator_ -= std::floor(modulator_);
    hz_ = hz_end;
  }

 private:
  void step(float inc) noexcept {
    carrier_ += inc;
    carrier_ -= std::floor(carrier_);
    modulator_ += inc * ratio_;
    modulator_ -= std::floor(modulator_);
  }
  float sample_rate_ = 48000.0f, hz_ = 440.0f, ratio_ = 1.0f, index_ = 0.0f;
  double carrier_ = 0.0, modulator_ = 0.0;
};

}  // namespace versor::audio
