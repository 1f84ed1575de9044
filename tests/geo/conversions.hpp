// Between the plain 3-vectors of euclid.hpp (the tests' independent truth) and the conformal model:
// up(x) the point of x, vec(x) the Euclidean vector, loc(P) the position of a point or dual sphere.
#pragma once

#include <versor/cga.hpp>

#include "euclid.hpp"

namespace versor::test::euclid {

inline cga::Pnt up(V3 x) { return cga::point(x[0], x[1], x[2]); }
inline cga::Vec vec(V3 x) { return cga::Vec(x[0], x[1], x[2]); }
inline V3 loc(const cga::Pnt& p) { return {p[0] / p[3], p[1] / p[3], p[2] / p[3]}; }

}  // namespace versor::test::euclid
