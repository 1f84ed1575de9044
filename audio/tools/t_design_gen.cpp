// Generates the antipodal spherical t-designs of audio/src/t_designs.cpp (run once; its output is the
// file). A t-design is a set of M points x_i on the unit sphere whose mean of every polynomial of degree
// ≤ t equals the polynomial's mean over the sphere (Delsarte, Goethals & Seidel 1977), i.e.
//   Σ_i Y_ℓm(x_i) = 0   for 1 ≤ ℓ ≤ t and every m.
// For an antipodal set {±x_1, …, ±x_K} the odd degrees vanish by symmetry, so t odd needs only the
// even ℓ = 2, 4, …, t − 1: R = Σ (2ℓ + 1) equations in 2K unknowns (the points' angles). They are solved
// by Levenberg–Marquardt on the residuals r_ℓm = Σ_i Y_ℓm(x_i) (orthonormal real harmonics), from a
// golden-angle spiral on the upper hemisphere, with the least-norm step δ = −Jᵀ (J Jᵀ + μ I)⁻¹ r, as in
// Womersley's computation of symmetric spherical designs (Womersley, "Efficient spherical designs
// with good geometric properties", 2018), with K = ⌈(R + 3)/2⌉ + 1 pairs.
//
//   t_design_gen 7 13 21 31 41 > audio/src/t_designs.cpp   (t = 41 takes a few minutes)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

namespace {

constexpr double pi = std::numbers::pi;

// The orthonormal real spherical harmonics of even degree 2 … t − 1 at (θ, ϕ), in the order of the
// residuals (ℓ ascending, m = −ℓ … ℓ). P̄ by the stable three-term recurrence in ℓ for each m.
void even_harmonics(int t, double theta, double phi, double* out) {
  const double x = std::cos(theta), s = std::sin(theta);
  const int lmax = t - 1;
  std::vector<double> p(static_cast<std::size_t>((lmax + 1) * (lmax + 1)), 0.0);  // p[ℓ (lmax+1) + m]
  const auto at = [&](int l, int m) -> double& { return p[static_cast<std::size_t>(l * (lmax + 1) + m)]; };
  double pmm = std::sqrt(1.0 / (4 * pi));
  for (int m = 0; m <= lmax; ++m) {
    if (m > 0) pmm *= std::sqrt((2.0 * m + 1) / (2.0 * m)) * s;
    at(m, m) = pmm;
    if (m + 1 <= lmax) at(m + 1, m) = x * std::sqrt(2.0 * m + 3) * pmm;
    for (int l = m + 2; l <= lmax; ++l) {
      const double a = std::sqrt((4.0 * l * l - 1) / (static_cast<double>(l) * l - static_cast<double>(m) * m));
      const double b = std::sqrt((static_cast<double>(l - 1) * (l - 1) - static_cast<double>(m) * m) /
                                 (4.0 * (l - 1) * (l - 1) - 1));
      at(l, m) = a * (x * at(l - 1, m) - b * at(l - 2, m));
    }
  }
  int k = 0;
  for (int l = 2; l <= lmax; l += 2)
    for (int m = -l; m <= l; ++m) {
      const int am = std::abs(m);
      const double trig = m == 0 ? 1.0 : std::sqrt(2.0) * (m > 0 ? std::cos(am * phi) : std::sin(am * phi));
      out[k++] = at(l, am) * trig;
    }
}

int residual_count(int t) {
  int r = 0;
  for (int l = 2; l <= t - 1; l += 2) r += 2 * l + 1;
  return r;
}

// In-place Cholesky of the n × n symmetric positive definite a (lower part); false if not positive.
bool cholesky(std::vector<double>& a, int n) {
  for (int j = 0; j < n; ++j) {
    double d = a[static_cast<std::size_t>(j * n + j)];
    for (int k = 0; k < j; ++k) d -= a[static_cast<std::size_t>(j * n + k)] * a[static_cast<std::size_t>(j * n + k)];
    if (!(d > 0)) return false;
    d = std::sqrt(d);
    a[static_cast<std::size_t>(j * n + j)] = d;
    for (int i = j + 1; i < n; ++i) {
      double s = a[static_cast<std::size_t>(i * n + j)];
      const double* ai = &a[static_cast<std::size_t>(i * n)];
      const double* aj = &a[static_cast<std::size_t>(j * n)];
      for (int k = 0; k < j; ++k) s -= ai[k] * aj[k];
      a[static_cast<std::size_t>(i * n + j)] = s / d;
    }
  }
  return true;
}

void cholesky_solve(const std::vector<double>& l, int n, std::vector<double>& b) {
  for (int i = 0; i < n; ++i) {
    double s = b[static_cast<std::size_t>(i)];
    for (int k = 0; k < i; ++k) s -= l[static_cast<std::size_t>(i * n + k)] * b[static_cast<std::size_t>(k)];
    b[static_cast<std::size_t>(i)] = s / l[static_cast<std::size_t>(i * n + i)];
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = b[static_cast<std::size_t>(i)];
    for (int k = i + 1; k < n; ++k) s -= l[static_cast<std::size_t>(k * n + i)] * b[static_cast<std::size_t>(k)];
    b[static_cast<std::size_t>(i)] = s / l[static_cast<std::size_t>(i * n + i)];
  }
}

struct Design {
  int t = 0;
  std::vector<double> theta, phi;  // K pairs ±x
  double residual = 0;
};

void residuals(int t, const std::vector<double>& th, const std::vector<double>& ph, std::vector<double>& r) {
  const int n = residual_count(t);
  r.assign(static_cast<std::size_t>(n), 0.0);
  std::vector<double> y(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < th.size(); ++i) {
    even_harmonics(t, th[i], ph[i], y.data());
    for (int k = 0; k < n; ++k) r[static_cast<std::size_t>(k)] += 2 * y[static_cast<std::size_t>(k)];
  }
}

double norm(const std::vector<double>& r) {
  double s = 0;
  for (double x : r) s += x * x;
  return std::sqrt(s);
}

Design solve(int t) {
  const int n = residual_count(t), pairs = (n + 3 + 1) / 2 + 1, u = 2 * pairs;
  Design d;
  d.t = t;
  // A golden-angle spiral on the upper hemisphere (z from 1 to 0).
  const double golden = pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < pairs; ++i) {
    const double z = 1.0 - (i + 0.5) / pairs;
    d.theta.push_back(std::acos(z));
    d.phi.push_back(std::fmod(golden * i, 2 * pi));
  }
  std::vector<double> r, trial, jac(static_cast<std::size_t>(n) * u), jjt(static_cast<std::size_t>(n) * n);
  std::vector<double> yp(static_cast<std::size_t>(n)), ym(static_cast<std::size_t>(n));
  residuals(t, d.theta, d.phi, r);
  double mu = 1e-3 * n, f = norm(r);
  for (int it = 0; it < 3000 && f > 1e-14; ++it) {
    // J by central differences in θ and ϕ (row k, column 2i and 2i + 1).
    const double h = 1e-6;
    for (int i = 0; i < pairs; ++i) {
      const auto column = [&](double dt, double dp, int c) {
        even_harmonics(t, d.theta[static_cast<std::size_t>(i)] + dt, d.phi[static_cast<std::size_t>(i)] + dp,
                       yp.data());
        even_harmonics(t, d.theta[static_cast<std::size_t>(i)] - dt, d.phi[static_cast<std::size_t>(i)] - dp,
                       ym.data());
        for (int k = 0; k < n; ++k)
          jac[static_cast<std::size_t>(k) * u + c] =
              (yp[static_cast<std::size_t>(k)] - ym[static_cast<std::size_t>(k)]) / h;  // 2 · (y⁺ − y⁻)/(2h)
      };
      column(h, 0, 2 * i);
      column(0, h, 2 * i + 1);
    }
    for (int a = 0; a < n; ++a)
      for (int b = 0; b <= a; ++b) {
        const double* ra = &jac[static_cast<std::size_t>(a) * u];
        const double* rb = &jac[static_cast<std::size_t>(b) * u];
        double s = 0;
        for (int c = 0; c < u; ++c) s += ra[c] * rb[c];
        jjt[static_cast<std::size_t>(a * n + b)] = jjt[static_cast<std::size_t>(b * n + a)] = s;
      }
    bool improved = false;
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      std::vector<double> a = jjt;
      for (int k = 0; k < n; ++k) a[static_cast<std::size_t>(k * n + k)] += mu;
      std::vector<double> z = r;
      if (!cholesky(a, n)) {
        mu *= 10;
        continue;
      }
      cholesky_solve(a, n, z);
      std::vector<double> th = d.theta, ph = d.phi;
      for (int c = 0; c < u; ++c) {
        double s = 0;
        for (int k = 0; k < n; ++k) s += jac[static_cast<std::size_t>(k) * u + c] * z[static_cast<std::size_t>(k)];
        (c % 2 == 0 ? th : ph)[static_cast<std::size_t>(c / 2)] -= s;
      }
      residuals(t, th, ph, trial);
      const double g = norm(trial);
      if (g < f) {
        d.theta = th, d.phi = ph, r = trial, f = g;
        mu = std::max(mu / 10, 1e-15);
        improved = true;
      } else {
        mu *= 10;
      }
    }
    std::fprintf(stderr, "t = %d, iteration %d: |r| = %.3e, mu = %.1e\n", t, it, f, mu);
    if (!improved) break;
  }
  d.residual = f;
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<Design> designs;
  for (int a = 1; a < argc; ++a) {
    const int t = std::atoi(argv[a]);
    if (t < 3 || t % 2 == 0) {
      std::fprintf(stderr, "t_design_gen: degrees must be odd and at least 3, found '%s'\n", argv[a]);
      return 1;
    }
    designs.push_back(solve(t));
  }
  std::printf(
      "// Antipodal spherical t-designs (generated by audio/tools/t_design_gen.cpp: Levenberg–Marquardt on the\n"
      "// moments Σ Y_ℓm(x_i) = 0 of even degree; the odd ones vanish by symmetry). Each table holds one point\n"
      "// of every pair ±x; tests/audio/field_test.cpp checks every moment of degree 1 … t is zero.\n"
      "// clang-format off\n"
      "#include <versor/audio/detail/t_design.hpp>\n\n"
      "namespace versor::audio::detail {\n"
      "namespace {\n\n");
  for (const Design& d : designs) {
    std::printf("// t = %d: %zu pairs (%zu points); |Σ Y| = %.2e after the solve.\n", d.t, d.theta.size(),
                2 * d.theta.size(), d.residual);
    std::printf("constexpr double design_%d[] = {\n", d.t);
    for (std::size_t i = 0; i < d.theta.size(); ++i) {
      const double s = std::sin(d.theta[i]);
      std::printf("  %.17g, %.17g, %.17g,\n", s * std::cos(d.phi[i]), s * std::sin(d.phi[i]), std::cos(d.theta[i]));
    }
    std::printf("};\n");
  }
  std::printf("constexpr TDesign designs[] = {\n");
  for (const Design& d : designs) std::printf("    {%d, %zu, design_%d},\n", d.t, d.theta.size(), d.t);
  std::printf(
      "};\n}  // namespace\n\nstd::span<const TDesign> t_designs() noexcept { return designs; }\n\n"
      "}  // namespace versor::audio::detail\n");
  return 0;
}
