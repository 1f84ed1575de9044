// The "hyper fluid" (thesis §4.8.1, figure 4.12, §6.5.4): a field of tangent vectors τ = no∧t — boost
// generators — kept incompressible by treating their coefficients as a velocity (stable_fluid.hpp), whose
// interpolated boost warps points:
//
//     x ← K x K̃ (normalised),  K = exp(dt τ(x)) = 1 + dt τ(x)   (Gen::trv; about the world origin)
//       = (x + |x|² s)/σ,       s = −dt (τ₁, τ₂, τ₃)  (τ is stored on e_i∧no: no∧s = −s_i e_i∧no),
//                               σ = 1 + 2 s·x + |s|²|x|²
//
// A point the boost would send through infinity (σ ≤ 0) is left where it is. Likewise a field of dual
// lines L (twists) moves points by the interpolated motor exp(dt L(x)) (Gen::mot), and its flow velocity
// at x, v = ω × x − 2d (ω = −2 axis(B), d the direction part: L = B + d), carries the twist field along
// itself (TwistField::step: diffuse and advect; a single twist's flow is rigid, so divergence-free, but
// blends of twists are not projected).
//
//     versor::sim::HyperFluid<float> hf(32, 32, 32, 2.0f / 31, Vec(-1, -1, -1));   // the cube [−1, 1]³
//     hf.velocity()(0, 0, 0) = cgaf::Tnv(0.3f, 0, 0);
//     hf.step(1.0f / 60);
//     hf.warp(xs, ys, zs, n, 1.0f / 60);          // bend a mesh of n points
#pragma once

#include <cstddef>
#include <span>

#include "versor/ga/ga.hpp"
#include "versor/geo/gen.hpp"
#include "versor/sim/field.hpp"
#include "versor/sim/stable_fluid.hpp"

namespace versor::sim {

// Boost n points (SoA, in place) by the field's interpolated generator for dt (see the header).
template <class T>
void boost_points(const Field<cga_t::Tnv<T>>& field, T dt, T* __restrict x, T* __restrict y, T* __restrict z,
                  std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const T px = x[i], py = y[i], pz = z[i];
    const cga_t::Tnv<T> tau = field.sample(cga_t::Vec<T>(px, py, pz));
    const T sx = -dt * tau[0], sy = -dt * tau[1], sz = -dt * tau[2];
    const T xx = px * px + py * py + pz * pz;
    const T sigma = T(1) + T(2) * (sx * px + sy * py + sz * pz) + (sx * sx + sy * sy + sz * sz) * xx;
    if (!(sigma > T(0))) continue;  // through infinity: stays
    const T r = T(1) / sigma;
    x[i] = (px + xx * sx) * r;
    y[i] = (py + xx * sy) * r;
    z[i] = (pz + xx * sz) * r;
  }
}
// The same for conformal points (any weight in, weight 1 out).
template <class T>
void boost_points(const Field<cga_t::Tnv<T>>& field, T dt, std::span<cga_t::Pnt<T>> points) noexcept {
  for (auto& p : points) {
    T x = p[0] / p[3], y = p[1] / p[3], z = p[2] / p[3];
    boost_points(field, dt, &x, &y, &z, 1);
    p = cga_t::point(x, y, z);
  }
}

// Twist n points (SoA, in place) by the field's interpolated motor exp(dt L(x)).
template <class T>
void twist_points(const Field<cga_t::Dll<T>>& field, T dt, T* __restrict x, T* __restrict y, T* __restrict z,
                  std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const cga_t::Dll<T> l = field.sample(cga_t::Vec<T>(x[i], y[i], z[i]));
    const cga_t::Mot<T> m = ::versor::geo::Gen::mot(dt * l);
    const cga_t::Pnt<T> p = cga_t::point(x[i], y[i], z[i]).spin(m);
    x[i] = p[0] / p[3], y[i] = p[1] / p[3], z[i] = p[2] / p[3];
  }
}

// The velocity of the point x under the flow exp(t L): ω × x − 2d.
template <class T>
[[nodiscard]] constexpr cga_t::Vec<T> twist_velocity(const cga_t::Dll<T>& l, const cga_t::Vec<T>& x) noexcept {
  const T w0 = T(-2) * l[2], w1 = T(2) * l[1], w2 = T(-2) * l[0];  // ω = −2 axis_of(B), axis_of(B) = (b23, −b13, b12)
  return cga_t::Vec<T>(w1 * x[2] - w2 * x[1] - T(2) * l[3], w2 * x[0] - w0 * x[2] - T(2) * l[4],
                       w0 * x[1] - w1 * x[0] - T(2) * l[5]);
}

// A boost-generator fluid (Fluid<Tnv>) that warps points.
template <class T>
class HyperFluid : public Fluid<cga_t::Tnv<T>> {
 public:
  using Fluid<cga_t::Tnv<T>>::Fluid;
  void warp(T* x, T* y, T* z, std::size_t n, T dt) const noexcept { boost_points(this->velocity(), dt, x, y, z, n); }
};

// A field of twists, carried along its own flow and smoothed; it moves points by exp(dt L(x)).
template <class T>
class TwistField {
 public:
  using Dll = cga_t::Dll<T>;
  using Vec = cga_t::Vec<T>;

  T viscosity = T(0);
  int sweeps = 20;

  explicit TwistField(int nx, int ny = 1, int nz = 1, T spacing = T(1), const Vec& origin = Vec(0, 0, 0))
      : twists_(nx, ny, nz, spacing, origin), flow_(nx, ny, nz, spacing, origin) {}

  [[nodiscard]] Field<Dll>& twists() noexcept { return twists_; }
  [[nodiscard]] const Field<Dll>& twists() const noexcept { return twists_; }

  void step(T dt) noexcept {
    const T h = twists_.spacing();
    diffuse(twists_, dt * viscosity / (h * h), sweeps);
    // the flow at the faces (the staggered reading of advect): velocity of each face's centre
    for (int k = 0; k < twists_.nz(); ++k)
      for (int j = 0; j < twists_.ny(); ++j)
        for (int i = 0; i < twists_.nx(); ++i) {
          const Vec c = twists_.position(i, j, k);
          const Dll& l = twists_(i, j, k);
          const T half = T(0.5) * h;
          flow_(i, j, k) = Vec(twist_velocity(l, Vec(c[0] + half, c[1], c[2]))[0],
                               twist_velocity(l, Vec(c[0], c[1] + half, c[2]))[1],
                               twist_velocity(l, Vec(c[0], c[1], c[2] + half))[2]);
        }
    advect(twists_, flow_, dt);
  }
  void warp(T* x, T* y, T* z, std::size_t n, T dt) const noexcept { twist_points(twists_, dt, x, y, z, n); }

 private:
  Field<Dll> twists_;
  Field<Vec> flow_;
};

}  // namespace versor::sim
