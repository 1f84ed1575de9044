// Band-limited oscillators: sine, saw, square, triangle, phase φ in turns, φ[n+1] = φ[n] + f/fs.
//
// Saw and square subtract the 2-point PolyBLEP residual at each jump (height h, τ = distance to
// the jump in samples): h/2 · (1+τ)² before it, -h/2 · (1-τ)² after it (Välimäki & Huovilainen).
// The triangle 1 - 4|φ - ½| adds its integral, the PolyBLAMP residual s·(1-|τ|)³/6, at each corner
// where the slope per sample changes by s = ±8 f/fs. Sine is sin_turns (polynomial, vectorises).
//
//   versor::audio::Oscillator osc;
//   osc.init(48000.0f);
//   osc.set_waveform(versor::audio::Oscillator::Waveform::saw);
//   osc.set_frequency(440.0f);
//   float x = osc.process();
#pragma once
#include <cmath>
#include <cstdint>
#include <versor/audio/gain.hpp>

namespace versor::audio {

class Oscillator {
 public:
  enum class Waveform : std::uint8_t { sine, saw, square, triangle };

  void init(float sample_rate) noexcept {
    sample_rate_ = sample_rate;
    phase_ = 0.0;
    set_frequency(440.0f);
  }
  void set_waveform(Waveform w) noexcept { wave_ = w; }
  void set_frequency(float hz) noexcept { inc_ = hz / sample_rate_; }
  void set_phase(double turns) noexcept { phase_ = turns - std::floor(turns); }
  [[nodiscard]] double phase() const noexcept { return phase_; }
  [[nodiscard]] Waveform waveform() const noexcept { return wave_; }

  [[nodiscard]] float process() noexcept {
    const float y = sample(static_cast<float>(phase_), inc_);
    advance(inc_);
    return y;
  }

  // A block whose phase increment moves linearly from the current frequency to hz_end (glides
  // stay continuous across blocks); the sine path has no branches and vectorises.
  void process_block(float* out, int n, float hz_end) noexcept {
    const float inc0 = inc_, inc1 = hz_end / sample_rate_;
    const float dinc = n > 0 ? (inc1 - inc0) / static_cast<float>(n) : 0.0f;
    const float p0 = static_cast<float>(phase_);
    if (wave_ == Waveform::sine) {
      for (int i = 0; i < n; ++i) {
        const float fi = static_cast<float>(i);
        out[i] = sin_turns(p0 + fi * inc0 + 0.5f * fi * (fi - 1.0f) * dinc);
      }
      const double nd = n;
      phase_ += nd * inc0 + 0.5 * nd * (nd - 1.0) * dinc;
      phase_ -= std::floor(phase_);
    } else {
      // φ(i) = frac(φ0 + i·inc0 + ½ i(i-1)·dinc) in double and dt(i) = inc0 + i·dinc, each sample
      // from its index rather than from the one before, so the loop vectorises (one per waveform; the
      // phases stay far below floor_small's 2³¹)
      const double ph0 = phase_;
      auto run = [&](auto wave) {
        for (int i = 0; i < n; ++i) {
          const double fi = i, f = ph0 + fi * inc0 + 0.5 * fi * (fi - 1.0) * dinc;
          out[i] = wave(static_cast<float>(f - floor_small(f)), inc0 + static_cast<float>(i) * dinc);
        }
      };
      switch (wave_) {
        case Waveform::saw:
          run([](float p, float dt) { return saw(p, dt); });
          break;
        case Waveform::square:
          run([](float p, float dt) { return square(p, dt); });
          break;
        default:
          run([](float p, float dt) { return triangle(p, dt); });
          break;
      }
      const double nd = n;
      phase_ += nd * inc0 + 0.5 * nd * (nd - 1.0) * dinc;
      phase_ -= std::floor(phase_);
    }
    inc_ = inc1;
  }

  // The phase bookkeeping of process_block without the samples: the block's start phase, increment
  // and increment slope (φ(i) = φ0 + i·inc0 + ½ i(i-1)·dinc), for retarded-time evaluation.
  void advance_block(int n, float hz_end, double& phase0, float& inc0, float& dinc) noexcept {
    phase0 = phase_;
    inc0 = inc_;
    const float inc1 = hz_end / sample_rate_;
    dinc = n > 0 ? (inc1 - inc0) / static_cast<float>(n) : 0.0f;
    const double nd = n;
    phase_ += nd * inc0 + 0.5 * nd * (nd - 1.0) * dinc;
    phase_ -= std::floor(phase_);
    inc_ = inc1;
  }

  // Residuals (τ in [0,1) samples from the discontinuity on either side), branch-free (selects) so
  // that block loops over them vectorise; dt ≤ 0 (no frequency) gives 0, as no jump comes near.
  [[nodiscard]] static float poly_blep(float t, float dt) noexcept {
    const float a = t / dt, b = (t - 1.0f) / dt;
    const float before = a + a - a * a - 1.0f;  // -(1-τ)²
    const float after = b * b + b + b + 1.0f;   // (1+τ)²
    return t < dt ? before : t > 1.0f - dt ? after : 0.0f;
  }
  [[nodiscard]] static float poly_blamp(float t, float dt) noexcept {
    const float u = t < dt ? 1.0f - t / dt : 1.0f - (1.0f - t) / dt;
    return t < dt || t > 1.0f - dt ? u * u * u / 6.0f : 0.0f;
  }
  // The waveforms at phase p ∈ [0, 1) with phase increment dt per sample.
  [[nodiscard]] static float saw(float p, float dt) noexcept {
    return 2.0f * p - 1.0f - poly_blep(p, dt);  // jump of -2 at φ = 0
  }
  [[nodiscard]] static float square(float p, float dt) noexcept {
    const float naive = p < 0.5f ? 1.0f : -1.0f;
    float q = p + 0.5f;
    q -= floor_small(q);
    return naive + poly_blep(p, dt) - poly_blep(q, dt);  // +2 at 0, -2 at ½
  }
  [[nodiscard]] static float triangle(float p, float dt) noexcept {
    const float naive = 1.0f - 4.0f * std::fabs(p - 0.5f);
    float q = p + 0.5f;
    q -= floor_small(q);
    const float s = 8.0f * dt;  // slope change per sample: +s at φ = 0, -s at φ = ½
    return naive + s * poly_blamp(p, dt) - s * poly_blamp(q, dt);
  }

 private:
  [[nodiscard]] float sample(float p, float dt) const noexcept {
    switch (wave_) {
      case Waveform::sine:
        return sin_turns(p);
      case Waveform::saw:
        return saw(p, dt);
      case Waveform::square:
        return square(p, dt);
      case Waveform::triangle:
        return triangle(p, dt);
    }
    return 0.0f;
  }
  void advance(float inc) noexcept {
    phase_ += inc;
    if (phase_ >= 1.0) phase_ -= 1.0;
    if (phase_ < 0.0) phase_ += 1.0;
  }

  float sample_rate_ = 48000.0f, inc_ = 0.0f;
  double phase_ = 0.0;
  Waveform wave_ = Waveform::sine;
};

}  // namespace versor::audio
