// The address space (space.hpp): built from a Scene, looked up by address or pattern, read back.
#include "versor/osc/space.hpp"

#include <lo/lo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <versor/audio/commands.hpp>
#include <versor/scene/kinematics.hpp>

#include "versor/osc/adm.hpp"
#include "versor/osc/bind.hpp"
#include "versor/osc/devices.hpp"
#include "versor/osc/packet.hpp"

namespace versor::osc {
namespace {

namespace vs = ::versor::scene;
constexpr double inf = std::numeric_limits<double>::infinity();

const char* curve_name(vs::Curve c) {
  constexpr const char* names[] = {"linear", "exponential", "db", "power"};
  return names[static_cast<int>(c)];
}

// A voice parameter's name → what the engine calls it (nullopt-like: false when it has no audio path).
bool audio_param_of(std::string_view suffix, std::uint8_t& p, bool& gain) {
  using VP = audio::VoiceParam;
  gain = false;
  if (suffix == "frequency") return p = static_cast<std::uint8_t>(VP::frequency), true;
  if (suffix == "gain_db") return p = static_cast<std::uint8_t>(VP::gain_db), gain = true, true;
  if (suffix == "fm_ratio") return p = static_cast<std::uint8_t>(VP::fm_ratio), true;
  if (suffix == "fm_index") return p = static_cast<std::uint8_t>(VP::fm_index), true;
  if (suffix == "glide") return p = static_cast<std::uint8_t>(VP::glide), true;
  if (suffix == "spread") return p = static_cast<std::uint8_t>(audio::SourceParam::spread), true;
  if (suffix == "directivity") return p = static_cast<std::uint8_t>(audio::SourceParam::directivity), true;
  return false;
}

std::string slashed(std::string_view dotted) {
  std::string s(dotted);
  std::replace(s.begin(), s.end(), '.', '/');
  return s;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

struct Builder {
  std::vector<Node> nodes;
  Node& add(std::string address, Action a, std::vector<std::string> signatures, std::string value_types,
            std::vector<std::pair<double, double>> ranges, std::string unit, std::string description,
            Access access = Access::read_write, int index = -1) {
    Node n;
    n.address = std::move(address);
    n.action = a;
    n.signatures = std::move(signatures);
    n.value_types = std::move(value_types);
    n.ranges = std::move(ranges);
    n.unit = std::move(unit);
    n.description = std::move(description);
    n.access = access;
    n.index = index;
    nodes.push_back(std::move(n));
    return nodes.back();
  }
};

std::vector<std::pair<double, double>> same(int n, double lo, double hi) {
  return std::vector<std::pair<double, double>>(static_cast<std::size_t>(n), {lo, hi});
}

}  // namespace

bool is_pattern(std::string_view a) noexcept { return a.find_first_of("*?[]{}") != std::string_view::npos; }

AddressSpace::AddressSpace(std::vector<Node> nodes, std::uint32_t version, std::vector<std::string> errors)
    : nodes_(std::move(nodes)), version_(version), errors_(std::move(errors)) {
  for (std::size_t i = 0; i < nodes_.size(); ++i) index_.emplace(nodes_[i].address, static_cast<int>(i));
  for (Node& n : nodes_) {
    n.targets.clear();
    for (const auto& a : n.bound_to) n.targets.push_back(find(a));
  }
}

int AddressSpace::find(std::string_view address) const {
  const auto it = index_.find(std::string(address));
  return it == index_.end() ? -1 : it->second;
}

void AddressSpace::match(std::string_view pattern, std::vector<int>& out) const {
  out.clear();
  const std::string p(pattern);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (lo_pattern_match(nodes_[i].address.c_str(), p.c_str())) out.push_back(static_cast<int>(i));
}

std::string AddressSpace::nearest(std::string_view address) const {
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::string out;
  for (const Node& n : nodes_) {
    const std::size_t d = edit_distance(address, n.address);
    if (d < best) best = d, out = n.address;
  }
  return out;
}

Value AddressSpace::read(const Node& n, const vs::Scene& s) const {
  Value v;
  auto push_vec = [&](const cga::Vec& x) {
    for (int k = 0; k < 3; ++k) v.numbers.push_back(x[k]);
  };
  const auto entity_ok = [&] { return n.index >= 0 && n.index < s.entity_count(); };
  const auto mapping_ok = [&] { return n.index >= 0 && n.index < s.mapping_count(); };
  switch (n.action) {
    case Action::param:
      if (n.index >= 0 && n.index < s.params().size()) v.numbers.push_back(s.params().get(n.index));
      break;
    case Action::pose:
      if (entity_ok()) {
        const cga::Mot m = vs::motor_part(s.entity(n.index).world);
        for (int k = 0; k < 8; ++k) v.numbers.push_back(m[k]);
      }
      break;
    case Action::position:
      if (entity_ok()) push_vec(s.entity(n.index).placement.position);
      break;
    case Action::orientation:
      if (entity_ok()) {
        const cga::Rot& r = s.entity(n.index).placement.rotation;
        for (int k = 0; k < 4; ++k) v.numbers.push_back(r[k]);
      }
      break;
    case Action::twist:
      if (entity_ok()) {
        const cga::Dll d = s.twist_rate(n.index);
        for (int k = 0; k < 6; ++k) v.numbers.push_back(d[k]);
      }
      break;
    case Action::spin:
      if (entity_ok()) {
        push_vec(s.spin_axis(n.index));
        const auto i = s.params().find(s.entity(n.index).name + ".spin.speed");
        v.numbers.push_back(i ? s.params().get(*i) : 0.0);
      }
      break;
    case Action::move:
      if (entity_ok()) push_vec(s.move_velocity(n.index));
      break;
    case Action::boost:
      if (entity_ok()) push_vec(s.boost_vector(n.index));
      break;
    case Action::mapping_in:
      if (mapping_ok()) v.numbers = {s.transfer(n.index).in[0], s.transfer(n.index).in[1]};
      break;
    case Action::mapping_out:
      if (mapping_ok()) v.numbers = {s.transfer(n.index).out[0], s.transfer(n.index).out[1]};
      break;
    case Action::mapping_curve:
      if (mapping_ok()) v.text = curve_name(s.transfer(n.index).curve);
      break;
    case Action::mapping_exponent:
      if (mapping_ok()) v.numbers = {s.transfer(n.index).exponent};
      break;
    case Action::mapping_clamp:
      if (mapping_ok()) v.numbers = {s.transfer(n.index).clamp ? 1.0 : 0.0};
      break;
    case Action::mapping_smooth:
      if (mapping_ok()) v.numbers = {s.smoothing(n.index)};
      break;
    case Action::mapping_from:
      if (mapping_ok()) v.text = s.mapping(n.index).from.text;
      break;
    case Action::mapping_to:
      if (mapping_ok()) v.text = s.mapping(n.index).to;
      break;
    case Action::adm:
      v.numbers = adm_read(n, s);
      break;
    case Action::navigate:
      v.numbers = navigation_read(n, s);
      break;
    default:
      break;
  }
  return v;
}

AddressSpace build_space(const vs::Scene& scene, std::span<const std::uint32_t> voice_ids, std::uint32_t version) {
  Builder b;
  // the server's own
  b.add("/status", Action::status, {""}, "", {}, "",
        "replies /status.reply with the server's counters (docs/osc.md, Replies)", Access::write);
  b.add("/sync", Action::sync, {"i"}, "", {{-inf, inf}}, "",
        "replies /synced with the same id once every command before it is applied", Access::write);
  b.add("/notify", Action::notify, {"T", "Ti"}, "", {{0, 1}, {1, 65535}}, "",
        "1 subscribes the sender (or the sender's host at the given port) to the state stream, 0 ends it",
        Access::write);
  b.add("/get", Action::get, {"s"}, "", {}, "", "replies /get.reply <address> <value...> with a node's value now",
        Access::write);
  // the patch and the session
  b.add("/patch/reload", Action::patch_reload, {""}, "", {}, "",
        "reloads the patch from its files, keeping state; /done /patch/reload when swapped in", Access::write);
  b.add("/patch/load", Action::patch_load, {"s"}, "", {}, "",
        "loads another patch file of the patch's folder (a path inside it); /done /patch/load when swapped in",
        Access::write);
  b.add("/entity/new", Action::entity_new, {"ss", "ssfff", "sss", "sssfff"}, "", same(3, -1e4, 1e4), "",
        "creates an entity: name, kind (frame, or element with its expression), position (m) — a patch edit "
        "and a rebuild, as a reload; /done /entity/new",
        Access::write);
  b.add("/entity/remove", Action::entity_remove, {"s"}, "", {}, "",
        "removes an entity and the voices it carries (a patch edit and a rebuild); /done /entity/remove",
        Access::write);
  b.add("/record/start", Action::record_start, {"", "s"}, "", {}, "",
        "starts recording the output (to the given .wav file of the working folder, or the --record file)",
        Access::write);
  b.add("/record/stop", Action::record_stop, {""}, "", {}, "", "stops recording and finalises the file", Access::write);
  b.add("/midi/learn", Action::midi_learn, {"s"}, "", {}, "",
        "arms MIDI learn for a parameter (tone.frequency): the next control moved is bound to it, written into the "
        "patch, and told as /midi/learned <parameter> <binding>",
        Access::write);
  b.add("/record/score/start", Action::record_score_start, {"s"}, "", {}, "",
        "starts writing every accepted message to a score (a .score file of the working folder), as --record-score",
        Access::write);
  b.add("/record/score/stop", Action::record_score_stop, {""}, "", {}, "", "stops the score's recording and writes it",
        Access::write);
  b.add("/transport/load", Action::transport_load, {"s"}, "", {}, "",
        "loads a score (a file of the patch's folder) for the transport, stopped at its start", Access::write);
  b.add("/transport/play", Action::transport_play, {""}, "", {}, "",
        "plays the score (--score or /transport/load) from its position, on the audio clock", Access::write);
  b.add("/transport/stop", Action::transport_stop, {""}, "", {}, "", "stops the score where it is", Access::write);
  b.add("/transport/seek", Action::transport_seek, {"f"}, "", {{0, inf}}, "s",
        "moves the score's position to this time (playing on from there if it plays)", Access::write);

  // entities: placement and generators by components
  for (int e = 0; e < scene.entity_count(); ++e) {
    const std::string base = "/scene/" + scene.entity(e).name;
    b.add(base + "/pose", Action::pose, {"ffffffff"}, "ffffffff", same(8, -1e4, 1e4), "",
          "its placement as a motor (1, e12, e13, e23, e1ni, e2ni, e3ni, e123ni: docs/algebra.md); set in its "
          "parent's axes, read in the world's",
          Access::read_write, e);
    b.add(base + "/position", Action::position, {"fff"}, "fff", same(3, -1e4, 1e4), "m",
          "where it is (x, y, z), its orientation kept", Access::read_write, e);
    b.add(base + "/orientation", Action::orientation, {"ffff"}, "ffff", same(4, -1, 1), "",
          "its rotor (1, e12, e13, e23), normalised; its position kept", Access::read_write, e);
    b.add(base + "/twist", Action::twist, {"ffffff"}, "ffffff", same(6, -100, 100), "1/s",
          "the twist rate as a dual line (e12, e13, e23, e1ni, e2ni, e3ni) per second", Access::read_write, e);
    b.add(base + "/spin", Action::spin, {"ffff"}, "ffff", {{-1, 1}, {-1, 1}, {-1, 1}, {-100, 100}}, "rad/s",
          "a spin about its own position: the axis (x, y, z) and the speed", Access::read_write, e);
    b.add(base + "/move", Action::move, {"fff"}, "fff", same(3, -1000, 1000), "m/s", "its velocity (x, y, z)",
          Access::read_write, e);
    b.add(base + "/boost", Action::boost, {"fff"}, "fff", same(3, -100, 100), "1/(m s)",
          "the boost rate no∧t per second: the tangent vector t (x, y, z)", Access::read_write, e);
  }
  // every parameter at its own address
  std::vector<std::string_view> voice_names;
  for (const auto& v : scene.voices()) voice_names.push_back(v.name);
  const auto& params = scene.params();
  for (int i = 0; i < params.size(); ++i) {
    const vs::Param& p = params[i];
    const auto dot = p.name.find('.');
    const std::string_view head = std::string_view(p.name).substr(0, dot);
    const std::string_view rest = dot == std::string::npos ? "" : std::string_view(p.name).substr(dot + 1);
    std::string address;
    int voice = -1;
    for (std::size_t k = 0; k < voice_names.size(); ++k)
      if (voice_names[k] == head) voice = static_cast<int>(k);
    if (voice >= 0)
      address = "/voice/" + slashed(p.name);
    else if (head == "output")
      address = "/" + slashed(p.name);
    else
      address = "/scene/" + slashed(p.name);
    Node& n = b.add(address, Action::param, {p.integer ? "i" : "f"}, p.integer ? "i" : "f", {{p.min, p.max}}, p.unit,
                    p.description, Access::read_write, i);
    std::uint8_t ap = 0;
    bool gain = false;
    if (voice >= 0 && static_cast<std::size_t>(voice) < voice_ids.size() && audio_param_of(rest, ap, gain)) {
      n.voice = voice;
      n.source = voice_ids[static_cast<std::size_t>(voice)];
      n.audio_param = ap;
      n.output_gain = gain;
    }
  }
  // mappings, in patch order
  for (int k = 0; k < scene.mapping_count(); ++k) {
    const std::string base = "/mapping/" + std::to_string(k);
    const std::string what = scene.mapping(k).from.text + " → " + scene.mapping(k).to;
    b.add(base + "/in", Action::mapping_in, {"ff"}, "ff", same(2, -1e9, 1e9), "", "the input range of " + what,
          Access::read_write, k);
    b.add(base + "/out", Action::mapping_out, {"ff"}, "ff", same(2, -1e9, 1e9), "", "the output range of " + what,
          Access::read_write, k);
    b.add(base + "/curve", Action::mapping_curve, {"s"}, "s", {}, "",
          "linear, exponential, db or power (docs/scene.md)", Access::read_write, k);
    b.add(base + "/exponent", Action::mapping_exponent, {"f"}, "f", {{1e-3, 1e3}}, "", "the power curve's exponent",
          Access::read_write, k);
    b.add(base + "/clamp", Action::mapping_clamp, {"T"}, "T", {{0, 1}}, "", "the input clamped to its range",
          Access::read_write, k);
    b.add(base + "/smooth", Action::mapping_smooth, {"f"}, "f", {{0, 60}}, "s", "the smoothing time constant",
          Access::read_write, k);
    b.add(base + "/from", Action::mapping_from, {}, "s", {}, "", "what it reads (an expression)", Access::read, k);
    b.add(base + "/to", Action::mapping_to, {}, "s", {}, "", "the parameter it writes", Access::read, k);
  }
  add_adm_nodes(scene, b.nodes);
  add_device_nodes(scene, b.nodes);
  BindResult bound = add_bindings(b.nodes, scene.patch());  // last: they name the nodes above
  std::stable_sort(b.nodes.begin(), b.nodes.end(), [](const Node& x, const Node& y) { return x.address < y.address; });
  return AddressSpace(std::move(b.nodes), version, std::move(bound.errors));
}

std::string markdown(const AddressSpace& space, const vs::Scene& scene) {
  const auto number = [](double x) {
    if (x == inf) return std::string("∞");
    if (x == -inf) return std::string("−∞");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return std::string(buf);
  };
  std::string out = "| address | types | range | unit | access | value | description |\n";
  out += "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Node& n : space.nodes()) {
    std::string types;
    for (const auto& s : n.signatures) {
      if (!types.empty()) types += " or ";
      types += s.empty() ? std::string("(none)") : s;
    }
    if (n.signatures.empty()) types = "(read only)";
    std::string range;
    if (!n.ranges.empty()) {
      const auto& r0 = n.ranges.front();
      const bool uniform = std::all_of(n.ranges.begin(), n.ranges.end(), [&](const auto& r) { return r == r0; });
      const auto one = [&](const std::pair<double, double>& r) { return number(r.first) + " … " + number(r.second); };
      if (uniform)
        range = one(r0);
      else
        for (const auto& r : n.ranges) {
          if (!range.empty()) range += "; ";
          range += one(r);
        }
    }
    const char* access = n.access == Access::read ? "r" : (n.access == Access::write ? "w" : "rw");
    const Value v = space.read(n, scene);
    std::string value;
    for (double x : v.numbers) {
      if (!value.empty()) value += ' ';
      value += number(x);
    }
    if (!v.text.empty()) value = "`" + v.text + "`";
    out += "| `" + n.address + "` | " + types + " | " + range + " | " + n.unit + " | " + access + " | " + value +
           " | " + n.description + " |\n";
  }
  return out;
}

std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

void append_value(Writer& w, const Node& n, const Value& v) {
  std::size_t k = 0;
  for (char t : n.value_types) {
    if (t == 's') {
      w.s(v.text);
      continue;
    }
    const double x = k < v.numbers.size() ? v.numbers[k] : 0.0;
    ++k;
    if (t == 'i')
      w.i(static_cast<std::int32_t>(std::llround(x)));
    else if (t == 'T')
      w.t(x != 0);
    else
      w.f(static_cast<float>(x));
  }
}

}  // namespace versor::osc
