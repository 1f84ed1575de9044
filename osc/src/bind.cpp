// [[osc.bind]] (bind.hpp): the patch's bindings read and resolved against the tree built so far.
#include "versor/osc/bind.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace versor::osc {
namespace {

// [lo, hi] from a TOML array of two numbers, lo ≠ hi, both finite.
bool pair_of(const toml::node* v, std::pair<double, double>& out) {
  const auto* a = v ? v->as_array() : nullptr;
  if (!a || a->size() != 2) return false;
  const auto lo = (*a)[0].value<double>(), hi = (*a)[1].value<double>();
  if (!lo || !hi || !std::isfinite(*lo) || !std::isfinite(*hi) || *lo == *hi) return false;
  out = {*lo, *hi};
  return true;
}

// A node a binding may write: one number, writable, not itself a binding.
bool one_number(const Node& n) {
  if (n.action == Action::bind || (static_cast<int>(n.access) & 2) == 0 || n.ranges.size() != 1) return false;
  for (const auto& s : n.signatures)
    if (s == "f" || s == "i") return true;
  return false;
}

}  // namespace

BindResult add_bindings(std::vector<Node>& nodes, const scene::Patch& p) {
  BindResult out;
  if (!p.osc.given) return out;
  toml::table t;
  try {
    t = toml::parse(p.osc.toml);
  } catch (const toml::parse_error&) {
    return out;  // the table's syntax is reported by the other readers of [osc] (adm.cpp)
  }
  const auto* bind = t.get("bind");
  if (!bind) return out;
  const std::string at =
      (p.osc.at.file.empty() ? p.file.string() : p.osc.at.file) + ":" + std::to_string(p.osc.at.line) + ": [osc] bind";
  const auto* list = bind->as_array();
  if (!list) {
    out.errors.push_back(at + ": a list of tables ([[osc.bind]] address = \"/1/fader1\", to = \"/voice/...\")");
    return out;
  }
  std::unordered_map<std::string, int> index;
  for (std::size_t i = 0; i < nodes.size(); ++i) index.emplace(nodes[i].address, static_cast<int>(i));
  for (std::size_t k = 0; k < list->size(); ++k) {
    const std::string where = at + "[" + std::to_string(k) + "]";
    const auto* e = (*list)[k].as_table();
    if (!e) {
      out.errors.push_back(where + ": a table (address, to, in, out)");
      continue;
    }
    bool ok = true;
    const auto error = [&](const std::string& what) { out.errors.push_back(where + what), ok = false; };
    for (auto&& [key, v] : *e)
      if (key.str() != "address" && key.str() != "to" && key.str() != "in" && key.str() != "out")
        error(": unknown key " + std::string(key.str()) + " (address, to, in, out)");
    const auto address = (*e)["address"].value<std::string>();
    if (!address || address->size() < 2 || address->front() != '/' || is_pattern(*address) ||
        address->find(' ') != std::string::npos) {
      error(" address: an OSC address without pattern characters, e.g. \"/1/fader1\"");
      continue;
    }
    if (index.count(*address)) {
      error(" address: " + *address + " is already a node of the address space");
      continue;
    }
    // to: one address or a list, one per argument
    std::vector<std::string> to;
    if (const auto s = (*e)["to"].value<std::string>()) {
      to.push_back(*s);
    } else if (const auto* a = e->get("to") ? e->get("to")->as_array() : nullptr) {
      for (const auto& x : *a)
        if (const auto s = x.value<std::string>()) to.push_back(*s);
      if (to.size() != a->size()) to.clear();
    }
    if (to.empty() || to.size() > 8) {
      error(" to: a node's address, or a list of 1 to 8 (one per argument)");
      continue;
    }
    std::vector<int> targets;
    for (const auto& a : to) {
      const auto it = index.find(a);
      if (it == index.end()) {
        error(" to: no node at " + a);
      } else if (!one_number(nodes[static_cast<std::size_t>(it->second)])) {
        error(" to: " + a + " does not take one number");
      } else {
        targets.push_back(it->second);
      }
    }
    if (!ok) continue;
    std::pair<double, double> in{0, 1};
    if (e->get("in") && !pair_of(e->get("in"), in)) error(" in: [lo, hi], two different finite numbers");
    std::vector<std::pair<double, double>> outs;
    for (int t : targets) outs.push_back(nodes[static_cast<std::size_t>(t)].ranges[0]);
    if (const auto* o = e->get("out")) {
      std::pair<double, double> one;
      const auto* a = o->as_array();
      if (targets.size() == 1 && pair_of(o, one)) {
        outs[0] = one;
      } else if (a && a->size() == targets.size() &&
                 std::all_of(a->begin(), a->end(), [](const toml::node& x) { return x.is_array(); })) {
        for (std::size_t j = 0; j < targets.size(); ++j)
          if (!pair_of(&(*a)[j], outs[j]))
            error(" out[" + std::to_string(j) + "]: [lo, hi], two different finite numbers");
      } else {
        error(" out: [lo, hi] for one target, or one such pair per target");
      }
    }
    for (std::size_t j = 0; ok && j < targets.size(); ++j) {
      const Node& n = nodes[static_cast<std::size_t>(targets[j])];
      const auto [lo, hi] = n.ranges[0];
      const double a = std::min(outs[j].first, outs[j].second), b = std::max(outs[j].first, outs[j].second);
      if (!std::isfinite(a) || !std::isfinite(b))
        error(" out: " + n.address + " has no finite range: give its out = [lo, hi]");
      else if (a < lo || b > hi)
        error(" out: [" + number_text(outs[j].first) + ", " + number_text(outs[j].second) + "] leaves " + n.address +
              "'s range [" + number_text(lo) + ", " + number_text(hi) + "]");
    }
    if (!ok) continue;
    Node n;
    n.address = *address;
    n.action = Action::bind;
    n.access = Access::write;
    n.signatures = {std::string(targets.size(), 'f')};
    n.ranges.assign(targets.size(), {std::min(in.first, in.second), std::max(in.first, in.second)});
    n.bound_to = to;  // AddressSpace resolves them to indices once the tree is sorted
    n.bound_in = in;
    n.bound_out = outs;
    n.description = "bound (" + number_text(in.first) + " … " + number_text(in.second) + "):";
    for (std::size_t j = 0; j < targets.size(); ++j)
      n.description += (j ? ", " : " ") + nodes[static_cast<std::size_t>(targets[j])].address + " " +
                       number_text(outs[j].first) + " … " + number_text(outs[j].second);
    index.emplace(n.address, static_cast<int>(nodes.size()));
    nodes.push_back(std::move(n));
    ++out.added;
  }
  return out;
}

}  // namespace versor::osc
