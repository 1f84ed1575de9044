// Chain: forward kinematics is the product of joint and link motors; FABRIK reaches every reachable
// target (FK(IK(x)) = x), straightens towards unreachable ones and says so, and keeps joint limits.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <versor/cga.hpp>
#include <versor/sim/chain.hpp>

#include "support.hpp"

namespace {
using namespace versor::cga;
namespace Gen = versor::geo::Gen;
using versor::sim::Chain;
using versor::test::near;
using versor::test::random_unit;

double length(const Vec& v) { return std::sqrt((v <= v)[0]); }

// A chain of n joints with random link offsets (lengths 0.5–1.5) and random fixed link rotations.
Chain<> random_chain(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<double> u(0.5, 1.5), a(-0.5, 0.5);
  Chain<> c(n);
  c.base().pos(Vec(0.2, -0.1, 0.3));
  for (std::size_t i = 0; i < n; ++i) {
    c.link(i).pos(u(rng) * random_unit(rng));
    c.link(i).rot(Gen::rot(random_unit(rng), a(rng)));
  }
  return c;
}
void random_pose(Chain<>& c, std::mt19937& rng, double max_angle) {
  std::uniform_real_distribution<double> a(-max_angle, max_angle);
  for (std::size_t i = 0; i < c.size(); ++i) c.joint(i).rot(Gen::rot(random_unit(rng), a(rng)));
  c.fk();
}

TEST(Chain, ForwardKinematicsComposesJointsAndLinks) {
  Chain<> c(2);
  c.link(0).pos(Vec(1, 0, 0));
  c.link(1).pos(Vec(1, 0, 0));
  c.joint(1).rot(Gen::rot(Vec(0, 0, 1), 0.5 * pi));  // the elbow turns a quarter about z
  c.fk();
  EXPECT_TRUE(near(c.position(1), Vec(1, 0, 0), 1e-15));
  EXPECT_TRUE(near(c.end(), Vec(1, 1, 0), 1e-15));
  // in general F_i = F_{i−1} L_{i−1} J_i
  std::mt19937 rng(10);
  Chain<> r = random_chain(rng, 4);
  random_pose(r, rng, 2.0);
  Mot m = Mot(r.base().mot() * r.joint(0).mot());
  for (std::size_t i = 1; i < 4; ++i) m = Mot(m * r.link(i - 1).mot() * r.joint(i).mot());
  EXPECT_TRUE(near(r.frame(3), m, 1e-13));
}

TEST(Chain, FabrikReachesEveryReachableTarget) {
  std::mt19937 rng(11);
  int worst_iterations = 0;
  for (int t = 0; t < 40; ++t) {
    Chain<> c = random_chain(rng, 5);
    random_pose(c, rng, 2.5);
    const Vec target = c.end();  // reachable by construction
    random_pose(c, rng, 2.5);   // start elsewhere
    const auto r = c.solve(target);
    EXPECT_TRUE(r.reached) << "residual " << r.residual << " after " << r.iterations;
    EXPECT_LT(length(c.end() - target), 1e-9);
    worst_iterations = std::max(worst_iterations, r.iterations);
  }
  RecordProperty("worst_iterations", worst_iterations);
}

TEST(Chain, UnreachableTargetStraightensTowardsItAndSaysSo) {
  std::mt19937 rng(12);
  Chain<> c = random_chain(rng, 4);
  random_pose(c, rng, 1.0);
  double total = 0;
  for (std::size_t i = 0; i < 3; ++i) total += length(c.position(i + 1) - c.position(i));
  total += length(c.end() - c.position(3));
  const Vec root = c.position(0), dir = random_unit(rng);
  const Vec target = root + (total + 2.0) * dir;
  const auto r = c.solve(target);
  EXPECT_FALSE(r.reached);
  EXPECT_NEAR(r.residual, 2.0, 1e-9);  // the nearest pose: straight at the target
  EXPECT_TRUE(near(c.end(), root + total * dir, 1e-9));
}

TEST(Chain, JointLimitsAreKept) {
  std::mt19937 rng(13);
  const double limit = 0.6;
  int reached = 0;
  const int trials = 100;
  for (int t = 0; t < trials; ++t) {
    Chain<> c(4);
    for (std::size_t i = 0; i < 4; ++i) {
      c.link(i).pos(Vec(1, 0, 0));
      c.limit(i) = limit;
    }
    // a target made by a pose inside the limits (each link within `limit` of its rest direction)
    std::uniform_real_distribution<double> a(-0.9 * limit, 0.9 * limit);
    for (std::size_t i = 0; i < 4; ++i) c.joint(i).rot(Gen::rot(random_unit(rng), a(rng)));
    c.fk();
    const Vec target = c.end();
    for (std::size_t i = 0; i < 4; ++i) c.joint(i).rot(Rot(1, 0, 0, 0));
    const auto r = c.solve(target);
    reached += r.reached;
    // every link within its cone: angle(J_i e1, e1) ≤ limit
    for (std::size_t i = 0; i < 4; ++i) {
      const Vec d = Vec(1, 0, 0).spin(c.joint(i).rot());
      EXPECT_LE(std::acos(std::min(1.0, d[0])), limit + 1e-9);
    }
  }
  RecordProperty("reached_with_limits", reached);
  // FABRIK with cones is not complete; with restarts from poses inside the cones it reaches ~99% of
  // targets made by such poses (296 of 300 with this generator), not all: see docs/simulation.md.
  EXPECT_GE(reached, trials * 97 / 100);
}

TEST(Chain, EmptyAndDegenerateChains) {
  Chain<> empty;
  const auto r = empty.solve(Vec(1, 0, 0));
  EXPECT_FALSE(r.reached);
  EXPECT_NEAR(r.residual, 1.0, 1e-15);
  Chain<> c(2);  // zero-length links: the target is reached only at the base
  c.fk();
  const auto s = c.solve(Vec(0, 0, 0));
  EXPECT_TRUE(s.reached);
  const auto u = c.solve(Vec(0, 1, 0));
  EXPECT_FALSE(u.reached);
  EXPECT_NEAR(u.residual, 1.0, 1e-15);
}

}  // namespace
