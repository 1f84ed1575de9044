// The parent project's program on versor::engine, taken in with FetchContent: the circle through
// (2, 1, 0), (1, 2, 0), (0, 1, 0) is centred on (1, 1, 0) with radius 1 (tests/install/consumer/main.cpp).
#include <cmath>
#include <cstdio>
#include <versor/cga.hpp>

using namespace versor::cga;

int main() {
  const Cir circle = point(2, 1, 0) ^ point(1, 2, 0) ^ point(0, 1, 0);
  const Pnt c = Round::center(circle);
  const bool ok = std::fabs(c[0] - 1) < 1e-12 && std::fabs(c[1] - 1) < 1e-12 && std::fabs(c[2]) < 1e-12 &&
                  std::fabs(Round::radius(circle) - 1) < 1e-12;
  std::printf("parent: centre (%g, %g, %g), radius %g\n", c[0], c[1], c[2], Round::radius(circle));
  return ok ? 0 : 1;
}
