// The hyper fluid: a uniform boost field moves points as Gen::trv, a uniform twist field as Gen::mot,
// and the boost field stays incompressible while it warps a mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>
#include <versor/cga.hpp>
#include <versor/sim/hyper_fluid.hpp>

#include "support.hpp"

namespace {
using namespace versor::cga;
namespace Gen = versor::geo::Gen;
using versor::sim::Field;
using versor::test::near;

Vec euclidean(const auto& p) {
  return Vec(p.template get<1>() / p.template get<8>(), p.template get<2>() / p.template get<8>(),
             p.template get<4>() / p.template get<8>());
}

TEST(HyperFluid, AUniformBoostFieldMovesPointsAsTheTransversor) {
  const Tnv tau(0.3, -0.2, 0.4);
  Field<Tnv> field(4, 4, 4, 1.0, Vec(-1.5, -1.5, -1.5));
  field.fill(tau);
  std::mt19937 rng(50);
  std::uniform_real_distribution<double> u(-1.4, 1.4);
  std::vector<double> x(100), y(100), z(100);
  for (int i = 0; i < 100; ++i) x[i] = u(rng), y[i] = u(rng), z[i] = u(rng);
  const auto x0 = x, y0 = y, z0 = z;
  const double dt = 0.5;
  versor::sim::boost_points(field, dt, x.data(), y.data(), z.data(), 100);
  for (int i = 0; i < 100; ++i) {
    const Vec want = euclidean(sandwich(Gen::trv(dt * tau), point(x0[i], y0[i], z0[i])));
    EXPECT_TRUE(near(Vec(x[i], y[i], z[i]), want, 1e-12));
  }
  // conformal points, through the same path
  std::vector<Pnt> pts{point(0.2, 0.4, -0.3), 2.0 * point(-1, 0.5, 0.25)};
  versor::sim::boost_points(field, dt, std::span<Pnt>(pts));
  EXPECT_TRUE(near(pts[1], point(euclidean(sandwich(Gen::trv(dt * tau), point(-1, 0.5, 0.25)))), 1e-12));
  // a point the boost would send through infinity stays
  Field<Tnv> through(1);
  through.fill(Tnv(1, 0, 0));  // s = −e1
  double px = 1, py = 0, pz = 0;
  versor::sim::boost_points(through, 1.0, &px, &py, &pz, 1);
  EXPECT_EQ(px, 1.0);
}

TEST(HyperFluid, AUniformTwistFieldMovesPointsAsTheMotor) {
  std::mt19937 rng(51);
  const Dll l = versor::test::random_mv<Dll>(rng);
  versor::sim::TwistField<double> tf(3, 3, 3, 1.0, Vec(-1, -1, -1));
  tf.twists().fill(l);
  std::vector<double> x{0.1, -0.5, 0.9}, y{0.3, 0.2, -0.7}, z{-0.4, 0.6, 0.0};
  const auto x0 = x, y0 = y, z0 = z;
  tf.warp(x.data(), y.data(), z.data(), 3, 0.25);
  for (int i = 0; i < 3; ++i) {
    const Vec want = euclidean(point(x0[i], y0[i], z0[i]).spin(Gen::mot(0.25 * l)));
    EXPECT_TRUE(near(Vec(x[i], y[i], z[i]), want, 1e-12));
  }
  // the flow velocity is the derivative of exp(t L) on points
  const Vec p(0.4, -0.3, 0.8);
  const double e = 1e-6;
  const Vec fd = (1.0 / (2 * e)) * (euclidean(point(p).spin(Gen::mot(e * l))) - euclidean(point(p).spin(Gen::mot(-e * l))));
  EXPECT_TRUE(near(versor::sim::twist_velocity(l, p), fd, 1e-8));
  // a twist field's step keeps a uniform field uniform
  tf.viscosity = 0.1;
  tf.step(0.1);
  EXPECT_TRUE(near(tf.twists()(1, 1, 1), l, 1e-12));
}

TEST(HyperFluid, StaysIncompressibleWhileItWarpsAMesh) {
  versor::sim::HyperFluid<float> hf(12, 12, 12, 2.0f / 11, versor::cgaf::Vec(-1, -1, -1));
  hf.sweeps = 300;
  // the eight corner generators of figure 4.12, blended through the box
  hf.velocity().fill_with([](const versor::cgaf::Vec& p) {
    return versor::cgaf::Tnv(0.3f * p[1] * p[2], -0.2f * p[0], 0.25f * p[0] * p[1]);
  });
  std::vector<float> x, y, z;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) x.push_back(-0.9f + 0.2f * i), y.push_back(-0.9f + 0.2f * j), z.push_back(0.1f);
  for (int s = 0; s < 5; ++s) {
    hf.step(1.0f / 30);
    hf.warp(x.data(), y.data(), z.data(), x.size(), 1.0f / 30);
  }
  double mv = 0;
  for (std::size_t c = 0; c < hf.velocity().size(); ++c)
    for (std::size_t k = 0; k < 3; ++k) mv = std::max(mv, double(std::abs(hf.velocity().data()[c][k])));
  EXPECT_LT(hf.max_divergence(), 1e-3 * mv * 11);
  for (std::size_t i = 0; i < x.size(); ++i) ASSERT_TRUE(std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(z[i]));
  EXPECT_NE(x[37], -0.9f + 0.2f * 3);  // the mesh moved
}

}  // namespace
