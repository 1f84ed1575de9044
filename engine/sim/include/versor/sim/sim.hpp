// The simulation classes in one include (thesis §6.5.2–6.5.4): Frame, Chain (FABRIK) and the 3-link arm
// of figure 5.8, Field with Stam's stable fluids, and the hyper fluid (boost and twist fields).
//
//     #include <versor/sim/sim.hpp>
//     versor::sim::Frame<> f;  versor::sim::Chain<> c(4);  versor::sim::HyperFluid<float> h(32, 32, 32);
#pragma once

#include "versor/sim/arm.hpp"
#include "versor/sim/chain.hpp"
#include "versor/sim/field.hpp"
#include "versor/sim/frame.hpp"
#include "versor/sim/hyper_fluid.hpp"
#include "versor/sim/stable_fluid.hpp"
