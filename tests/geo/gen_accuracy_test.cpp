// Gen::mot and Gen::log of a motor to a few ulp, double and float: against the same closed forms
// evaluated in long double (64-bit mantissa) with long Taylor series where they cancel, over a sweep of
// angles |B| from 0 through the series bound (1e-2) to π − 1e-7 and beyond π, each part's error in ulp
// of that part's size. The kernels are within 3.5 ulp (SLEEF's sin/cos/atan2, double) or 1 ulp (the C
// library's float functions); the formulas add a few roundings, and the moment part of the log is a
// difference of terms θ/sin θ times larger than itself, so there its ulp are counted per θ/sin θ
// (which is 3e7 at π − 1e-7). Bounds: 6 ulp for the rotor (bivector) part, 16 for the moment part;
// measured worst: 2.4 and 11 ulp (exp, double), 1.7 and 2.0 (log, double).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>
#include <versor/cga.hpp>

namespace {
using versor::ga::cga_t::Dll;
using versor::ga::cga_t::Mot;
namespace Gen = versor::geo::Gen;
using LD = long double;

// sin x/x = Σ (−1)ⁿ x²ⁿ/(2n+1)!  and  (cos x − sin x/x)/x² = Σ_{n≥1} (−1)ⁿ 2n x²ⁿ⁻²/(2n+1)!, summed to
// 14 terms below 0.5 (last term under 1e-40), direct in long double above.
LD sinc_ld(LD x) {
  if (x >= 0.5L) return std::sin(x) / x;
  LD sum = 0, term = 1;  // term = (−1)ⁿ x²ⁿ/(2n+1)!
  for (int n = 0; n < 14; ++n) {
    sum += term;
    term *= -x * x / LD((2 * n + 2) * (2 * n + 3));
  }
  return sum;
}
LD cos_minus_sinc_over_sq_ld(LD x) {
  if (x >= 0.5L) return (std::cos(x) - std::sin(x) / x) / (x * x);
  LD sum = 0, f = LD(-1) / 6;  // f = (−1)ⁿ x²ⁿ⁻²/(2n+1)!, n = 1
  for (int n = 1; n < 15; ++n) {
    sum += 2 * n * f;
    f *= -x * x / LD((2 * n + 2) * (2 * n + 3));
  }
  return sum;
}

// The closed form of gen.hpp's header, in long double.
template <class T>
std::array<LD, 8> exp_truth(const Dll<T>& l) {
  const LD a0 = l[2], a1 = -LD(l[1]), a2 = l[0], n0 = l[3], n1 = l[4], n2 = l[5];
  const LD theta = std::sqrt(a0 * a0 + a1 * a1 + a2 * a2);
  const LD s = sinc_ld(theta), p = n0 * a0 + n1 * a1 + n2 * a2, k = cos_minus_sinc_over_sq_ld(theta) * p;
  return {std::cos(theta), s * l[0], s * l[1], s * l[2], s * n0 + k * a0, s * n1 + k * a1, s * n2 + k * a2, s * p};
}
// Its inverse: θ = atan2(|⟨M⟩₂|, ⟨M⟩₀), B = (θ/sin θ) ⟨M⟩₂, n = (θ/sin θ)(t − (cos θ − sin θ/θ)/θ² p a).
template <class T>
std::array<LD, 6> log_truth(const Mot<T>& m) {
  LD sc = m[0], t0 = m[4], t1 = m[5], t2 = m[6], q = m[7];
  const LD b12 = m[1], b13 = m[2], b23 = m[3];
  const LD sn = std::sqrt(b12 * b12 + b13 * b13 + b23 * b23);
  const LD norm = std::sqrt(sc * sc + sn * sn), theta = std::atan2(sn, sc);
  const LD inv_s = 1 / sinc_ld(theta);  // θ / sin θ of the unit rotor
  const LD B12 = inv_s * b12 / norm, B13 = inv_s * b13 / norm, B23 = inv_s * b23 / norm;
  const LD a0 = B23, a1 = -B13, a2 = B12, p = q * inv_s / norm;
  const LD k = cos_minus_sinc_over_sq_ld(theta) * p;
  t0 /= norm, t1 /= norm, t2 /= norm;
  return {B12, B13, B23, inv_s * (t0 - k * a0), inv_s * (t1 - k * a1), inv_s * (t2 - k * a2)};
}

// The largest error over coefficients [from, to) in ulp of that part's size max_k |want_k|.
template <class T, class X, std::size_t N>
double ulps(const X& got, const std::array<LD, N>& want, std::size_t from, std::size_t to) {
  LD d = 0, s = 0;
  for (std::size_t k = from; k < to; ++k) {
    d = std::max(d, std::abs(LD(got[k]) - want[k]));
    s = std::max(s, std::abs(want[k]));
  }
  return s == 0 ? double(d) : double(d / (s * LD(std::numeric_limits<T>::epsilon())));
}

// |B| from 0 to 10: decades from 1e-9, dense around the series bound 1e-2, steps to π, π − 10⁻ᵏ.
std::vector<double> angles() {
  std::vector<double> x{0};
  for (int k = -72; k <= 0; ++k) x.push_back(std::pow(10.0, k / 8.0));
  for (int k = -20; k <= 20; ++k) x.push_back(1e-2 * std::pow(10.0, k / 40.0));
  for (int k = 1; k <= 60; ++k) x.push_back(k * 0.05);
  for (int k = 1; k <= 7; ++k) x.push_back(std::numbers::pi - std::pow(10.0, -k));
  for (double big : {3.2, 4.0, 6.0, 10.0}) x.push_back(big);
  return x;
}

// Angles at which 1/θ² nears the end of T's range and sin θ/θ, cos θ round to 1: the smallest normal
// number, its square root, ε/4 … 4ε, and 1e-6.
template <class T>
std::vector<double> tiny_angles() {
  using L = std::numeric_limits<T>;
  return {double(L::min()),
          double(1e3 * L::min()),
          std::sqrt(double(L::min())),
          double(L::epsilon() / 4),
          double(L::epsilon()),
          double(4 * L::epsilon()),
          1e-6};
}

// Dual lines of each angle about random axes, with random moments of size up to 2.
template <class T>
std::vector<Dll<T>> lines(double max_angle, const std::vector<double>& thetas = angles()) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Dll<T>> v;
  for (double theta : thetas) {
    if (theta > max_angle) continue;
    for (int r = 0; r < 4; ++r) {
      double a0 = u(rng), a1 = u(rng), a2 = u(rng);
      const double n = std::sqrt(a0 * a0 + a1 * a1 + a2 * a2);
      a0 *= theta / n, a1 *= theta / n, a2 *= theta / n;  // axis a = (l2, −l1, l0)
      v.push_back({T(a2), T(-a1), T(a0), T(2 * u(rng)), T(2 * u(rng)), T(2 * u(rng))});
    }
  }
  return v;
}

template <class T>
void check_exp(double rotor_bound, double moment_bound, const std::vector<double>& thetas = angles()) {
  double worst_r = 0, worst_t = 0;
  for (const auto& l : lines<T>(1e9, thetas)) {
    const Mot<T> m = Gen::mot(l);
    const auto want = exp_truth(l);
    for (std::size_t k = 0; k < 8; ++k) ASSERT_TRUE(std::isfinite(m[k])) << "exp " << l;  // max() skips NaN
    const double er = ulps<T>(m, want, 0, 4), et = ulps<T>(m, want, 4, 8);
    worst_r = std::max(worst_r, er), worst_t = std::max(worst_t, et);
    ASSERT_LE(er, rotor_bound) << "rotor part of exp " << l;
    ASSERT_LE(et, moment_bound) << "moment part of exp " << l;
  }
  ::testing::Test::RecordProperty("worst_rotor_ulp", std::to_string(worst_r));
  ::testing::Test::RecordProperty("worst_moment_ulp", std::to_string(worst_t));
}
template <class T>
void check_log(double bivector_bound, double moment_bound, const std::vector<double>& thetas = angles()) {
  double worst_b = 0, worst_n = 0;
  for (const auto& l : lines<T>(std::numbers::pi, thetas)) {
    const Mot<T> m = Gen::mot(l);
    const Dll<T> got = Gen::log(m);
    const auto want = log_truth(m);
    for (std::size_t k = 0; k < 6; ++k) ASSERT_TRUE(std::isfinite(got[k])) << "log " << m;
    // θ/sin θ: the factor by which the moment's products with θ/sin θ scale their inputs' roundings
    LD b2 = 0;
    for (std::size_t k = 1; k < 4; ++k) b2 += LD(m[k]) * LD(m[k]);
    const double amp = double(1 / sinc_ld(std::atan2(std::sqrt(b2), LD(m[0]))));
    const double eb = ulps<T>(got, want, 0, 3), en = ulps<T>(got, want, 3, 6) / amp;
    worst_b = std::max(worst_b, eb), worst_n = std::max(worst_n, en);
    ASSERT_LE(eb, bivector_bound) << "bivector part of log " << m;
    ASSERT_LE(en, moment_bound) << "moment part of log (ulp / (θ/sin θ)) " << m;
  }
  ::testing::Test::RecordProperty("worst_bivector_ulp", std::to_string(worst_b));
  ::testing::Test::RecordProperty("worst_moment_ulp", std::to_string(worst_n));
}

TEST(GenAccuracy, MotorExponentialDoubleWithinAFewUlp) { check_exp<double>(6, 16); }
TEST(GenAccuracy, MotorExponentialFloatWithinAFewUlp) { check_exp<float>(6, 16); }
TEST(GenAccuracy, MotorLogarithmDoubleWithinAFewUlp) { check_log<double>(6, 16); }
TEST(GenAccuracy, MotorLogarithmFloatWithinAFewUlp) { check_log<float>(6, 16); }
// The same bounds where Gen::mot raises θ to ε (no series, no branch) and Gen::log switches to its
// series below min/ε: no infinity, no NaN, no lost digit.
TEST(GenAccuracy, MotorExponentialOfTinyAnglesDouble) { check_exp<double>(6, 16, tiny_angles<double>()); }
TEST(GenAccuracy, MotorExponentialOfTinyAnglesFloat) { check_exp<float>(6, 16, tiny_angles<float>()); }
TEST(GenAccuracy, MotorLogarithmOfTinyAnglesDouble) { check_log<double>(6, 16, tiny_angles<double>()); }
TEST(GenAccuracy, MotorLogarithmOfTinyAnglesFloat) { check_log<float>(6, 16, tiny_angles<float>()); }

// The truth itself: at θ = 0.3 the long series and the direct long double formulas agree to 1e-18.
TEST(GenAccuracy, TheLongDoubleTruthAgreesWithItself) {
  const LD x = 0.3L;
  EXPECT_NEAR(double(sinc_ld(x) - std::sin(x) / x), 0.0, 1e-18);
  EXPECT_NEAR(double(cos_minus_sinc_over_sq_ld(x) - (std::cos(x) - std::sin(x) / x) / (x * x)), 0.0, 1e-16);
}

}  // namespace
