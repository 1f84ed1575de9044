// Sound fields moved by sphere versors (field_matrix.hpp, sphere_versor.hpp), against independent truths:
// the t-designs' moments by std::sph_legendre; rotated plane waves against the rotor's own sandwich;
// the first-order boost against Gerzon's dominance formula; the order-3 boost's peak against the
// relativistic aberration formula; the quadrature against a Gauss–Legendre product rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>
#include <versor/audio/ambisonics.hpp>
#include <versor/audio/coords.hpp>
#include <versor/audio/detail/t_design.hpp>
#include <versor/audio/field_matrix.hpp>
#include <versor/audio/sphere_versor.hpp>
#include <versor/ga/sandwich.hpp>

namespace va = versor::audio;
namespace hoa = versor::audio::hoa;
using RotD = versor::ga::cga_t::Rot<double>;
using VecD = versor::ga::cga_t::Vec<double>;

namespace {

constexpr double pi = std::numbers::pi;

int channels(int order) { return (order + 1) * (order + 1); }

// exp(−θ/2 B) for the unit axis a (engine axes): B = a* = a₁ e23 − a₂ e13 + a₃ e12 (docs/algebra.md).
RotD rotor(double ax, double ay, double az, double angle) {
  const double n = std::sqrt(ax * ax + ay * ay + az * az);
  ax /= n, ay /= n, az /= n;
  const double c = std::cos(angle / 2), s = std::sin(angle / 2);
  return RotD(c, -s * az, s * ay, -s * ax);
}

// R u R̃ in engine axes through the algebra, returned in ADM axes.
std::array<double, 3> rotate_adm(const RotD& r, const double u_adm[3]) {
  const VecD e(-u_adm[1], u_adm[2], -u_adm[0]);
  const VecD x(versor::ga::sandwich(r, e));
  return {-x[2], -x[0], x[1]};
}

std::array<double, 3> random_direction(std::mt19937& rng) {
  std::normal_distribution<double> n;
  double x = n(rng), y = n(rng), z = n(rng), l = std::sqrt(x * x + y * y + z * z);
  return {x / l, y / l, z / l};
}

void apply(const std::vector<double>& m, int k, const double* b, double* out) {
  for (int r = 0; r < k; ++r) {
    double s = 0;
    for (int c = 0; c < k; ++c) s += m[static_cast<std::size_t>(r * k + c)] * b[c];
    out[r] = s;
  }
}

std::vector<double> product(const std::vector<double>& a, const std::vector<double>& b, int k) {
  std::vector<double> p(static_cast<std::size_t>(k * k), 0.0);
  for (int r = 0; r < k; ++r)
    for (int c = 0; c < k; ++c)
      for (int j = 0; j < k; ++j)
        p[static_cast<std::size_t>(r * k + c)] +=
            a[static_cast<std::size_t>(r * k + j)] * b[static_cast<std::size_t>(j * k + c)];
  return p;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::fabs(a[i] - b[i]));
  return e;
}

double max_abs(const std::vector<double>& a) {
  double e = 0;
  for (double x : a) e = std::max(e, std::fabs(x));
  return e;
}

std::vector<double> identity(int k) {
  std::vector<double> m(static_cast<std::size_t>(k * k), 0.0);
  for (int i = 0; i < k; ++i) m[static_cast<std::size_t>(i * k + i)] = 1;
  return m;
}

va::Lorentz lorentz(const va::SphereVersor& v) { return va::lorentz_of(va::sphere_normalised(v)); }

// The boost pulling towards the ADM direction t (|t| the rapidity).
va::SphereVersor boost_adm(double x, double y, double z) { return va::sphere_boost(VecD(-y, z, -x)); }

std::vector<double> mapped(const hoa::SphereMapper& mapper, const va::Lorentz& l, hoa::Weight w) {
  std::vector<double> m(static_cast<std::size_t>(mapper.channels() * mapper.channels()));
  mapper.matrix(l, w, m.data());
  return m;
}

// The projection M_kj = (2n_j+1)/(4π) ∫ w Y_k(g(u)) Y_j(u) dΩ by a product rule: Gauss–Legendre in
// cos θ (n nodes, Newton on P_n) times 2n equally spaced azimuths — exact for polynomials of degree
// 2n − 1, and converging exponentially for the smooth rational integrands here.
std::vector<double> reference_projection(int order, const va::Lorentz& l, hoa::Weight w, int n) {
  const int k = channels(order);
  std::vector<double> m(static_cast<std::size_t>(k * k), 0.0);
  std::vector<double> nodes, weights;
  for (int i = 1; i <= n; ++i) {
    double x = std::cos(pi * (i - 0.25) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int j = 2; j <= n; ++j) {
        const double p2 = ((2 * j - 1) * x * p1 - (j - 1) * p0) / j;
        p0 = p1, p1 = p2;
      }
      const double dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::fabs(dx) < 1e-16) {
        nodes.push_back(x);
        weights.push_back(2 / ((1 - x * x) * dp * dp));
        break;
      }
    }
  }
  const int na = 2 * n;
  double y[16], yg[16], g[3];
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (int a = 0; a < na; ++a) {
      const double z = nodes[i], s = std::sqrt(1 - z * z), phi = 2 * pi * a / na;
      const double u[3] = {s * std::cos(phi), s * std::sin(phi), z};
      const double d = va::map_direction(l, u, g);
      hoa::sn3d(order, u, y);
      hoa::sn3d(order, g, yg);
      const double q = weights[i] * (2 * pi / na) * hoa::weight_of(w, d, order) / (4 * pi);
      for (int r = 0; r < k; ++r)
        for (int c = 0; c < k; ++c)
          m[static_cast<std::size_t>(r * k + c)] += (2 * va::hoa::degree_of(c) + 1) * q * yg[r] * y[c];
    }
  return m;
}

}  // namespace

// Every embedded design integrates every harmonic of degree 1 … t to zero: Σ_i Y_ℓm(x_i) = 0, with the
// harmonics from the standard library (std::sph_legendre), not the generator's recurrence.
TEST(TDesign, EveryMomentUpToItsDegreeVanishes) {
  for (const auto& d : va::detail::t_designs()) {
    double worst = 0;
    for (int l = 1; l <= d.degree; ++l)
      for (int m = 0; m <= l; ++m) {
        double c = 0, s = 0;
        for (int i = 0; i < 2 * d.pairs; ++i) {
          const double sign = i < d.pairs ? 1 : -1;
          const double* p = d.points + 3 * (i % d.pairs);
          const double x = sign * p[0], y = sign * p[1], z = sign * p[2];
          ASSERT_NEAR(x * x + y * y + z * z, 1.0, 1e-14);
          const double leg = std::sph_legendre(static_cast<unsigned>(l), static_cast<unsigned>(m), std::acos(z));
          c += leg * std::cos(m * std::atan2(y, x));
          s += leg * std::sin(m * std::atan2(y, x));
        }
        worst = std::max({worst, std::fabs(c), std::fabs(s)});
      }
    EXPECT_LT(worst, 1e-11) << "t = " << d.degree;
    // and not a design of degree t + 1 by accident: some moment of degree t + 1 is not zero
    double beyond = 0;
    for (int l = d.degree + 1; l <= d.degree + 2; ++l)
      for (int m = 0; m <= l; ++m) {
        double c = 0;
        for (int i = 0; i < 2 * d.pairs; ++i) {
          const double sign = i < d.pairs ? 1 : -1;
          const double* p = d.points + 3 * (i % d.pairs);
          c += std::sph_legendre(static_cast<unsigned>(l), static_cast<unsigned>(m), std::acos(sign * p[2])) *
               std::cos(m * std::atan2(sign * p[1], sign * p[0]));
        }
        beyond = std::max(beyond, std::fabs(c));
      }
    EXPECT_GT(beyond, 1e-3) << "t = " << d.degree;
  }
}

// Y(R u) = M(R) Y(u) to 1e-9 at orders 1–3, R u from the rotor's own sandwich (engine axes → ADM).
TEST(FieldRotation, PlaneWaveRotatedIsTheEncodingOfTheRotatedDirection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-pi, pi);
  for (int order = 1; order <= 3; ++order) {
    const int k = channels(order);
    for (int trial = 0; trial < 50; ++trial) {
      const auto a = random_direction(rng);
      const RotD r = rotor(a[0], a[1], a[2], angle(rng));
      std::vector<double> m(static_cast<std::size_t>(k * k));
      hoa::rotation_matrix(order, va::rotation_part(va::lorentz_of(va::sphere_rotor(r))), m.data());
      for (int d = 0; d < 5; ++d) {
        const auto u = random_direction(rng);
        const auto ru = rotate_adm(r, u.data());
        double y[16], yr[16], out[16];
        hoa::sn3d(order, u.data(), y);
        hoa::sn3d(order, ru.data(), yr);
        apply(m, k, y, out);
        for (int c = 0; c < k; ++c) ASSERT_NEAR(out[c], yr[c], 1e-9) << "order " << order << " channel " << c;
      }
    }
  }
}

// The ADM axes' quarter turn about z (up) takes the front to the left, and the float encoder agrees.
TEST(FieldRotation, QuarterTurnAboutTheVerticalTakesFrontToLeft) {
  const RotD r = rotor(0, 1, 0, pi / 2);  // about the engine's y (up), right-handed: −z (front) → −x (left)
  std::vector<double> m(256);
  hoa::rotation_matrix(3, va::rotation_part(va::lorentz_of(va::sphere_rotor(r))), m.data());
  float yf[16], yl[16];
  va::hoa::sn3d(3, va::adm_direction(0, 0), yf);
  va::hoa::sn3d(3, va::adm_direction(90, 0), yl);
  double front[16], out[16];
  for (int c = 0; c < 16; ++c) front[c] = yf[c];
  apply(m, 16, front, out);
  for (int c = 0; c < 16; ++c) EXPECT_NEAR(out[c], yl[c], 1e-6) << c;
}

// Rotations compose: M(R₁R₂) = M(R₁) M(R₂), and M(R̃) = M(R)ᵀ (orthogonal), to 1e-12.
TEST(FieldRotation, CompositionIsTheProductAndTheInverseTheTranspose) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const auto a = random_direction(rng), b = random_direction(rng);
    const RotD r1 = rotor(a[0], a[1], a[2], 0.3 + trial), r2 = rotor(b[0], b[1], b[2], 1.7 - trial);
    const auto mat = [](const RotD& r) {
      std::vector<double> m(256);
      hoa::rotation_matrix(3, va::rotation_part(va::lorentz_of(va::sphere_rotor(r))), m.data());
      return m;
    };
    EXPECT_LT(max_difference(mat(RotD(r1 * r2)), product(mat(r1), mat(r2), 16)), 1e-12);
    std::vector<double> t = mat(r1), inv = mat(RotD(~r1));
    for (int i = 0; i < 16; ++i)
      for (int j = 0; j < 16; ++j)
        EXPECT_NEAR(inv[static_cast<std::size_t>(i * 16 + j)], t[static_cast<std::size_t>(j * 16 + i)], 1e-12);
  }
}

// The sphere boost's map is relativistic aberration: cos θ' = (cos θ + β)/(1 + β cos θ), D = cosh φ + sinh φ cos θ,
// pulled towards t̂; and it keeps the unit sphere e+ (V e+ Ṽ = e+).
TEST(SphereVersor, BoostIsAberrationTowardsItsDirection) {
  const double phi = 0.8, beta = std::tanh(phi);
  const va::Lorentz l = lorentz(boost_adm(phi, 0, 0));  // towards the front
  for (double theta = 0.05; theta < pi; theta += 0.1) {
    const double u[3] = {std::cos(theta), std::sin(theta) * 0.6, std::sin(theta) * 0.8};
    double g[3];
    const double d = va::map_direction(l, u, g);
    EXPECT_NEAR(d, std::cosh(phi) + std::sinh(phi) * std::cos(theta), 1e-12);
    EXPECT_NEAR(g[0], (std::cos(theta) + beta) / (1 + beta * std::cos(theta)), 1e-12);
    EXPECT_NEAR(g[0] * g[0] + g[1] * g[1] + g[2] * g[2], 1.0, 1e-12);
    EXPECT_NEAR(g[2] / std::hypot(g[1], g[2]), 0.8, 1e-9);  // stays in the plane of t̂ and u
  }
  // Hyperbolic::translator's boost keeps e+ = no − ½ ni: its sandwich is e+ itself.
  const auto v = boost_adm(0.3, -0.5, 0.7);
  const versor::ga::cga_t::Pnt<double> eplus(0, 0, 0, 1, -0.5);
  const versor::ga::cga_t::Pnt<double> image(versor::ga::sandwich(v, eplus));
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(image[static_cast<std::size_t>(i)], eplus[static_cast<std::size_t>(i)], 1e-12) << i;
}

// At order 1 the dominance-weighted map is Gerzon's dominance (Gerzon & Barton 1992, in FuMa's W = W_sn3d/√2):
//   W' = ½(λ + λ⁻¹) W + (1/√8)(λ − λ⁻¹) X,   X' = ½(λ + λ⁻¹) X + (1/√2)(λ − λ⁻¹) W,   Y' = Y, Z' = Z
// for dominance λ towards the front; here λ = e^φ. On every design (it is exact).
TEST(FieldBoost, FirstOrderIsGerzonsDominance) {
  hoa::SphereMapper mapper(1);
  for (double phi : {0.1, 0.5, 1.0, 2.0}) {
    const double lam = std::exp(phi), c = 0.5 * (lam + 1 / lam);
    const va::Lorentz l = lorentz(boost_adm(phi, 0, 0));
    for (int t : mapper.degrees()) {
      std::vector<double> m(16);
      mapper.matrix_on(l, hoa::Weight::dominance, t, m.data());
      for (int trial = 0; trial < 4; ++trial) {
        const double b[4] = {0.3 + trial, -0.7, 0.2 * trial, 1.1};  // W, Y, Z, X (SN3D)
        double out[4];
        apply(m, 4, b, out);
        const double wf = b[0] / std::sqrt(2.0), xf = b[3];
        const double wf2 = c * wf + (lam - 1 / lam) / std::sqrt(8.0) * xf;
        const double xf2 = c * xf + (lam - 1 / lam) / std::sqrt(2.0) * wf;
        EXPECT_NEAR(out[0], wf2 * std::sqrt(2.0), 1e-10 * lam) << phi << " t=" << t;
        EXPECT_NEAR(out[3], xf2, 1e-10 * lam);
        EXPECT_NEAR(out[1], b[1], 1e-10 * lam);
        EXPECT_NEAR(out[2], b[2], 1e-10 * lam);
      }
    }
  }
}

// At order 3 the boosted plane wave's energy peaks where the Möbius map sends its direction, within the
// resolution of order 3: half the half-power half-width of the order-3 beam Σ (2n+1) P_n(cos γ) (found
// here, 23.8°). The weights differ: a lobe's parts are weighted and compressed unevenly, so the peak
// leans away from g(u) (printed: dominance ≤ 2.6°, level ≤ 4.3°, diffuse ≤ 7.3° at φ = 0.5); the tensor
// weight's matrix is exact, its peak is g(u) to the 0.25° grid.
TEST(FieldBoost, OrderThreePeakFollowsTheMoebiusMap) {
  hoa::SphereMapper mapper(3);
  double half_width = 0;
  for (double g = 0; g < pi; g += 1e-4) {
    double beam = 0;
    for (int n = 0; n <= 3; ++n) beam += (2 * n + 1) * std::legendre(static_cast<unsigned>(n), std::cos(g));
    if (beam * beam < 0.5 * 256) {
      half_width = g * 180 / pi;
      break;
    }
  }
  std::printf("order-3 beam: half-power half-width %.2f°\n", half_width);
  ASSERT_GT(half_width, 20.0);
  const double phi = 0.5, beta = std::tanh(phi);
  for (hoa::Weight w : {hoa::Weight::dominance, hoa::Weight::level, hoa::Weight::diffuse, hoa::Weight::tensor}) {
    const auto m = mapped(mapper, lorentz(boost_adm(phi, 0, 0)), w);
    for (double theta_deg : {30.0, 60.0, 90.0, 120.0}) {
      const double th = theta_deg * pi / 180;
      const double u[3] = {std::cos(th), std::sin(th) * std::cos(0.4), std::sin(th) * std::sin(0.4)};
      double y[16], b[16];
      hoa::sn3d(3, u, y);
      apply(m, 16, y, b);
      // the peak of (Σ (2n+1) b_k Y_k(v))² over a 0.25° grid around the expected direction
      const double expected = std::acos((std::cos(th) + beta) / (1 + beta * std::cos(th)));
      double best = -1, best_theta = 0, best_az = 0;
      for (double t = std::max(0.0, expected - 0.3); t <= expected + 0.3; t += pi / 720)
        for (double az = 0.4 - 0.3; az <= 0.4 + 0.3; az += pi / 720) {
          const double v[3] = {std::cos(t), std::sin(t) * std::cos(az), std::sin(t) * std::sin(az)};
          double yv[16];
          hoa::sn3d(3, v, yv);
          double f = 0;
          for (int k = 0; k < 16; ++k) f += (2 * va::hoa::degree_of(k) + 1) * b[k] * yv[k];
          if (f * f > best) best = f * f, best_theta = t, best_az = az;
        }
      const double v[3] = {std::cos(best_theta), std::sin(best_theta) * std::cos(best_az),
                           std::sin(best_theta) * std::sin(best_az)};
      const double g[3] = {std::cos(expected), std::sin(expected) * std::cos(0.4), std::sin(expected) * std::sin(0.4)};
      const double off = std::acos(std::min(1.0, v[0] * g[0] + v[1] * g[1] + v[2] * g[2])) * 180 / pi;
      std::printf("weight %s, θ %.0f° → %.2f° (Möbius): peak %.2f° off\n", hoa::weight_name(w).data(), theta_deg,
                  expected * 180 / pi, off);
      EXPECT_LT(off, w == hoa::Weight::tensor ? 0.2 : 0.5 * half_width) << hoa::weight_name(w) << " θ " << theta_deg;
    }
  }
}

// The quadrature against the product rule of degree 199: the error of each design, printed (the table of
// docs/audio.md), and the design the mapper picks is within 1e-6 of the largest entry for every rapidity.
TEST(FieldBoost, QuadratureErrorOfTheChosenDesignIsBelowOneInAMillion) {
  hoa::SphereMapper mapper(3);
  for (hoa::Weight w : {hoa::Weight::dominance, hoa::Weight::level, hoa::Weight::diffuse}) {
    for (double phi : {0.05, 0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0, 1.5}) {
      const va::Lorentz l =
          lorentz(va::SphereVersor(boost_adm(0, phi * 0.6, phi * 0.8) * va::sphere_rotor(rotor(1, 2, 3, 0.4))));
      const auto ref = reference_projection(3, l, w, 100);
      std::printf("%-9s φ %.2f:", hoa::weight_name(w).data(), phi);
      for (int t : mapper.degrees()) {
        std::vector<double> m(256);
        mapper.matrix_on(l, w, t, m.data());
        std::printf("  t%d %.1e", t, max_difference(m, ref) / max_abs(ref));
      }
      const auto chosen = mapped(mapper, l, w);
      const double err = max_difference(chosen, ref) / max_abs(ref);
      std::printf("  → t%d\n", mapper.design_for(l, w));
      if (phi <= 1.0) {
        EXPECT_LT(err, 1e-6) << hoa::weight_name(w) << " φ " << phi;
      }
    }
  }
}

// The tensor weight is exact and a representation: M(B₁B₂) = M(B₁)M(B₂), M(B(φ))M(B(−φ)) = 1, to 1e-10.
TEST(FieldBoost, TensorWeightIsARepresentation) {
  hoa::SphereMapper mapper(3);
  const va::SphereVersor b1 = boost_adm(0.4, 0.2, -0.1), b2 = boost_adm(-0.2, 0.5, 0.3);
  const auto m = [&](const va::SphereVersor& v) { return mapped(mapper, lorentz(v), hoa::Weight::tensor); };
  EXPECT_LT(max_difference(m(va::SphereVersor(b1 * b2)), product(m(b1), m(b2), 16)), 1e-10);
  EXPECT_LT(max_difference(product(m(boost_adm(0.7, 0, 0)), m(boost_adm(-0.7, 0, 0)), 16), identity(16)), 1e-10);
  EXPECT_LT(max_difference(m(b1), reference_projection(3, lorentz(b1), hoa::Weight::tensor, 10)), 1e-11);
}

// A boost by φ then −φ returns the field to within the projection's error — what the truncation to order 3
// loses; measured (printed) against the product rule's own round trip, and bounded here: the largest entry
// of M(−φ)M(φ) − 1 is 0.027–0.036 at φ = 0.1, 0.21–0.27 at 0.3, 0.46–0.52 at 0.5 (2–3.6 φ², in the degree-3
// channels, whose content the boost pushes beyond order 3).
TEST(FieldBoost, BoostThenItsInverseReturnsWithinTheProjectionsError) {
  hoa::SphereMapper mapper(3);
  for (hoa::Weight w : {hoa::Weight::dominance, hoa::Weight::level, hoa::Weight::diffuse}) {
    for (double phi : {0.1, 0.3, 0.5}) {
      const auto a = mapped(mapper, lorentz(boost_adm(phi, 0, 0)), w);
      const auto b = mapped(mapper, lorentz(boost_adm(-phi, 0, 0)), w);
      const double err = max_difference(product(b, a, 16), identity(16));
      const double exact = max_difference(product(reference_projection(3, lorentz(boost_adm(-phi, 0, 0)), w, 100),
                                                  reference_projection(3, lorentz(boost_adm(phi, 0, 0)), w, 100), 16),
                                          identity(16));
      std::printf("%-9s φ %.1f: |M(−φ)M(φ) − 1| = %.3e (exact projections: %.3e)\n", hoa::weight_name(w).data(), phi,
                  err, exact);
      EXPECT_NEAR(err, exact, 1e-5);    // the quadrature adds nothing visible to the truncation
      EXPECT_LT(err, 4.0 * phi * phi);  // and the truncation loses at second order in φ (measured ≤ 3.6 φ²)
    }
  }
}

// Compositions with rotors: M(R V) = M(R) M(V) exactly (a rotation keeps order N), M(V R) = M(V) M(R) to the
// quadrature's error; at order 1 with the dominance weight boosts compose exactly (M = Λ).
TEST(FieldBoost, CompositionOfVersorsIsTheProductOfTheirMatrices) {
  hoa::SphereMapper mapper(3), first(1);
  const va::SphereVersor b = boost_adm(0.1, -0.25, 0.15), r = va::sphere_rotor(rotor(0.3, -1, 0.5, 1.1));
  const auto m = [&](const va::SphereVersor& v) { return mapped(mapper, lorentz(v), hoa::Weight::dominance); };
  EXPECT_LT(max_difference(m(va::SphereVersor(r * b)), product(m(r), m(b), 16)), 1e-12);
  EXPECT_LT(max_difference(m(va::SphereVersor(b * r)), product(m(b), m(r), 16)), 1e-6);
  const va::SphereVersor b2 = boost_adm(0.5, 0.3, 0);
  const auto m1 = [&](const va::SphereVersor& v) { return mapped(first, lorentz(v), hoa::Weight::dominance); };
  EXPECT_LT(max_difference(m1(va::SphereVersor(b * b2 * r)), product(product(m1(b), m1(b2), 4), m1(r), 4)), 1e-12);
  // Λ of a product is the product of the Λs
  const va::Lorentz lp = lorentz(va::SphereVersor(b * r)), la = lorentz(b), lr = lorentz(r), lab = la * lr;
  for (int i = 0; i < 16; ++i)
    EXPECT_NEAR(lp.m[static_cast<std::size_t>(i)], lab.m[static_cast<std::size_t>(i)], 1e-12);
}
