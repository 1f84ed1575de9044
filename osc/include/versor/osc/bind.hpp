// A surface's own addresses bound to the Scene's nodes: the patch's [[osc.bind]] tables, so that a stock
// layout (TouchOSC's "Simple": /1/fader1 … /1/fader5, /1/toggle1 …, /3/xy, each from 0 to 1) drives a
// patch without editing the surface. Each binding is a write-only node of the address space: its
// arguments are checked against `in`, then argument k is mapped linearly onto its target's `out`,
//     y = out₀ + (x − in₀) · (out₁ − out₀) / (in₁ − in₀),
// and applied to target k as if sent there (the same checks, the same path; one message counted).
//
//     [[osc.bind]]
//     address = "/3/xy"                                                 # what the surface sends
//     to = ["/scene/glider/twist/pitch", "/voice/lead/spread"]         # one node (one number) per argument
//     in = [0, 1]                                                       # its values' range (default 0 … 1)
//     out = [[-0.3, 0.3], [0, 1]]                                       # each target's (default: its range)
//
//     auto b = versor::osc::add_bindings(nodes, scene.patch());   // appends the nodes; b.errors: what and where
#pragma once

#include <string>
#include <vector>
#include <versor/scene/patch.hpp>

#include "versor/osc/space.hpp"

namespace versor::osc {

struct BindResult {
  int added = 0;
  std::vector<std::string> errors;  // "file:line: [osc] bind[k] ...": a binding in error is left out
};

// Appends a node for every valid [[osc.bind]] of the patch to `nodes` (the tree built so far).
BindResult add_bindings(std::vector<Node>& nodes, const scene::Patch& patch);

}  // namespace versor::osc
