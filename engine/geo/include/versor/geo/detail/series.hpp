// The series of the garden's exponentials and logarithms (internal): functions whose direct formula
// loses accuracy near 0 (0/0, or a difference of nearly equal terms), by their Taylor series there.
//
//     sinc(x)          = sin x / x               ≈ 1 − x²/6              (|x| < 1e-4)
//     inverse_sinc(x)  = x / sin x               ≈ 1 + x²/6              (|x| < 1e-4)
//     sinhc(x)         = sinh x / x              ≈ 1 + x²/6              (|x| < 1e-4)
//     asinhc(x)        = asinh x / x             ≈ 1                     (|x| < 1e-8)
//     cos_minus_sinc_over_sq(x) = (cos x − sin x / x)/x²   ≈ −1/3 + x²/30 − x⁴/840   (|x| < 1e-2)
//
// Each bound keeps the series' first omitted term under the double's rounding (x⁴/120 at 1e-4 is
// 8e-19; x²/6 at 1e-8 is 2e-17; x⁶/45360 at 1e-2 is 2e-17); above it the direct formula is used. The
// overloads taking sin x and cos x are for callers that know them already (Gen::log of a motor).
//
// Gen::log of a motor needs two of these at once where its plane vanishes, so it takes the wider bound
// 1e-2 with a longer series there (first omitted term at 1e-2: 127x⁸/604800 = 2e-20):
//     inverse_sinc(x) ≈ 1 + x²/6 + 7x⁴/360 + 31x⁶/15120
// (Gen::mot needs none: its formula does not cancel, gen.hpp.) The wide-bound series multiply by their
// coefficients' reciprocals, rounded once at compile time (a relative 1e-16 on terms under 1e-4 of the
// sum), rather than divide.
#pragma once

#include <cmath>

namespace versor::geo::detail {

template <class T>
inline constexpr T sinc_series_bound = T(1e-4);
template <class T>
inline constexpr T asinhc_series_bound = T(1e-8);
template <class T>
inline constexpr T cos_minus_sinc_series_bound = T(1e-2);

template <class T>
[[nodiscard]] T sinc(T x) noexcept {
  return std::abs(x) < sinc_series_bound<T> ? T(1) - x * x / T(6) : std::sin(x) / x;
}
// For 0 ≤ x < π; s = sin x.
template <class T>
[[nodiscard]] T inverse_sinc(T x, T s) noexcept {
  return std::abs(x) < sinc_series_bound<T> ? T(1) + x * x / T(6) : x / s;
}
template <class T>
[[nodiscard]] T inverse_sinc(T x) noexcept {
  return std::abs(x) < sinc_series_bound<T> ? T(1) + x * x / T(6) : x / std::sin(x);
}
template <class T>
[[nodiscard]] T sinhc(T x) noexcept {
  return std::abs(x) < sinc_series_bound<T> ? T(1) + x * x / T(6) : std::sinh(x) / x;
}
template <class T>
[[nodiscard]] T asinhc(T x) noexcept {
  return std::abs(x) < asinhc_series_bound<T> ? T(1) : std::asinh(x) / x;
}
// c = cos x, s = sin x.
template <class T>
[[nodiscard]] T cos_minus_sinc_over_sq(T x, T c, T s) noexcept {
  const T x2 = x * x;
  return std::abs(x) < cos_minus_sinc_series_bound<T> ? T(-1) / T(3) + x2 / T(30) - x2 * x2 / T(840) : (c - s / x) / x2;
}
template <class T>
[[nodiscard]] T cos_minus_sinc_over_sq(T x) noexcept {
  const T x2 = x * x;
  return std::abs(x) < cos_minus_sinc_series_bound<T> ? T(-1) / T(3) + x2 / T(30) - x2 * x2 / T(840)
                                                      : (std::cos(x) - std::sin(x) / x) / x2;
}

// The series of x/sin x at the wider bound (for callers that branch there themselves); x2 = x².
template <class T>
[[nodiscard]] T inverse_sinc_series(T x2) noexcept {
  return T(1) + x2 * (T(1) / T(6) + x2 * (T(7) / T(360) + x2 * (T(31) / T(15120))));
}
// (cos x − sin x/x)/x² by its series; x2 = x².
template <class T>
[[nodiscard]] T cos_minus_sinc_over_sq_series(T x2) noexcept {
  return T(-1) / T(3) + x2 * (T(1) / T(30) - x2 * (T(1) / T(840)));
}

}  // namespace versor::geo::detail
