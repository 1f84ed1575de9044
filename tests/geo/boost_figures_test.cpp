// Thesis figures 4.7 and 4.8: the unit circle σ of the xy plane boosted by B = exp(λ no∧e1).
//
// With K = 1 + no∧t, a point goes to (x + |x|²t)/(1 + 2t·x + |t|²|x|²); on the unit circle that is
// (x + t)/|x + t|², the inversion of the unit circle moved by t. So for t = λe1 the image is the circle
// of centre (λ/(λ² − 1), 0) and radius 1/|λ² − 1|: at λ = 1 a line, for λ > 1 a circle passed through
// infinity, hence turned inside out (figure 4.7).
//
// Envelope (figure 4.8): the family (x² + y²)(λ² − 1) − 2λx + 1 = 0 has ∂/∂λ: λ = x/(x² + y²); putting it
// back gives r⁴ − r² + x² = 0, i.e. r = |sin φ|: the two circles x² + (y ∓ ½)² = ¼, tangent at the
// origin. The thesis calls the envelope a cardioid; for this family it is not (the family is conjugate
// by inversion to unit circles sliding along a line, whose envelope is two lines), and the test checks
// the analytic envelope instead: every circle of the family touches both envelope circles.
#include <gtest/gtest.h>

#include <cmath>
#include <versor/cga.hpp>

#include "support.hpp"

namespace {
using namespace versor::cga;
using versor::test::near;

const Cir kUnitCircle = point(1, 0, 0) ^ point(0, 1, 0) ^ point(-1, 0, 0);  // counter-clockwise

Cir boosted(double lambda) { return kUnitCircle.spin(Gen::bst(Par(lambda * (no ^ e1)))); }

// Orientation in the xy plane: the sign of the e12∞ coefficient of the direction −(ni⌋σ)∧ni.
double orientation(const Cir& c) { return Round::direction(c)[0]; }

TEST(BoostFigures, Figure4_7CircleBecomesALineThenTurnsInsideOut) {
  const double original = orientation(kUnitCircle);
  for (double lambda : {0.1, 0.5, 0.9}) {
    const Cir c = boosted(lambda);
    EXPECT_GT(orientation(c) * original, 0) << lambda;
    const double expected_x = lambda / (lambda * lambda - 1), expected_r = 1 / std::abs(lambda * lambda - 1);
    EXPECT_NEAR(Round::center(c)[0], expected_x, 1e-12);
    EXPECT_NEAR(Round::radius(c), expected_r, 1e-12);
  }
  // λ = 1: a line (no part left without ni)
  for (double v : (ni ^ boosted(1.0)).c) EXPECT_NEAR(v, 0.0, 1e-12);
  for (double lambda : {1.1, 2.0, 5.0}) {
    const Cir c = boosted(lambda);
    EXPECT_LT(orientation(c) * original, 0) << lambda;  // reversed
    EXPECT_NEAR(Round::center(c)[0], lambda / (lambda * lambda - 1), 1e-12);
    EXPECT_NEAR(Round::radius(c), 1 / std::abs(lambda * lambda - 1), 1e-12);
  }
}

TEST(BoostFigures, Figure4_8EnvelopeIsTwoCirclesTangentAtTheOrigin) {
  for (double lambda = -4.0; lambda <= 4.0; lambda += 0.173) {
    if (std::abs(std::abs(lambda) - 1) < 1e-3) continue;  // lines
    const Cir c = boosted(lambda);
    const Pnt centre = Round::center(c);
    const double r = Round::radius(c);
    for (double side : {0.5, -0.5}) {  // envelope circles: centre (0, ±½), radius ½
      const double d = std::hypot(centre[0], centre[1] - side);
      const double tangency = std::min(std::abs(d - (r + 0.5)), std::abs(d - std::abs(r - 0.5)));
      EXPECT_LT(tangency, 1e-9) << "λ = " << lambda << " side " << side;
    }
  }
  // and a sampled envelope point: where neighbouring circles meet, r = |sin φ|
  for (double lambda : {0.3, 0.7, 1.6, 3.0}) {
    const double h = 1e-5;
    const auto meet_pair = versor::geo::meet(boosted(lambda), boosted(lambda + h));
    const auto [p, q] = Round::split(Par(meet_pair));
    for (const Pnt& x : {p, q}) {
      const double rr = std::hypot(x[0], x[1]), phi = std::atan2(x[1], x[0]);
      EXPECT_NEAR(rr, std::abs(std::sin(phi)), 1e-4) << lambda;
    }
  }
}
}  // namespace
