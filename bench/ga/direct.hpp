// The direct formulas the engine's motor-on-point and batch transform are timed against: a unit motor
// M = T R (thesis §4.7) on a point written out by hand in plain scalar code, independent of the engine.
// With R = s + b12 e12 + b13 e13 + b23 e23, β = (b23, −b13, b12), t = (M_e1ni, M_e2ni, M_e3ni), q = M_e123ni:
//     y = x + 2s (x × β) + 2 ((x × β) × β),   τ = s t + t × β + q β
//     M (w no + x + h ni) M̃ = w no + (y − 2wτ) + (h − 2 τ·y + 2w|τ|²) ni
// and, for Euclidean points, x ↦ Q x + d with Q the rotation's matrix (its columns: e1, e2, e3 turned)
// and d = −2τ.
#pragma once

#include <cstddef>

namespace direct {

// c = M p M̃ for the 8 coefficients of a unit motor and the 5 of a point (canonical orders).
inline void motor_on_point(const double* __restrict m, const double* __restrict p, double* __restrict c) noexcept {
  const double s = m[0], b0 = m[3], b1 = -m[2], b2 = m[1], t0 = m[4], t1 = m[5], t2 = m[6], q = m[7];
  const double x0 = p[0], x1 = p[1], x2 = p[2], w = p[3], h = p[4];
  const double w0 = x1 * b2 - x2 * b1, w1 = x2 * b0 - x0 * b2, w2 = x0 * b1 - x1 * b0;
  const double y0 = x0 + 2 * (s * w0 + (w1 * b2 - w2 * b1));
  const double y1 = x1 + 2 * (s * w1 + (w2 * b0 - w0 * b2));
  const double y2 = x2 + 2 * (s * w2 + (w0 * b1 - w1 * b0));
  const double u0 = s * t0 + (t1 * b2 - t2 * b1) + q * b0;
  const double u1 = s * t1 + (t2 * b0 - t0 * b2) + q * b1;
  const double u2 = s * t2 + (t0 * b1 - t1 * b0) + q * b2;
  c[0] = y0 - 2 * w * u0;
  c[1] = y1 - 2 * w * u1;
  c[2] = y2 - 2 * w * u2;
  c[3] = w;
  c[4] = h - 2 * (u0 * y0 + u1 * y1 + u2 * y2) + 2 * w * (u0 * u0 + u1 * u1 + u2 * u2);
}

// x ↦ Q x + d of a unit motor: q[k][0..2] the row k of Q, q[k][3] = d_k.
struct Rigid {
  double q[3][4];
  explicit Rigid(const double* m) noexcept {
    for (int j = 0; j < 3; ++j) {
      double e[5] = {j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0, j == 2 ? 1.0 : 0.0, 0, 0};  // e_j, weight 0
      double r[5];
      motor_on_point(m, e, r);
      for (int k = 0; k < 3; ++k) q[k][j] = r[k];
    }
    const double origin[5] = {0, 0, 0, 1, 0};  // no: its image is d
    double r[5];
    motor_on_point(m, origin, r);
    for (int k = 0; k < 3; ++k) q[k][3] = r[k];
  }
  void apply(double* __restrict x, double* __restrict y, double* __restrict z, std::size_t n) const noexcept {
    for (std::size_t i = 0; i < n; ++i) {
      const double px = x[i], py = y[i], pz = z[i];
      x[i] = q[0][0] * px + q[0][1] * py + q[0][2] * pz + q[0][3];
      y[i] = q[1][0] * px + q[1][1] * py + q[1][2] * pz + q[1][3];
      z[i] = q[2][0] * px + q[2][1] * py + q[2][2] * pz + q[2][3];
    }
  }
};

}  // namespace direct
