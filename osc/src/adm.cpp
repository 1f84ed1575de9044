// ADM-OSC (adm.hpp): the binding, the frames, the nodes, and the sender.
#include "versor/osc/adm.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <versor/audio/coords.hpp>
#include <versor/scene/kinematics.hpp>

#include "versor/osc/packet.hpp"

namespace versor::osc {
namespace {

namespace vs = ::versor::scene;
namespace va = ::versor::audio;

// The largest linear gain: the voice's gain_db range reaches 24 dB above the patch's level at most.
const double max_gain = std::pow(10.0, 24.0 / 20.0);

std::string where(const vs::Patch& p) {
  const auto& w = p.osc.at;
  return (w.file.empty() ? p.file.string() : w.file) + ":" + std::to_string(w.line) + ": [osc]";
}

AdmBindings parse(const vs::Patch& p) {
  AdmBindings b;
  bool bound = false;
  if (p.osc.given) {
    toml::table t;
    try {
      t = toml::parse(p.osc.toml);
    } catch (const toml::parse_error& e) {
      b.errors.push_back(where(p) + ": " + std::string(e.description()));
      return b;
    }
    if (const auto* r = t.get("adm_range")) {
      const auto v = r->value<double>();
      if (!v || !(*v > 0) || !std::isfinite(*v))
        b.errors.push_back(where(p) + " adm_range: a length in metres above 0 (ADM-OSC's 1)");
      else
        b.range = *v;
    }
    if (const auto* a = t.get("adm")) {
      bound = true;
      const auto* list = a->as_array();
      if (!list) b.errors.push_back(where(p) + " adm: a list of tables ([[osc.adm]] object = 1, entity = \"...\")");
      for (std::size_t k = 0; list && k < list->size(); ++k) {
        const auto* e = (*list)[k].as_table();
        const std::string at = where(p) + " adm[" + std::to_string(k) + "]";
        if (!e) {
          b.errors.push_back(at + ": a table (object = 1, entity = \"...\")");
          continue;
        }
        const auto object = (*e)["object"].value<std::int64_t>();
        const auto entity = (*e)["entity"].value<std::string>();
        for (auto&& [key, v] : *e)
          if (key.str() != "object" && key.str() != "entity")
            b.errors.push_back(at + ": unknown key " + std::string(key.str()) + " (object, entity)");
        if (!object || *object < 1 || *object > 9999) {
          b.errors.push_back(at + " object: an integer 1 … 9999 (ADM-OSC counts objects from 1)");
          continue;
        }
        if (!entity || entity->empty()) {
          b.errors.push_back(at + " entity: the name of an entity of the patch");
          continue;
        }
        const bool known = *entity == "listener"
                               ? false
                               : std::any_of(p.entities.begin(), p.entities.end(),
                                             [&](const vs::EntitySpec& s) { return s.name == *entity; });
        if (!known) {
          b.errors.push_back(at + " entity: no entity named " + *entity + " (the listener is no object)");
          continue;
        }
        if (std::any_of(b.objects.begin(), b.objects.end(), [&](const AdmObject& o) { return o.object == *object; })) {
          b.errors.push_back(at + " object: " + std::to_string(*object) + " is bound twice");
          continue;
        }
        b.objects.push_back({static_cast<int>(*object), *entity});
      }
    }
  }
  if (!bound) {
    // by default: the sounding entities, in the order of their first voice
    for (const auto& v : p.voices)
      if (v.entity != "listener" &&
          std::none_of(b.objects.begin(), b.objects.end(), [&](const AdmObject& o) { return o.entity == v.entity; }))
        b.objects.push_back({static_cast<int>(b.objects.size()) + 1, v.entity});
  }
  return b;
}

// The voices an entity carries, by their parameters `<voice>.<name>`.
std::vector<int> voice_params(const vs::Scene& s, const std::string& entity, const char* name) {
  std::vector<int> out;
  for (const auto& v : s.patch().voices)
    if (v.entity == entity)
      if (const auto i = s.params().find(v.name + "." + name)) out.push_back(*i);
  return out;
}

// ADM-OSC's cartesian to the audio's ADM frame (x front, y left, z up): (y, −x, z).
va::Vec osc_to_audio(double x, double y, double z) {
  return va::Vec(static_cast<float>(y), static_cast<float>(-x), static_cast<float>(z));
}

cga::Vec to_cga(const va::Vec& v) { return cga::Vec(v[0], v[1], v[2]); }

}  // namespace

const AdmBindings& adm_bindings(const vs::Patch& patch) {
  // parsed once per [osc] text and voice list (the render and OSC threads each keep their own)
  thread_local std::string text;
  thread_local const vs::Patch* last = nullptr;
  thread_local std::size_t voices = 0, entities = 0;
  thread_local AdmBindings cached;
  if (last != &patch || text != patch.osc.toml || voices != patch.voices.size() || entities != patch.entities.size()) {
    cached = parse(patch);
    last = &patch, text = patch.osc.toml, voices = patch.voices.size(), entities = patch.entities.size();
  }
  return cached;
}

// engine = R · adm_to_engine(y, −x, z)
cga::Vec adm_xyz_to_engine(double x, double y, double z, double range) {
  return range * to_cga(va::adm_to_engine(osc_to_audio(x, y, z)));
}

// engine = R d · adm_to_engine(cos e cos a, cos e sin a, sin e)
cga::Vec adm_aed_to_engine(double azimuth, double elevation, double distance, double range) {
  const va::Vec u = va::adm_direction(static_cast<float>(azimuth), static_cast<float>(elevation));
  return (range * distance) * to_cga(va::adm_to_engine(u));
}

std::array<double, 3> engine_to_adm_xyz(const cga::Vec& p, double range) {
  const va::Vec a =
      va::engine_to_adm(va::Vec(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])));
  return {-a[1] / range, a[0] / range, a[2] / range};
}

std::array<double, 3> engine_to_adm_aed(const cga::Vec& p, double range) {
  const va::Vec a =
      va::engine_to_adm(va::Vec(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])));
  const double d = std::sqrt(double(a[0]) * a[0] + double(a[1]) * a[1] + double(a[2]) * a[2]);
  if (!(d > 0)) return {0, 0, 0};
  return {va::azimuth_deg(a), va::elevation_deg(a), d / range};
}

void add_adm_nodes(const vs::Scene& scene, std::vector<Node>& nodes) {
  const AdmBindings& b = adm_bindings(scene.patch());
  struct Part {
    AdmPart part;
    const char* name;
    const char* types;
    std::vector<std::pair<double, double>> ranges;
    const char* unit;
    const char* what;
  };
  const std::vector<Part> parts{
      {AdmPart::xyz,
       "xyz",
       "fff",
       {{-1, 1}, {-1, 1}, {-1, 1}},
       "",
       "cartesian position: x right, y front, z up (1: [osc] adm_range)"},
      {AdmPart::aed,
       "aed",
       "fff",
       {{-180, 180}, {-90, 90}, {0, 1}},
       "",
       "polar position: azimuth (° left of ahead), elevation (°), distance (1: [osc] adm_range)"},
      {AdmPart::azim, "azim", "f", {{-180, 180}}, "°", "azimuth: 0 ahead, positive to the left"},
      {AdmPart::elev, "elev", "f", {{-90, 90}}, "°", "elevation: positive up"},
      {AdmPart::dist, "dist", "f", {{0, 1}}, "", "distance (1: [osc] adm_range)"},
      {AdmPart::x, "x", "f", {{-1, 1}}, "", "x: −1 left … 1 right"},
      {AdmPart::y, "y", "f", {{-1, 1}}, "", "y: −1 back … 1 front"},
      {AdmPart::z, "z", "f", {{-1, 1}}, "", "z: −1 bottom … 1 top"},
      {AdmPart::gain, "gain", "f", {{0, max_gain}}, "", "linear gain of its voices (1: the patch's level)"},
      {AdmPart::mute, "mute", "i", {{0, 1}}, "", "1 silences its voices, 0 gives them the patch's level"},
      {AdmPart::w, "w", "f", {{0, 1}}, "", "width: its voices' spread (0 a point … 1 everywhere)"},
  };
  for (const AdmObject& o : b.objects) {
    const auto e = scene.find_entity(o.entity);
    if (!e) continue;
    for (const Part& p : parts) {
      Node n;
      n.address = "/adm/obj/" + std::to_string(o.object) + "/" + p.name;
      n.action = Action::adm;
      n.signatures = {p.types};
      n.value_types = p.types;
      n.ranges = p.ranges;
      n.unit = p.unit;
      n.description = std::string(p.what) + " — " + o.entity + ", ADM-OSC object " + std::to_string(o.object);
      n.index = *e;
      n.part = static_cast<int>(p.part);
      nodes.push_back(std::move(n));
    }
  }
}

std::vector<double> adm_read(const Node& n, const vs::Scene& s) {
  if (n.index < 0 || n.index >= s.entity_count()) return {};
  const double range = adm_bindings(s.patch()).range;
  const cga::Vec p = s.entity(n.index).placement.position;
  const auto xyz = engine_to_adm_xyz(p, range);
  const auto aed = engine_to_adm_aed(p, range);
  const std::string& name = s.entity(n.index).name;
  switch (static_cast<AdmPart>(n.part)) {
    case AdmPart::xyz:
      return {xyz[0], xyz[1], xyz[2]};
    case AdmPart::aed:
      return {aed[0], aed[1], aed[2]};
    case AdmPart::azim:
      return {aed[0]};
    case AdmPart::elev:
      return {aed[1]};
    case AdmPart::dist:
      return {aed[2]};
    case AdmPart::x:
      return {xyz[0]};
    case AdmPart::y:
      return {xyz[1]};
    case AdmPart::z:
      return {xyz[2]};
    case AdmPart::gain: {
      const auto v = voice_params(s, name, "gain_db");
      if (v.empty()) return {1};
      const auto& q = s.params()[v[0]];
      return {q.value <= q.min ? 0.0 : std::pow(10.0, (q.value - q.declared) / 20)};
    }
    case AdmPart::mute: {
      const auto v = voice_params(s, name, "gain_db");
      return {!v.empty() && s.params()[v[0]].value <= s.params()[v[0]].min ? 1.0 : 0.0};
    }
    case AdmPart::w: {
      const auto v = voice_params(s, name, "spread");
      return {v.empty() ? 0.0 : s.params().get(v[0])};
    }
  }
  return {};
}

bool adm_apply(vs::Scene& s, const Command& c, std::string& why) {
  if (c.index < 0 || c.index >= s.entity_count()) return false;
  const double range = adm_bindings(s.patch()).range;
  const auto& st = s.entity(c.index);
  const auto& v = c.v;
  auto place = [&](const cga::Vec& p) { return s.set_pose(c.index, cga::Gen::trs(p) * st.placement.rotation); };
  const auto xyz = engine_to_adm_xyz(st.placement.position, range);
  const auto aed = engine_to_adm_aed(st.placement.position, range);
  const auto part = static_cast<AdmPart>(c.part);
  switch (part) {
    case AdmPart::xyz:
      return place(adm_xyz_to_engine(v[0], v[1], v[2], range));
    case AdmPart::aed:
      return place(adm_aed_to_engine(v[0], v[1], v[2], range));
    case AdmPart::azim:
      return place(adm_aed_to_engine(v[0], aed[1], aed[2], range));
    case AdmPart::elev:
      return place(adm_aed_to_engine(aed[0], v[0], aed[2], range));
    case AdmPart::dist:
      return place(adm_aed_to_engine(aed[0], aed[1], v[0], range));
    case AdmPart::x:
      return place(adm_xyz_to_engine(v[0], xyz[1], xyz[2], range));
    case AdmPart::y:
      return place(adm_xyz_to_engine(xyz[0], v[0], xyz[2], range));
    case AdmPart::z:
      return place(adm_xyz_to_engine(xyz[0], xyz[1], v[0], range));
    case AdmPart::gain:
    case AdmPart::mute: {
      const auto params = voice_params(s, st.name, "gain_db");
      if (params.empty()) {
        why = st.name + " carries no voice";
        return false;
      }
      for (int i : params) {
        const auto& q = s.params()[i];
        double db = q.declared;
        if (part == AdmPart::gain) db = v[0] > 0 ? q.declared + 20 * std::log10(v[0]) : q.min;
        if (part == AdmPart::mute && v[0] != 0) db = q.min;
        s.params().set(i, db);
      }
      return true;
    }
    case AdmPart::w: {
      const auto params = voice_params(s, st.name, "spread");
      if (params.empty()) {
        why = st.name + " carries no voice";
        return false;
      }
      for (int i : params) s.params().set(i, v[0]);
      return true;
    }
  }
  return false;
}

AdmSender::AdmSender(const std::string& target) {
  const auto colon = target.rfind(':');
  if (colon == std::string::npos || colon == 0)
    throw std::runtime_error("--adm-out: '" + target + "' is not HOST:PORT");
  const std::string host = target.substr(0, colon), port = target.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || !found)
    throw std::runtime_error("--adm-out: cannot resolve '" + target + "'");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  const bool ok = fd_ >= 0 && ::connect(fd_, found->ai_addr, found->ai_addrlen) == 0;
  freeaddrinfo(found);
  if (!ok) throw std::runtime_error("--adm-out: cannot send to '" + target + "': " + std::strerror(errno));
}

AdmSender::~AdmSender() {
  if (fd_ >= 0) ::close(fd_);
}

std::string AdmSender::packet(const vs::Scene& s) {
  const AdmBindings& b = adm_bindings(s.patch());
  std::vector<std::string> messages;
  for (const AdmObject& o : b.objects) {
    const auto e = s.find_entity(o.entity);
    if (!e) continue;
    const auto f = [&](vs::Feature k) { return s.feature(*e * vs::feature_count + static_cast<int>(k)); };
    const double a = f(vs::Feature::azimuth), el = f(vs::Feature::elevation);
    const double d = std::min(1.0, f(vs::Feature::distance) / b.range);
    // x = −d cos e sin a, y = d cos e cos a, z = d sin e (ITU-R BS.2127 §6.8), then into the cube
    const double r = std::numbers::pi / 180;
    const double x = -d * std::cos(el * r) * std::sin(a * r), y = d * std::cos(el * r) * std::cos(a * r),
                 z = d * std::sin(el * r);
    const std::string base = "/adm/obj/" + std::to_string(o.object);
    messages.push_back(
        Writer(base + "/aed").f(static_cast<float>(a)).f(static_cast<float>(el)).f(static_cast<float>(d)).bytes());
    messages.push_back(Writer(base + "/xyz")
                           .f(static_cast<float>(std::clamp(x, -1.0, 1.0)))
                           .f(static_cast<float>(std::clamp(y, -1.0, 1.0)))
                           .f(static_cast<float>(std::clamp(z, -1.0, 1.0)))
                           .bytes());
  }
  return messages.empty() ? std::string() : bundle(immediately, messages);
}

void AdmSender::send(const vs::Scene& s) {
  const std::string p = packet(s);
  if (p.empty()) return;
  // a renderer not listening (ICMP refused) is no error: it may start later
  if (::send(fd_, p.data(), p.size(), MSG_DONTWAIT | MSG_NOSIGNAL) >= 0) ++sent_;
}

}  // namespace versor::osc
