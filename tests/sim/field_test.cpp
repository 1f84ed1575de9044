// Field: trilinear sampling reproduces linear fields, diffusion keeps the total, advection of a constant
// field changes nothing and of a linear field shifts it exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <versor/cga.hpp>
#include <versor/sim/stable_fluid.hpp>

#include "support.hpp"

namespace {
using namespace versor::cga;
using versor::sim::Field;
using versor::test::near;

// A linear field of dual lines: L(x) = L0 + x L1 + y L2 + z L3.
struct LinearDll {
  Dll l0, l1, l2, l3;
  Dll operator()(const Vec& p) const { return l0 + p[0] * l1 + p[1] * l2 + p[2] * l3; }
};

TEST(Field, SamplingReproducesALinearFieldExactly) {
  std::mt19937 rng(30);
  const LinearDll f{versor::test::random_mv<Dll>(rng), versor::test::random_mv<Dll>(rng),
                    versor::test::random_mv<Dll>(rng), versor::test::random_mv<Dll>(rng)};
  Field<Dll> field(7, 5, 6, 0.25, Vec(-1, 0.5, 2));
  field.fill_with(f);
  std::uniform_real_distribution<double> ux(-1, -1 + 6 * 0.25), uy(0.5, 0.5 + 4 * 0.25), uz(2, 2 + 5 * 0.25);
  for (int t = 0; t < 200; ++t) {
    const Vec p(ux(rng), uy(rng), uz(rng));
    EXPECT_TRUE(near(field.sample(p), f(p), 1e-13));
  }
  // at the cells themselves, the cell's value
  EXPECT_TRUE(near(field.sample(field.position(3, 2, 4)), field(3, 2, 4), 1e-14));
  // outside: clamped to the nearest boundary cell; NaN: cell 0
  EXPECT_TRUE(near(field.sample(Vec(-9, 0.5, 2)), field(0, 0, 0), 1e-14));
  EXPECT_TRUE(near(field.sample(Vec(std::nan(""), 0.5, 2)), field(0, 0, 0), 0));
}

TEST(Field, OneAndTwoDimensionalGrids) {
  Field<double> line(11, 1, 1, 0.1);
  line.fill_with([](const Vec& p) { return 3 * p[0] - 1; });
  EXPECT_EQ(line.dimensions(), 1);
  EXPECT_NEAR(line.sample(Vec(0.537, 7, -3)), 3 * 0.537 - 1, 1e-14);  // y, z ignored
  Field<Drv> plane(9, 4, 1, 0.5);
  plane.fill_with([](const Vec& p) { return Drv(p[0], p[1], p[0] - 2 * p[1]); });
  EXPECT_EQ(plane.dimensions(), 2);
  EXPECT_TRUE(near(plane.sample(Vec(1.3, 0.7, 0)), Drv(1.3, 0.7, 1.3 - 1.4), 1e-14));
  Field<Vec> bad(0, -3, 1, -1.0);  // sizes below 1 and a bad spacing: one cell, spacing 1
  EXPECT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad.spacing(), 1.0);
}

TEST(Field, DiffusionConservesTheTotal) {
  std::mt19937 rng(31);
  Field<Dll> f(10, 8, 6);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 10; ++i) f(i, j, k) = versor::test::random_mv<Dll>(rng);
  const Dll before = f.total();
  versor::sim::diffuse(f, 0.2, 60);  // converged: contraction 1.2/2.2 per sweep
  EXPECT_TRUE(near(f.total(), before, 1e-10));
  // and it smooths: a long diffusion tends to the mean everywhere
  for (int r = 0; r < 10; ++r) versor::sim::diffuse(f, 50.0, 200);
  EXPECT_TRUE(near(f(3, 3, 3), (1.0 / 480) * before, 1e-3));
  // 1D: a spike spreads symmetrically and keeps its mass
  Field<double> line(21);
  line(10) = 1;
  versor::sim::diffuse(line, 0.5, 100);
  EXPECT_NEAR(line.total(), 1, 1e-12);
  EXPECT_NEAR(line(9), line(11), 1e-15);
  EXPECT_LT(line(10), 1);
}

TEST(Field, AdvectionOfAConstantFieldIsIdentity) {
  std::mt19937 rng(32);
  Field<Drv> velocity(8, 8, 8, 0.125);
  for (std::size_t c = 0; c < velocity.size(); ++c) velocity.data()[c] = versor::test::random_mv<Drv>(rng, -3, 3);
  const Dll constant = versor::test::random_mv<Dll>(rng);
  Field<Dll> f(8, 8, 8, 0.125);
  f.fill(constant);
  versor::sim::advect(f, velocity, 0.1);
  for (std::size_t c = 0; c < f.size(); ++c) ASSERT_TRUE(near(f.data()[c], constant, 1e-14));
}

TEST(Field, AdvectionShiftsALinearFieldExactly) {
  // uniform velocity (the faces' fluxes, so the interior centres move at v), a linear scalar field:
  // the semi-Lagrangian step is exact where the backtrace stays inside the grid
  const Vec v(0.3, -0.2, 0.1);
  Field<Vec> velocity(10, 10, 10, 0.1);
  velocity.fill(v);
  Field<double> f(10, 10, 10, 0.1);
  auto g = [](const Vec& p) { return 2 * p[0] - p[1] + 0.5 * p[2] + 1; };
  f.fill_with(g);
  const double dt = 0.2;
  versor::sim::advect(f, velocity, dt);
  for (int k = 2; k < 8; ++k)
    for (int j = 2; j < 8; ++j)
      for (int i = 2; i < 8; ++i) EXPECT_NEAR(f(i, j, k), g(f.position(i, j, k) - dt * v), 1e-13);
}

}  // namespace
