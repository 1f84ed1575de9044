// Gain in decibels: g = 10^(dB/20), dB = 20 log10(g); -inf dB (silence) is g = 0.
//
//   float g = versor::audio::db_to_gain(-6.0f);   // 0.501
//   float d = versor::audio::gain_to_db(0.5f);    // -6.02
#pragma once
#include <cmath>
#include <limits>
#include <numbers>

namespace versor::audio {

[[nodiscard]] inline float db_to_gain(float db) noexcept {
  return db <= -std::numeric_limits<float>::max() ? 0.0f : std::pow(10.0f, db * 0.05f);
}
[[nodiscard]] inline float gain_to_db(float g) noexcept {
  return g <= 0.0f ? -std::numeric_limits<float>::infinity() : 20.0f * std::log10(g);
}

// ⌊x⌋ for |x| < 2³¹ through an integer conversion: std::floor does not vectorise unless
// -fno-trapping-math is given, this does.
[[nodiscard]] inline float floor_small(float x) noexcept {
  const float t = static_cast<float>(static_cast<int>(x));
  return t > x ? t - 1.0f : t;
}
// The same in double, for |x| < 2³¹ (SSE2 has the packed conversions both ways, and no packed floor).
[[nodiscard]] inline double floor_small(double x) noexcept {
  const double t = static_cast<double>(static_cast<int>(x));
  return t > x ? t - 1.0 : t;
}

// x rounded to the nearest integer (ties to even) for |x| < 2²²: adding 1.5·2²³ leaves no fraction
// bits, subtracting it back is exact. Two additions on every target (std::nearbyint is one
// instruction with SSE4.1, but GCC will not if-convert a loop with conditional stores around it).
[[nodiscard]] inline float round_nearest(float x) noexcept {
  constexpr float shift = 12582912.0f;  // 1.5 · 2²³
  return (x + shift) - shift;
}

// sin(2πx) for |x| < 2²², branch-free so loops over it vectorise. r = x − round(x) ∈ [−½, ½], a = |r|; with
// t = 1 − 4a, sin 2πa = cos(πt/2) = (1 − t²) Q(t²) and 1 − t² = 8a(1 − 2a) (no cancellation near the
// zeros, so the error stays relative there); 8Q is a degree-4 least-squares fit to 8 cos(πt/2)/(1 − t²)
// on Chebyshev nodes with Q(0) = 1 held (|sin error| < 3e-10 before float rounding, which is ~1e-7).
// Exactly 0 at x = 0 and ±½, exactly ±1 at x = ±¼. 13 operations.
[[nodiscard]] inline float sin_turns(float x) noexcept {
  const float r = x - round_nearest(x);
  const float a = std::fabs(r);
  const float t = 1.0f - 4.0f * a, w = t * t;
  const float q8 = 8.0f + w * (-1.8696043023734656f +
                               w * (0.15975039621664414f + w * (-0.0071512861434452415f + w * 0.00019059730126048748f)));
  return std::copysign(a * (1.0f - 2.0f * a) * q8, r);
}

}  // namespace versor::audio
