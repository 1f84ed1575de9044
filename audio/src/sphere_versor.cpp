// Sphere versors and their Lorentz matrices (sphere_versor.hpp).
#include <cmath>
#include <complex>
#include <versor/audio/sphere_versor.hpp>
#include <versor/geo/curved.hpp>

namespace versor::audio {
namespace {

using Pnt = ga::cga_t::Pnt<double>;
namespace cb = ga::cga_blades;

// engine = (−y_a, z_a, −x_a): the ADM axis a is the engine's ±axis engine_axis[a] (coords.hpp).
constexpr int engine_axis[3] = {2, 0, 1};
constexpr double engine_sign[3] = {-1, -1, 1};

// I₄ = e123∧e− = e123no + ½ e123ni.
SphereVersor pseudoscalar(double q) noexcept {
  SphereVersor i;
  i.c[ga::blade_index(sphere_versor_set, cb::e123no)] = q;
  i.c[ga::blade_index(sphere_versor_set, cb::e123ni)] = 0.5 * q;
  return i;
}

}  // namespace

SphereVersor sphere_rotor(const ga::cga_t::Rot<double>& r) noexcept { return SphereVersor(r); }
SphereVersor sphere_rotor(const ga::cga_t::Rot<float>& r) noexcept {
  return SphereVersor(ga::cga_t::Rot<double>(r[0], r[1], r[2], r[3]));
}

SphereVersor sphere_boost(const ga::cga_t::Vec<double>& t) noexcept {
  return SphereVersor(geo::Hyperbolic::translator(t));  // its noni part is zero: t̂∧e− has none
}

SphereVersor sphere_normalised(const SphereVersor& v) noexcept {
  const auto vv = v * ~v;
  const double a = ga::scalar_part(vv), b = vv.template get<cb::e123no>();
  if (!std::isfinite(a) || !std::isfinite(b) || !(std::hypot(a, b) > 1e-300))
    return SphereVersor(1.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  // V (α + β I₄)^(−1/2): I₄ commutes with the even elements of R^{3,1}.
  const std::complex<double> w = 1.0 / std::sqrt(std::complex<double>(a, b));
  SphereVersor scaled = w.real() * v;
  return SphereVersor(scaled + SphereVersor(v * pseudoscalar(w.imag())));
}

SphereVersor sphere_lerp(const SphereVersor& a, const SphereVersor& b, double f) noexcept {
  const double flip = ga::scalar_part(ga::scalar_product(a, ~b)) < 0 ? -1.0 : 1.0;
  return sphere_normalised(SphereVersor((1 - f) * a + (f * flip) * b));
}

double Lorentz::rapidity() const noexcept { return std::acosh(std::max(1.0, m[0])); }
bool Lorentz::is_rotation() const noexcept { return std::fabs(m[0] - 1.0) < 1e-12; }

Lorentz lorentz_of(const SphereVersor& v) noexcept {
  // Column c (engine basis e−, e1, e2, e3) is the image of that basis vector, read back in the same basis:
  // a vector a e− + b e+ + x has no-coefficient a + b and ni-coefficient (a − b)/2, so a = ½ no + ni.
  double eng[4][4];
  const Pnt basis[4] = {Pnt(0, 0, 0, 1, 0.5), Pnt(1, 0, 0, 0, 0), Pnt(0, 1, 0, 0, 0), Pnt(0, 0, 1, 0, 0)};
  for (int c = 0; c < 4; ++c) {
    const Pnt x(ga::sandwich(v, basis[c]));
    eng[0][c] = 0.5 * x[3] + x[4];
    for (int r = 0; r < 3; ++r) eng[r + 1][c] = x[static_cast<std::size_t>(r)];
  }
  // To ADM axes: Λ_adm = C Λ C⁻¹ with C = diag(1, the axes' permutation and signs).
  const auto index = [](int a) { return a == 0 ? 0 : engine_axis[a - 1] + 1; };
  const auto sign = [](int a) { return a == 0 ? 1.0 : engine_sign[a - 1]; };
  Lorentz l;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) l.m[static_cast<std::size_t>(4 * r + c)] = sign(r) * sign(c) * eng[index(r)][index(c)];
  return l;
}

Lorentz operator*(const Lorentz& a, const Lorentz& b) noexcept {
  Lorentz p;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a(r, k) * b(k, c);
      p.m[static_cast<std::size_t>(4 * r + c)] = s;
    }
  return p;
}

double map_direction(const Lorentz& l, const double u[3], double out[3]) noexcept {
  const double d = l(0, 0) + l(0, 1) * u[0] + l(0, 2) * u[1] + l(0, 3) * u[2];
  for (int r = 0; r < 3; ++r) out[r] = (l(r + 1, 0) + l(r + 1, 1) * u[0] + l(r + 1, 2) * u[1] + l(r + 1, 3) * u[2]) / d;
  return d;
}

std::array<double, 9> rotation_part(const Lorentz& l) noexcept {
  std::array<double, 9> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[static_cast<std::size_t>(3 * i + j)] = l(i + 1, j + 1);
  return r;
}

}  // namespace versor::audio
