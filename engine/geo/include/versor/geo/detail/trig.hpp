// The trigonometry of the garden's exponentials and logarithms (internal): sin and cos of one angle in
// one call, and atan2. For double and float they are SLEEF's scalar kernels (Debian libsleef-dev), about
// 60 % of the C library's time here (float sincos excepted: 3.9 ns against 3.0, but its result comes
// back in registers, which lets Gen::mot work beside the call, bench/geo); for long double the C library's.
//
//     sin_cos(x) = {sin x, cos x}   double, float: SLEEF u35, each within 3.5 ulp (SLEEF's stated bound)
//     atan2(y, x)                   double, float: SLEEF u35, within 3.5 ulp (SLEEF's stated bound)
//
// The u35 kernels rather than the 1-ulp u10 ones: u10 sincos costs Gen::mot 4–5 ns more (bench/geo) and
// u10 atan2 is slower than the C library's. The FMA kernels (…purecfma) are taken when the build
// targets FMA (-march=native here), the dispatching ones otherwise. SLEEF's declarations are repeated
// here, guarded as sleef.h guards them, so that a translation unit does not parse sleef.h and
// <x86intrin.h> (~0.25 s each).
#pragma once

#include <cmath>

#ifndef Sleef_double2_DEFINED
#define Sleef_double2_DEFINED
typedef struct {
  double x, y;
} Sleef_double2;
#endif
#ifndef Sleef_double_2_DEFINED
typedef struct {
  double x, y;
} Sleef_double_2;
#define Sleef_double_2_DEFINED
#endif

// sleef.h's own words, const return types and all (its CONST under GCC), so that both may be included;
// the const on a double is ignored, and said to be.
#ifndef Sleef_float2_DEFINED
#define Sleef_float2_DEFINED
typedef struct {
  float x, y;
} Sleef_float2;
#endif
#ifndef Sleef_float_2_DEFINED
typedef struct {
  float x, y;
} Sleef_float_2;
#define Sleef_float_2_DEFINED
#endif

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-qualifiers"
extern "C" {
const Sleef_double_2 Sleef_sincosd1_u35purecfma(double);
const double Sleef_atan2d1_u35purecfma(double, double);
const Sleef_double2 Sleef_sincos_u35(double);
const double Sleef_atan2_u35(double, double);
const Sleef_float_2 Sleef_sincosf1_u35purecfma(float);
const float Sleef_atan2f1_u35purecfma(float, float);
const Sleef_float2 Sleef_sincosf_u35(float);
const float Sleef_atan2f_u35(float, float);
}
#pragma GCC diagnostic pop

namespace versor::geo::detail {

template <class T>
struct SinCos {
  T sin, cos;
};

template <class T>
[[nodiscard]] inline SinCos<T> sin_cos(T x) noexcept {
  return {std::sin(x), std::cos(x)};  // GCC makes one sincos call of these two
}
[[nodiscard]] inline SinCos<double> sin_cos(double x) noexcept {
#if defined(__FMA__)
  const Sleef_double_2 r = Sleef_sincosd1_u35purecfma(x);
#else
  const Sleef_double2 r = Sleef_sincos_u35(x);
#endif
  return {r.x, r.y};
}

[[nodiscard]] inline SinCos<float> sin_cos(float x) noexcept {
#if defined(__FMA__)
  const Sleef_float_2 r = Sleef_sincosf1_u35purecfma(x);
#else
  const Sleef_float2 r = Sleef_sincosf_u35(x);
#endif
  return {r.x, r.y};
}

template <class T>
[[nodiscard]] inline T atan2(T y, T x) noexcept {
  return std::atan2(y, x);
}
[[nodiscard]] inline double atan2(double y, double x) noexcept {
#if defined(__FMA__)
  return Sleef_atan2d1_u35purecfma(y, x);
#else
  return Sleef_atan2_u35(y, x);
#endif
}
[[nodiscard]] inline float atan2(float y, float x) noexcept {
#if defined(__FMA__)
  return Sleef_atan2f1_u35purecfma(y, x);
#else
  return Sleef_atan2f_u35(y, x);
#endif
}

}  // namespace versor::geo::detail
