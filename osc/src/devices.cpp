// Device servers (devices.hpp): the navigation, the hub's listing, the io description, the client.
#include "versor/osc/devices.hpp"

#include <netdb.h>
#include <sys/socket.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <versor/scene/kinematics.hpp>

#include "versor/osc/packet.hpp"

namespace versor::osc {
namespace {

namespace vs = ::versor::scene;
using Clock = std::chrono::steady_clock;

NavigationSpec parse(const vs::Patch& p) {
  NavigationSpec n;
  if (!p.osc.given) return n;
  const std::string at =
      (p.osc.at.file.empty() ? p.file.string() : p.osc.at.file) + ":" + std::to_string(p.osc.at.line) + ": [osc] ";
  toml::table t;
  try {
    t = toml::parse(p.osc.toml);
  } catch (const toml::parse_error& e) {
    n.errors.push_back(at + std::string(e.description()));
    return n;
  }
  if (const auto* v = t.get("navigate")) {
    const auto name = v->value<std::string>();
    const bool known =
        name && (*name == "listener" || std::any_of(p.entities.begin(), p.entities.end(),
                                                    [&](const vs::EntitySpec& s) { return s.name == *name; }));
    if (known)
      n.entity = *name;
    else
      n.errors.push_back(at + "navigate: the name of an entity (or listener)" + (name ? ", not " + *name : ""));
  }
  const auto number = [&](const char* key, double& out, double lo, bool open) {
    if (const auto* v = t.get(key)) {
      const auto x = v->value<double>();
      if (!x || !std::isfinite(*x) || (open ? !(*x > lo) : !(*x >= lo)))
        n.errors.push_back(at + key + ": a number " + (open ? "above " : "at least ") + std::to_string(lo));
      else
        out = *x;
    }
  };
  number("nav_speed", n.speed, 0, true);
  number("nav_turn", n.turn, 0, true);
  number("nav_smooth", n.smooth, 0, false);
  return n;
}

std::string json_text(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\', out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";  // an unbounded side
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string access_name(Access a) { return a == Access::read ? "r" : a == Access::write ? "w" : "rw"; }

std::string joined_signatures(const Node& n) {
  std::string s;
  for (const auto& g : n.signatures) s += (s.empty() ? "" : " or ") + (g.empty() ? std::string("(none)") : g);
  return s.empty() ? "(read only)" : s;
}

}  // namespace

const NavigationSpec& navigation_spec(const vs::Patch& patch) {
  thread_local std::string text;
  thread_local const vs::Patch* last = nullptr;
  thread_local std::size_t entities = 0;
  thread_local NavigationSpec cached;
  if (last != &patch || text != patch.osc.toml || entities != patch.entities.size()) {
    cached = parse(patch);
    last = &patch, text = patch.osc.toml, entities = patch.entities.size();
  }
  return cached;
}

void add_device_nodes(const vs::Scene& scene, std::vector<Node>& nodes) {
  const NavigationSpec& spec = navigation_spec(scene.patch());
  const auto e = scene.find_entity(spec.entity);
  const auto add = [&](std::string address, Action a, std::vector<std::string> signatures, std::string value_types,
                       std::vector<std::pair<double, double>> ranges, std::string unit, std::string description,
                       int part) {
    Node n;
    n.access = value_types.empty() ? Access::write : Access::read_write;
    n.address = std::move(address);
    n.action = a;
    n.signatures = std::move(signatures);
    n.value_types = std::move(value_types);
    n.ranges = std::move(ranges);
    n.unit = std::move(unit);
    n.description = std::move(description);
    n.index = e ? *e : -1;
    n.part = part;
    nodes.push_back(std::move(n));
  };
  if (e) {
    const std::string who = " (" + spec.entity + ")";
    const char* moves[3] = {"right", "up", "forward"};
    for (int k = 0; k < 3; ++k) {
      add(
          std::string("/m") + "xyz" [k], Action::navigate, { "f" }, "f", {{-10, 10}}, "",
          std::string("navigation: move ") + moves[k] + " at this × [osc] nav_speed m/s" + who, k);
      add(
          std::string("/t") + "xyz" [k], Action::navigate, { "f" }, "f", {{-10, 10}}, "",
          std::string("navigation: spin about the ") + moves[k] + " axis at this × [osc] nav_turn rad/s" + who, 3 + k);
    }
    add("/home", Action::navigate, {""}, "", {}, "", "navigation: back to the start, at rest" + who,
        static_cast<int>(NavPart::home));
    add("/halt", Action::navigate, {""}, "", {}, "", "navigation: at rest where it is" + who,
        static_cast<int>(NavPart::halt));
  }
  add("/handshake", Action::handshake, {"si"}, "", {{1, 65535}}, "",
      "a controller app (name, port) registers: the address space, then the state stream, to that port", 0);
  add("/handshake/bye", Action::handshake_bye, {"", "si"}, "", {{1, 65535}}, "",
      "a controller app unregisters (from where it registered, or name and port)", 0);
}

std::vector<double> navigation_read(const Node& n, const vs::Scene& s) {
  if (n.index < 0 || n.index >= s.entity_count() || n.part > static_cast<int>(NavPart::tz)) return {};
  const NavigationSpec& spec = navigation_spec(s.patch());
  const auto& st = s.entity(n.index);
  const cga::Rot r = st.placement.rotation;
  if (n.part < 3) {
    const cga::Vec v = s.move_velocity(n.index).spin(~r);
    const double local[3] = {v[0], v[1], -v[2]};
    return {local[n.part] / spec.speed};
  }
  double speed = 0;
  if (const auto i = s.params().find(st.name + ".spin.speed")) speed = s.params().get(*i);
  const cga::Vec w = (speed * s.spin_axis(n.index)).spin(~r);
  const double local[3] = {w[0], w[1], -w[2]};
  return {local[n.part - 3] / spec.turn};
}

int Navigation::entity(const vs::Scene& s) const {
  const auto e = s.find_entity(navigation_spec(s.patch()).entity);
  return e ? *e : -1;
}

bool Navigation::apply(vs::Scene& s, const Command& c, std::string& why) {
  const int e = entity(s);
  if (e < 0) {
    why = "nothing to navigate";
    return false;
  }
  if (on_heard) on_heard();
  const auto part = static_cast<NavPart>(c.part);
  switch (part) {
    case NavPart::mx:
    case NavPart::my:
    case NavPart::mz:
      move_goal_[static_cast<std::size_t>(c.part)] = c.v[0];
      break;
    case NavPart::tx:
    case NavPart::ty:
    case NavPart::tz:
      turn_goal_[static_cast<std::size_t>(c.part - 3)] = c.v[0];
      break;
    case NavPart::home:
    case NavPart::halt:
      move_ = turn_ = move_goal_ = turn_goal_ = {};
      s.set_move(e, cga::Vec(0, 0, 0));
      s.set_spin(e, s.spin_axis(e), 0);
      active_ = false;
      if (part == NavPart::home && homed_) return s.set_pose(e, home_);
      return true;
  }
  active_ = true;
  return true;
}

void Navigation::frame(vs::Scene& s) {
  const int e = entity(s);
  if (e < 0) return;
  if (!homed_) {
    const auto& p = s.entity(e).placement;
    home_ = cga::Gen::trs(p.position) * p.rotation;
    homed_ = true;
  }
  if (!active_) return;
  const NavigationSpec& spec = navigation_spec(s.patch());
  // v ← v + (v* − v)(1 − e^(−dt/τ))
  const double k = spec.smooth > 0 ? 1 - std::exp(-1 / (s.fps() * spec.smooth)) : 1;
  bool moving = false;
  for (std::size_t i = 0; i < 3; ++i) {
    move_[i] += (move_goal_[i] - move_[i]) * k;
    turn_[i] += (turn_goal_[i] - turn_[i]) * k;
    for (double* x : {&move_[i], &turn_[i]})
      if (std::abs(*x) < 1e-9) *x = 0;
    moving = moving || move_[i] != 0 || turn_[i] != 0 || move_goal_[i] != 0 || turn_goal_[i] != 0;
  }
  // its own axes (right, up, forward = −z) into the world's
  const cga::Rot r = s.entity(e).placement.rotation;
  const cga::Vec v = (spec.speed * cga::Vec(move_[0], move_[1], -move_[2])).spin(r);
  const cga::Vec w = (spec.turn * cga::Vec(turn_[0], turn_[1], -turn_[2])).spin(r);
  s.set_move(e, v);
  const double n = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  s.set_spin(e, n > 0 ? w : s.spin_axis(e), n);
  active_ = moving;
}

// /node <address> <types> <access> <unit> <n> [lo hi]×n [value...]: the value typed by its node's value
// types (f, i, T/F, s), read from the Scene (none for a write-only node).
std::vector<std::string> hub_listing(const AddressSpace& space, std::string_view server_name, const vs::Scene* scene) {
  std::vector<std::string> messages;
  messages.push_back(
      Writer("/handshake.reply").s(server_name).i(static_cast<std::int32_t>(space.version())).i(space.size()).bytes());
  for (const Node& n : space.nodes()) {
    Writer w("/node");
    w.s(n.address).s(joined_signatures(n)).s(access_name(n.access)).s(n.unit);
    w.i(static_cast<std::int32_t>(n.ranges.size()));
    for (const auto& [lo, hi] : n.ranges) w.f(static_cast<float>(lo)).f(static_cast<float>(hi));
    if (scene && !n.value_types.empty()) append_value(w, n, space.read(n, *scene));
    messages.push_back(w.bytes());
  }
  std::vector<std::string> out, part;
  std::size_t bytes = 16;
  for (auto& m : messages) {
    if (bytes + m.size() + 4 > 8192 && !part.empty()) {
      out.push_back(bundle(immediately, part));
      part.clear(), bytes = 16;
    }
    bytes += m.size() + 4;
    part.push_back(std::move(m));
  }
  if (!part.empty()) out.push_back(bundle(immediately, part));
  return out;
}

std::string device_config(const AddressSpace& space, const vs::Scene& scene, std::string_view name, int port) {
  std::string j = "{\n  \"name\": " + json_text(name) + ",\n  \"port\": " + std::to_string(port) +
                  ",\n  \"protocol\": \"osc\",\n  \"sources\": [\n";
  // what it sends: the state stream (after /notify 1 or /handshake)
  std::vector<std::pair<std::string, std::string>> sources;
  for (int e = 0; e < scene.entity_count(); ++e)
    sources.emplace_back("/scene/" + scene.entity(e).name + "/pose", "ffffffff");
  sources.emplace_back("/meters", "f...");
  for (std::size_t k = 0; k < sources.size(); ++k)
    j += "    {\"name\": " + json_text(sources[k].first) + ", \"type\": " + json_text(sources[k].second) + "}" +
         (k + 1 < sources.size() ? "," : "") + "\n";
  j += "  ],\n  \"sinks\": [\n";
  bool first = true;
  for (const Node& n : space.nodes()) {
    if (n.signatures.empty()) continue;  // read only
    j += std::string(first ? "" : ",\n") + "    {\"name\": " + json_text(n.address) + ", \"types\": [";
    first = false;
    for (std::size_t k = 0; k < n.signatures.size(); ++k) j += (k ? ", " : "") + json_text(n.signatures[k]);
    j += "], \"ranges\": [";
    for (std::size_t k = 0; k < n.ranges.size(); ++k)
      j += std::string(k ? ", " : "") + "[" + json_number(n.ranges[k].first) + ", " + json_number(n.ranges[k].second) +
           "]";
    j += "], \"unit\": " + json_text(n.unit) + "}";
  }
  // a joystick navigates (axes as a gamepad reports them: 0 and 1 the left stick, 2 and 3 the right)
  j += "\n  ],\n  \"mappings\": [\n";
  const char* defaults[][4] = {{"joystick", "axis/0", "/mx", "1"},     {"joystick", "axis/1", "/mz", "-1"},
                               {"joystick", "axis/2", "/ty", "-1"},    {"joystick", "axis/3", "/tx", "-1"},
                               {"joystick", "button/0", "/home", "1"}, {"joystick", "button/1", "/halt", "1"}};
  for (std::size_t k = 0; k < std::size(defaults); ++k)
    j += std::string("    {\"device\": ") + json_text(defaults[k][0]) + ", \"control\": " + json_text(defaults[k][1]) +
         ", \"sink\": " + json_text(defaults[k][2]) + ", \"scale\": " + defaults[k][3] + "}" +
         (k + 1 < std::size(defaults) ? "," : "") + "\n";
  j += "  ]\n}\n";
  return j;
}

DeviceClient::DeviceClient(DeviceClientOptions options) : options_(std::move(options)) {
  std::string host = options_.server, port = "12000";
  if (const auto colon = host.rfind(':'); colon != std::string::npos) port = host.substr(colon + 1), host.resize(colon);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (host.empty() || getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || !found)
    throw std::runtime_error("--device-server: cannot resolve '" + options_.server + "' (HOST or HOST:PORT)");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  const bool ok = fd_ >= 0 && ::connect(fd_, found->ai_addr, found->ai_addrlen) == 0;
  freeaddrinfo(found);
  if (!ok) throw std::runtime_error("--device-server: cannot send to '" + options_.server + "'");
}

DeviceClient::~DeviceClient() {
  stop();
  if (fd_ >= 0) ::close(fd_);
}

void DeviceClient::send(const std::string& bytes) {
  // a device server not there yet refuses (ICMP): no error, the next handshake tries again
  [[maybe_unused]] const auto n = ::send(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
}

void DeviceClient::heard() noexcept {
  heard_.store(Clock::now().time_since_epoch().count(), std::memory_order_relaxed);
}

void DeviceClient::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] {
    const std::string hello = Writer("/handshake").s(options_.name).i(options_.in_port).bytes();
    auto last = Clock::time_point{};
    while (running_.load()) {
      const auto now = Clock::now();
      const std::int64_t h = heard_.load(std::memory_order_relaxed);
      const bool silent = h < 0 || now - Clock::time_point(Clock::duration(h)) > options_.silence;
      if (silent && now - last >= options_.period) {
        send(hello);
        handshakes_.fetch_add(1);
        last = now;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
}

void DeviceClient::stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
  send(Writer("/handshake/bye").s(options_.name).i(options_.in_port).bytes());
}

}  // namespace versor::osc
