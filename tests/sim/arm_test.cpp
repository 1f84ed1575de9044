// The 3-link arm of figure 5.8, solved by meeting spheres and planes: FK(IK(x)) = x for every reachable
// target, and the nearest pose with reached = false for the others.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <versor/cga.hpp>
#include <versor/sim/arm.hpp>

#include "support.hpp"

namespace {
using namespace versor::cga;
using versor::sim::Arm3;
using versor::test::near;

double length(const Vec& v) { return std::sqrt((v <= v)[0]); }

// The distance by which a target misses the arm's reach (0 when reachable), from plain geometry.
double analytic_miss(const versor::sim::Arm3Lengths<double>& L, const Vec& base, const Vec& x) {
  Vec w = x - base;
  w[1] = 0;
  const double rho = length(w);
  const Vec u = rho > 0 ? (1.0 / rho) * w : Vec(1, 0, 0);
  const Vec j1 = base + Vec(0, L.height, 0), j3 = x - L.l3 * u;
  const double d = length(j3 - j1);
  if (d > L.l1 + L.l2) return d - (L.l1 + L.l2);
  if (d < std::abs(L.l1 - L.l2)) return std::abs(L.l1 - L.l2) - d;
  return 0;
}

TEST(Arm3, ReachesEveryReachableTarget) {
  const versor::sim::Arm3Lengths<double> lengths{.height = 1.0, .l1 = 2.0, .l2 = 1.5, .l3 = 0.5};
  const Vec base(0.3, -0.2, 0.1);
  Arm3<> arm(lengths, base);
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> u(-4.5, 4.5);
  int reachable = 0, unreachable = 0;
  for (int t = 0; t < 400; ++t) {
    const Vec x = base + Vec(u(rng), u(rng) + 1.0, u(rng));
    const double miss = analytic_miss(lengths, base, x);
    if (miss > 0 && miss < 1e-6) continue;  // on the edge of the workspace: either answer is right
    for (const bool elbow_up : {true, false}) {
      const auto r = arm.solve(x, elbow_up);
      if (miss == 0) {
        EXPECT_TRUE(r.reached) << "target " << x << " residual " << r.residual;
        EXPECT_LT(length(arm.chain().end() - x), 1e-9);
      } else {
        EXPECT_FALSE(r.reached);
        EXPECT_NEAR(r.residual, miss, 1e-9) << "target " << x;  // the nearest pose
      }
    }
    (miss == 0 ? reachable : unreachable)++;
  }
  EXPECT_GT(reachable, 100);
  EXPECT_GT(unreachable, 50);
}

TEST(Arm3, TheTwoElbowsAreMirrorImages) {
  Arm3<> arm({.height = 1.0, .l1 = 1.5, .l2 = 1.5, .l3 = 0.25});
  const Vec x(1.2, 1.4, 0.9);
  ASSERT_TRUE(arm.solve(x, true).reached);
  const Vec up = arm.chain().position(2);
  ASSERT_TRUE(arm.solve(x, false).reached);
  const Vec down = arm.chain().position(2);
  EXPECT_GT(up[1], down[1]);
  // both elbows at l1 from the shoulder and l2 from the wrist
  EXPECT_NEAR(length(up - arm.chain().position(1)), 1.5, 1e-12);
  EXPECT_NEAR(length(down - arm.chain().position(3)), 1.5, 1e-12);
}

TEST(Arm3, TargetAboveTheBaseUsesTheXyPlane) {
  Arm3<> arm({.height = 1.0, .l1 = 1.0, .l2 = 1.0, .l3 = 0.5});
  const auto r = arm.solve(Vec(0, 2.2, 0));
  EXPECT_TRUE(r.reached);
  EXPECT_NEAR(arm.chain().position(3)[2], 0, 1e-12);  // the arm stays in the xy plane
  EXPECT_NEAR(arm.chain().position(3)[0], -0.5, 1e-12);
}

}  // namespace
