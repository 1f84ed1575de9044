// The geometry garden in one include (thesis §4–5, Tables 16–20): Op, Gen, Round, Flat, Tangent, meet,
// curved spaces and interpolation, as free functions templated on the scalar type. <versor/cga.hpp>
// makes them available as versor::cga::Round::center and so on.
#pragma once

#include "versor/geo/curved.hpp"
#include "versor/geo/flat.hpp"
#include "versor/geo/gen.hpp"
#include "versor/geo/interp.hpp"
#include "versor/geo/meet.hpp"
#include "versor/geo/op.hpp"
#include "versor/geo/round.hpp"
#include "versor/geo/tangent.hpp"
