// Rotation and sphere-map matrices of Ambisonic fields (field_matrix.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <versor/audio/ambisonics.hpp>
#include <versor/audio/detail/t_design.hpp>
#include <versor/audio/field_matrix.hpp>

namespace versor::audio::hoa {

void sn3d(int order, const double u[3], double* y) noexcept {
  const double x = u[0], yy = u[1], z = u[2];
  y[0] = 1.0;
  if (order < 1) return;
  y[1] = yy, y[2] = z, y[3] = x;
  if (order < 2) return;
  const double s3 = 1.7320508075688772;
  y[4] = s3 * x * yy;
  y[5] = s3 * yy * z;
  y[6] = 0.5 * (3.0 * z * z - 1.0);
  y[7] = s3 * x * z;
  y[8] = 0.5 * s3 * (x * x - yy * yy);
  if (order < 3) return;
  const double a = 0.79056941504209483, b = 3.8729833462074170, c = 0.61237243569579452;  // √(5/8), √15, √(3/8)
  y[9] = a * yy * (3.0 * x * x - yy * yy);
  y[10] = b * x * yy * z;
  y[11] = c * yy * (5.0 * z * z - 1.0);
  y[12] = 0.5 * z * (5.0 * z * z - 3.0);
  y[13] = c * x * (5.0 * z * z - 1.0);
  y[14] = 0.5 * b * z * (x * x - yy * yy);
  y[15] = a * x * (x * x - 3.0 * yy * yy);
}

namespace {

// Degree-ℓ blocks, indexed [ℓ][ℓ + m][ℓ + m'].
using Blocks = double[max_field_order + 1][2 * max_field_order + 1][2 * max_field_order + 1];

// P^ℓ_{i,a,b} of Ivanic & Ruedenberg (1998 erratum), from M¹ and M^{ℓ−1}.
double p_term(const Blocks& r, int i, int l, int a, int b) noexcept {
  const auto r1 = [&](int x, int y) { return r[1][x + 1][y + 1]; };
  const auto rl = [&](int x, int y) { return r[l - 1][x + l - 1][y + l - 1]; };
  if (b == l) return r1(i, 1) * rl(a, l - 1) - r1(i, -1) * rl(a, -l + 1);
  if (b == -l) return r1(i, 1) * rl(a, -l + 1) + r1(i, -1) * rl(a, l - 1);
  return r1(i, 0) * rl(a, b);
}

// The largest rapidity at which the order-3 projection on the design of degree t is within 1e-6 of the
// exact integral (relative to the matrix's largest entry) for the weights dominance, level and diffuse
// (measured against a product rule of degree 199: tests/audio/field_test.cpp prints the table and checks
// the chosen design to φ = 1). The error falls about tenfold per two degrees of t.
double rapidity_limit(int t) noexcept {
  switch (t) {
    case 7:
      return 0.0;
    case 13:
      return 0.2;
    case 21:
      return 0.6;
    case 31:
      return 1.0;
    case 41:
      return 1.3;
    default:
      return 1e9;
  }
}

}  // namespace

// M^ℓ_{mm'} = u U + v V + w W with (δ = δ_{m0}; d = (ℓ+m')(ℓ−m') for |m'| < ℓ, else 2ℓ(2ℓ−1))
//   u = √((ℓ+m)(ℓ−m)/d),  v = ½ √((1+δ)(ℓ+|m|−1)(ℓ+|m|)/d) (1 − 2δ),  w = −½ √((ℓ−|m|−1)(ℓ−|m|)/d) (1 − δ)
//   U = P⁰_{m m'};  V, W the P^{±1} combinations of the erratum (below).
void rotation_matrix(int order, const std::array<double, 9>& rot, double* m) noexcept {
  const int k = (order + 1) * (order + 1);
  std::fill(m, m + k * k, 0.0);
  Blocks r{};
  r[0][0][0] = 1;
  // Degree 1: ACN 1, 2, 3 are y, z, x, i.e. m = −1, 0, 1 ↦ ADM axis 1, 2, 0.
  const int axis[3] = {1, 2, 0};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r[1][a][b] = rot[static_cast<std::size_t>(3 * axis[a] + axis[b])];
  for (int l = 2; l <= order; ++l)
    for (int mm = -l; mm <= l; ++mm)
      for (int mp = -l; mp <= l; ++mp) {
        const int am = std::abs(mm);
        const double delta = mm == 0 ? 1 : 0;
        const double d = std::abs(mp) < l ? static_cast<double>((l + mp) * (l - mp)) : 2.0 * l * (2.0 * l - 1);
        const double cu = std::sqrt((l + mm) * (l - mm) / d);
        const double cv = 0.5 * std::sqrt((1 + delta) * (l + am - 1) * (l + am) / d) * (1 - 2 * delta);
        const double cw = -0.5 * std::sqrt((l - am - 1) * (l - am) / d) * (1 - delta);
        double s = 0;
        if (cu != 0) s += cu * p_term(r, 0, l, mm, mp);
        if (cv != 0) {
          double v;
          if (mm == 0)
            v = p_term(r, 1, l, 1, mp) + p_term(r, -1, l, -1, mp);
          else if (mm > 0)
            v = p_term(r, 1, l, mm - 1, mp) * std::sqrt(1.0 + (mm == 1)) - p_term(r, -1, l, -mm + 1, mp) * (mm != 1);
          else
            v = p_term(r, 1, l, mm + 1, mp) * (mm != -1) + p_term(r, -1, l, -mm - 1, mp) * std::sqrt(1.0 + (mm == -1));
          s += cv * v;
        }
        if (cw != 0) {
          const double w = mm > 0 ? p_term(r, 1, l, mm + 1, mp) + p_term(r, -1, l, -mm - 1, mp)
                                  : p_term(r, 1, l, mm - 1, mp) - p_term(r, -1, l, -mm + 1, mp);
          s += cw * w;
        }
        r[l][mm + l][mp + l] = s;
      }
  for (int l = 0; l <= order; ++l)
    for (int a = -l; a <= l; ++a)
      for (int b = -l; b <= l; ++b) m[(l * l + l + a) * k + (l * l + l + b)] = r[l][a + l][b + l];
}

std::string_view weight_name(Weight w) noexcept {
  switch (w) {
    case Weight::dominance:
      return "dominance";
    case Weight::level:
      return "level";
    case Weight::diffuse:
      return "diffuse";
    case Weight::tensor:
      return "tensor";
  }
  return "?";
}

double weight_of(Weight w, double d, int order) noexcept {
  switch (w) {
    case Weight::dominance:
      return d;
    case Weight::level:
      return 1.0;
    case Weight::diffuse:
      return 1.0 / d;
    case Weight::tensor:
      return std::pow(d, order);
  }
  return 1.0;
}

SphereMapper::SphereMapper(int order) : order_(order), channels_((order + 1) * (order + 1)) {
  if (order < 1 || order > max_field_order)
    throw std::invalid_argument("sound field: order " + std::to_string(order) + " is not supported (1 to 3)");
  for (const auto& d : detail::t_designs()) {
    if (d.degree < 2 * order + 1) continue;
    Table t;
    t.degree = d.degree;
    t.points = 2 * d.pairs;
    t.u.resize(static_cast<std::size_t>(3 * t.points));
    t.a.resize(static_cast<std::size_t>(t.points * channels_));
    double y[max_field_channels];
    for (int i = 0; i < t.points; ++i) {
      const double sign = i < d.pairs ? 1.0 : -1.0;
      const double* p = d.points + 3 * (i % d.pairs);
      double* u = &t.u[static_cast<std::size_t>(3 * i)];
      for (int c = 0; c < 3; ++c) u[c] = sign * p[c];
      sn3d(order, u, y);
      for (int j = 0; j < channels_; ++j)
        t.a[static_cast<std::size_t>(i * channels_ + j)] = (2 * degree_of(j) + 1) * y[j] / t.points;
    }
    tables_.push_back(std::move(t));
  }
  if (tables_.empty()) throw std::logic_error("sound field: no t-design of degree " + std::to_string(2 * order + 1));
}

std::vector<int> SphereMapper::degrees() const {
  std::vector<int> out;
  for (const auto& t : tables_) out.push_back(t.degree);
  return out;
}

void SphereMapper::matrix_on(const Lorentz& l, Weight w, int degree, double* m) const noexcept {
  const Table* t = &tables_.back();
  for (const auto& x : tables_)
    if (x.degree == degree) t = &x;
  const int k = channels_;
  std::fill(m, m + k * k, 0.0);
  double g[3], y[max_field_channels];
  for (int i = 0; i < t->points; ++i) {
    const double* u = &t->u[static_cast<std::size_t>(3 * i)];
    const double d = map_direction(l, u, g);
    sn3d(order_, g, y);
    const double wi = weight_of(w, d, order_);
    const double* a = &t->a[static_cast<std::size_t>(i * k)];
    for (int r = 0; r < k; ++r) {
      const double b = wi * y[r];
      double* row = m + r * k;
      for (int c = 0; c < k; ++c) row[c] += b * a[c];
    }
  }
}

int SphereMapper::design_for(const Lorentz& l, Weight w) const noexcept {
  if (w == Weight::tensor) return tables_.front().degree;  // polynomial of degree 2N: exact on the smallest
  // The measured largest relative error of the order-3 projection, by design and rapidity, falls as
  // e^{−c t}: the degree needed grows about linearly with φ (docs/audio.md). Bounds from that table.
  const double phi = l.rapidity();
  for (const auto& t : tables_)
    if (phi <= rapidity_limit(t.degree)) return t.degree;
  return tables_.back().degree;
}

void SphereMapper::matrix(const Lorentz& l, Weight w, double* m) const noexcept {
  if (l.is_rotation()) {
    rotation_matrix(order_, rotation_part(l), m);
    return;
  }
  matrix_on(l, w, design_for(l, w), m);
}

}  // namespace versor::audio::hoa
