// Scene::build: a Patch resolved into a Scene — names, references, expressions and their types — with
// every problem reported at its place in the patch, and nothing returned unless all is valid.
// GCC 12 reports a false -Wrestrict inside std::string concatenation at -O3 (GCC bug 105651).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <versor/runtime/error.hpp>
#include <versor/runtime/evaluator.hpp>
#include <versor/runtime/registry.hpp>

#include "scene_impl.hpp"
#include "scene_step.hpp"

namespace versor::scene {
namespace {

using cga::Vec;
namespace Gen = ::versor::geo::Gen;

// A place inside an expression: the expression's place moved by `offset` characters (one-line strings).
// (offset counts bytes; columns count code points, as the loader's: UTF-8 continuation bytes are skipped)
Where inside(const Expr& e, std::size_t offset) {
  Where w = e.at;
  if (w.column > 0)
    for (std::size_t i = 0; i < offset && i < e.text.size(); ++i)
      if ((static_cast<unsigned char>(e.text[i]) & 0xC0) != 0x80) ++w.column;
  return w;
}

std::string named(std::string_view s) { return "'" + std::string(s) + "'"; }

// True for the run-time failures of values (not of types): no finite result, not invertible, ...
bool numeric_failure(std::string_view why) {
  for (const std::string_view k : {"not finite", "no finite result", "not invertible", "non-invertible", "division by",
                                   "log of a non-versor", "negative number"})
    if (why.find(k) != std::string_view::npos) return true;
  return false;
}

// "a Pnt", or "the blades {e12}" for a value of no named type.
std::string kind_of(const rt::Value& v) {
  const std::string t = rt::type_name_of(v);
  return v.named() ? "a " + t : "the blades " + t;
}

// The nearest of `names` to `name`, as " (did you mean 'x'?)", or "".
std::string suggestion(std::string_view name, const std::vector<std::string_view>& names) {
  const std::string_view near = rt::nearest_name(name, names.data(), names.size());
  return near.empty() ? std::string() : " (did you mean '" + std::string(near) + "'?)";
}

class Builder {
 public:
  explicit Builder(const Patch& patch) : patch_(patch), impl_(std::make_unique<Scene::Impl>()) {
    impl_->patch = patch;
    add_scene_functions(*impl_);  // the patch's numbers may call them too (random(k), ...)
    constants_.emplace(rt::AlgebraId::cga, impl_->functions);
  }

  std::unique_ptr<Scene::Impl> build(std::vector<Diagnostic>& errors);

 private:
  void fail(const Where& at, std::string message) { errors_.push_back({at, std::move(message)}); }

  // Numbers: a literal, or a constant expression of the language evaluated now.
  double number(const Number& n, const char* what);
  Vec triple(const Triple& t, const char* what);
  std::optional<rt::Value> constant_value(const Expr& e, const char* what);

  void add_entity(const EntitySpec& spec, bool listener);
  void add_generators(Entity& e, const EntitySpec& spec);
  void add_payload(Entity& e, const EntitySpec& spec);
  void resolve_references();
  void order_entities();
  void declare_names();
  void compile_expressions();
  void add_voices();
  void add_mappings();
  void check_midi();
  void check_types();

  int param(Param p) { return impl_->params.add(std::move(p)); }
  std::optional<int> entity_index(const std::string& name, const Where& at, const std::string& role);

  const Patch& patch_;
  std::unique_ptr<Scene::Impl> impl_;
  std::vector<Diagnostic> errors_;
  std::vector<const EntitySpec*> specs_;  // per entity
  std::optional<rt::Session> constants_;  // evaluates the patch's numbers, with the Scene's functions
};

std::optional<rt::Value> Builder::constant_value(const Expr& e, const char* what) {
  rt::Result<rt::Value> v = constants_->run(e.text);
  if (!v) {
    fail(inside(e, v.error().where ? v.error().where->offset : 0), std::string(what) + ": " + v.error().message);
    return std::nullopt;
  }
  return *v;
}

double Builder::number(const Number& n, const char* what) {
  if (n.expr.empty()) return n.value;
  const auto v = constant_value(n.expr, what);
  if (!v) return n.value;
  if (!v->is_scalar()) {
    fail(n.expr.at, std::string(what) + " must be a number; " + named(n.expr.text) + " gives " + kind_of(*v));
    return n.value;
  }
  return v->get(0);
}

Vec Builder::triple(const Triple& t, const char* what) {
  return Vec(number(t[0], what), number(t[1], what), number(t[2], what));
}

std::optional<int> Builder::entity_index(const std::string& name, const Where& at, const std::string& role) {
  for (std::size_t i = 0; i < impl_->entities.size(); ++i)
    if (impl_->entities[i].state.name == name) return static_cast<int>(i);
  std::vector<std::string_view> names;
  for (const auto& e : impl_->entities) names.push_back(e.state.name);
  fail(at, role + ": unknown entity " + named(name) + suggestion(name, names));
  return std::nullopt;
}

void Builder::add_generators(Entity& e, const EntitySpec& spec) {
  const std::string& n = spec.name;
  const GeneratorsSpec& g = spec.generators;
  // twist: structured, or a dual line read back as its screw
  Screw screw;
  if (!g.twist.line.empty()) {
    if (const auto v = constant_value(g.twist.line, "twist")) {
      if (v->set != ga::cga_sets::Dll && (v->set & ~ga::cga_sets::Dll) != 0)
        fail(g.twist.line.at, "twist must be a dual line (Dll); " + named(g.twist.line.text) + " gives " + kind_of(*v));
      else
        screw = screw_of(v->to<ga::cga_sets::Dll>());
    }
  } else {
    screw.axis = ga::unit(triple(g.twist.axis, "twist axis"));
    screw.through = triple(g.twist.through, "twist through");
    screw.speed = number(g.twist.speed, "twist speed");
    screw.pitch = number(g.twist.pitch, "twist pitch");
  }
  e.twist.axis = screw.axis;
  e.twist.through = screw.through;
  e.twist.speed =
      param({n + ".twist.speed", screw.speed, -100, 100, "rad/s", "the twist's rotation rate about its line"});
  e.twist.pitch =
      param({n + ".twist.pitch", screw.pitch, -100, 100, "m/rad", "the twist's advance along its line per radian"});
  e.twist.damping = param({n + ".twist.damping", number(g.twist_damping, "damping"), 0, 1, "",
                           "the fraction of the twist rate left after a second"});
  // spin
  Vec spin_axis(0, 1, 0);
  double spin_speed = 0;
  if (!g.spin.generator.empty()) {
    if (const auto v = constant_value(g.spin.generator, "spin")) {
      if ((v->set & ~ga::cga_sets::Biv) != 0) {
        fail(g.spin.generator.at,
             "spin must be a bivector (Biv); " + named(g.spin.generator.text) + " gives " + kind_of(*v));
      } else {
        const cga::Biv b = v->to<ga::cga_sets::Biv>();
        const Vec a = Gen::axis_of(b);
        spin_speed = 2 * ga::norm(a);
        if (spin_speed > 0) spin_axis = (-2.0 / spin_speed) * a;
      }
    }
  } else {
    spin_axis = ga::unit(triple(g.spin.axis, "spin axis"));
    spin_speed = number(g.spin.speed, "spin speed");
  }
  e.spin.direction = spin_axis;
  e.spin.amount =
      param({n + ".spin.speed", spin_speed, -100, 100, "rad/s", "the spin about the entity's own position"});
  e.spin.damping = param({n + ".spin.damping", number(g.spin_damping, "damping"), 0, 1, "",
                          "the fraction of the spin left after a second"});
  // move, boost: a direction and its length
  const Vec v = triple(g.move, "move");
  const double speed = ga::norm(v);
  e.move.direction = speed > 0 ? (1.0 / speed) * v : Vec(1, 0, 0);
  e.move.amount = param({n + ".move.speed", speed, 0, 1000, "m/s", "the speed of the move"});
  e.move.damping = param({n + ".move.damping", number(g.move_damping, "damping"), 0, 1, "",
                          "the fraction of the move left after a second"});
  const Vec t = triple(g.boost, "boost");
  const double amount = ga::norm(t);
  e.boost.direction = amount > 0 ? (1.0 / amount) * t : Vec(1, 0, 0);
  e.boost.amount = param({n + ".boost.amount", amount, -100, 100, "1/(m s)",
                          "the boost rate no∧t along its direction, per second (negative: the other way)"});
  e.boost.damping = param({n + ".boost.damping", number(g.boost_damping, "damping"), 0, 1, "",
                           "the fraction of the boost left after a second"});
  e.scale = param({n + ".scale.factor", number(g.scale, "scale"), 1e-3, 1e3, "1/s", "the scale factor per second"});
  e.scale_damping = param({n + ".scale.damping", number(g.scale_damping, "damping"), 0, 1, "",
                           "the fraction of the scaling left after a second"});
  // keyframes
  for (const KeyframeSpec& k : g.keyframes) {
    const double time = number(k.time, "keyframe time");
    if (!e.keyframes.times.empty() && !(time > e.keyframes.times.back()))
      fail(k.at, "keyframe times must increase (" + std::to_string(time) + " after " +
                     std::to_string(e.keyframes.times.back()) + ")");
    cga::Dll l{};
    if (const auto v = constant_value(k.twist, "keyframe twist")) {
      if ((v->set & ~ga::cga_sets::Dll) != 0)
        fail(k.twist.at,
             "a keyframe twist must be a dual line (Dll); " + named(k.twist.text) + " gives " + kind_of(*v));
      else
        l = v->to<ga::cga_sets::Dll>();
    }
    e.keyframes.times.push_back(time);
    e.keyframes.twists.push_back(l);
  }
  e.keyframes.interpolation = g.interpolation;
  e.keyframes.loop = g.loop;
}

void Builder::add_payload(Entity& e, const EntitySpec& spec) {
  const std::string& n = spec.name;
  switch (spec.kind) {
    case EntityKind::fluid:
    case EntityKind::hyper_fluid: {
      const float h = static_cast<float>(number(spec.spacing, "spacing"));
      const Vec o = triple(spec.origin, "origin");
      const cgaf::Vec origin(static_cast<float>(o[0]), static_cast<float>(o[1]), static_cast<float>(o[2]));
      const auto [nx, ny, nz] = spec.cells;
      const float nu = static_cast<float>(number(spec.viscosity, "viscosity"));
      if (spec.kind == EntityKind::fluid) {
        e.field.fluid = std::make_unique<sim::Fluid<cgaf::Vec>>(nx, ny, nz, h, origin);
        e.field.fluid->viscosity = nu;
      } else {
        e.field.hyper = std::make_unique<sim::HyperFluid<float>>(nx, ny, nz, h, origin);
        e.field.hyper->viscosity = nu;
      }
      for (const ForceSpec& f : spec.forces) {
        Force force;
        force.position = triple(f.position, "force position");
        force.vector = triple(f.vector, "force vector");
        force.radius = number(f.radius, "force radius");
        e.field.forces.push_back(force);
      }
      e.field.gain = param({n + ".force.gain", 1, 0, 100, "", "the gain of the field's forces"});
      break;
    }
    case EntityKind::sound_field: {
      FieldState f;
      f.name = n;
      f.entity = static_cast<int>(impl_->entities.size());  // this entity, added after its payload
      f.file = spec.file_path;
      f.input = spec.input;
      f.weight = spec.weight;
      f.repeat = spec.repeat;
      f.moves_voices = spec.moves_voices;
      const Vec t = triple(spec.toward, "toward");
      const double len = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
      if (len > 0) f.toward = (1.0 / len) * t;
      impl_->fields.push_back(f);
      impl_->field_controls.push_back(
          {param({n + ".gain_db", number(spec.gain_db, "gain_db"), -120, 24, "dB", "the sound field's level"}),
           param({n + ".rapidity", number(spec.rapidity, "rapidity"), -10, 10, "",
                  "φ of the field's boost towards its direction"})});
      break;
    }
    case EntityKind::chain: {
      const int joints = spec.joints;
      e.chain.chain = std::make_unique<sim::Chain<double>>(static_cast<std::size_t>(joints));
      for (int i = 0; i < joints; ++i) {
        const Triple& link =
            spec.links.empty() ? Triple{} : spec.links[std::min<std::size_t>(i, spec.links.size() - 1)];
        Vec l = spec.links.empty() ? Vec(1, 0, 0) : triple(link, "link");
        e.chain.chain->link(static_cast<std::size_t>(i)).pos(l);
        if (!spec.limits.empty())
          e.chain.chain->limit(static_cast<std::size_t>(i)) =
              number(spec.limits[std::min<std::size_t>(i, spec.limits.size() - 1)], "limit");
      }
      e.chain.joints.assign(static_cast<std::size_t>(joints + 1), Vec(0, 0, 0));
      break;
    }
    case EntityKind::mesh: {
      e.mesh.shape = spec.shape;
      e.mesh.rows = spec.resolution[0];
      e.mesh.columns = spec.resolution[1];
      const double r = number(spec.radius, "radius"), minor = number(spec.minor_radius, "minor_radius");
      e.mesh.rest = mesh_vertices(spec.shape, e.mesh.rows, e.mesh.columns, r, minor);
      e.mesh.vertices = e.mesh.rest;
      break;
    }
    default:
      break;
  }
}

void Builder::add_entity(const EntitySpec& spec, bool listener) {
  Entity e;
  e.state.name = listener ? "listener" : spec.name;
  e.state.kind = spec.kind;
  const std::string& n = e.state.name;
  const Vec p = triple(spec.position, "position");
  const Vec axis = triple(spec.axis, "axis");
  const double angle = number(spec.angle, "angle");
  const cga::Rot r = ga::norm(axis) > 0 ? Gen::rot(ga::unit(axis), angle) : cga::Rot(1, 0, 0, 0);
  e.rest = Even(Gen::trs(p) * r);
  e.local = e.rest;
  e.state.size = number(spec.size, "size");
  EntitySpec named = spec;
  named.name = n;
  add_generators(e, named);
  add_payload(e, named);
  // picture
  e.color = param({n + ".color.r", number(spec.color[0], "color"), 0, 1, "", "red"});
  param({n + ".color.g", number(spec.color[1], "color"), 0, 1, "", "green"});
  param({n + ".color.b", number(spec.color[2], "color"), 0, 1, "", "blue"});
  e.alpha = param({n + ".alpha", number(spec.alpha, "alpha"), 0, 1, "", "opacity"});
  e.line_width = param({n + ".line_width", number(spec.line_width, "line_width"), 0, 64, "px", "line width"});
  e.visible = param({n + ".visible", spec.visible ? 1.0 : 0.0, 0, 1, "", "drawn or not", true});
  impl_->entities.push_back(std::move(e));
  specs_.push_back(&spec);
}

void Builder::resolve_references() {
  auto& es = impl_->entities;
  for (std::size_t i = 0; i < es.size(); ++i) {
    const EntitySpec& s = *specs_[i];
    Entity& e = es[i];
    if (!s.parent.empty()) {
      if (const auto p = entity_index(s.parent, s.parent_at, "parent")) {
        if (*p == static_cast<int>(i))
          fail(s.parent_at, "an entity cannot be its own parent");
        else
          e.parent = *p;
      }
    }
    if (!s.carrier.empty()) {
      if (const auto c = entity_index(s.carrier, s.carrier_at, "carrier")) {
        const EntityKind k = es[static_cast<std::size_t>(*c)].state.kind;
        if (k != EntityKind::fluid && k != EntityKind::hyper_fluid)
          fail(s.carrier_at, "carrier: " + named(s.carrier) + " is not a fluid or hyper_fluid");
        else if (e.parent >= 0)
          fail(s.carrier_at, "an entity carried by a field cannot also have a parent");
        else
          e.carrier = *c;
      }
    }
    if (!s.field.empty() && s.kind == EntityKind::mesh) {
      if (const auto f = entity_index(s.field, s.field_at, "field")) {
        const EntityKind k = es[static_cast<std::size_t>(*f)].state.kind;
        if (k != EntityKind::fluid && k != EntityKind::hyper_fluid)
          fail(s.field_at, "field: " + named(s.field) + " is not a fluid or hyper_fluid");
        else
          e.mesh.field = *f;
      }
    }
  }
}

void Builder::declare_names() {
  auto& ex = impl_->expressions;
  impl_->name_t = ex.declare("t");
  for (std::size_t i = 0; i < impl_->entities.size(); ++i) {
    Entity& e = impl_->entities[i];
    const std::string& n = e.state.name;
    e.name_value = ex.declare(n);
    e.name_position = ex.declare(n + ".position");
    e.name_velocity = ex.declare(n + ".velocity");
    e.name_motor = ex.declare(n + ".motor");
    e.name_features = ex.declare(n + "." + std::string(feature_name(Feature::x)));
    for (int f = 1; f < feature_count; ++f) ex.declare(n + "." + std::string(feature_name(static_cast<Feature>(f))));
    for (int f = 0; f < feature_count; ++f) {
      impl_->feature_names.push_back(n + "." + std::string(feature_name(static_cast<Feature>(f))));
    }
  }
  impl_->features.assign(impl_->feature_names.size(), 0.0);
}

void Builder::compile_expressions() {
  auto& ex = impl_->expressions;
  const auto compile = [&](const Expr& e, const char* what) -> int {
    detail::ExpressionError err;
    const auto id = ex.compile(e.text, err);
    if (!id) {
      fail(inside(e, err.offset), std::string(what) + ": " + err.message);
      return -1;
    }
    return *id;
  };
  for (std::size_t i = 0; i < impl_->entities.size(); ++i) {
    Entity& e = impl_->entities[i];
    const EntitySpec& s = *specs_[i];
    if (s.kind == EntityKind::element) {
      if (s.element.empty())
        fail(s.at, "element " + named(e.state.name) + " has no 'element' expression");
      else
        e.element = compile(s.element, "element");
      if (e.element >= 0) e.element_dynamic = !ex.reads(e.element).empty();
    }
    if (s.kind == EntityKind::chain && !s.target.empty()) e.chain.target = compile(s.target, "target");
    for (std::size_t k = 0; k < s.forces.size() && k < e.field.forces.size(); ++k)
      if (!s.forces[k].vector_expr.empty()) e.field.forces[k].expression = compile(s.forces[k].vector_expr, "force");
  }
}

// Dependencies: a parent, a carrier, a mesh's field, and every entity an element or chain target reads,
// come first. A cycle is an error.
void Builder::order_entities() {
  auto& es = impl_->entities;
  const std::size_t n = es.size();
  std::vector<std::vector<int>> after(n);  // after[i]: what i needs first
  for (std::size_t i = 0; i < n; ++i) {
    const Entity& e = es[i];
    if (e.parent >= 0) after[i].push_back(e.parent);
    if (e.carrier >= 0) after[i].push_back(e.carrier);
    if (e.mesh.field >= 0) after[i].push_back(e.mesh.field);
    for (const int expression : {e.element, e.chain.target})
      if (expression >= 0)
        for (const int name : impl_->expressions.reads(expression))
          for (std::size_t j = 0; j < n; ++j)
            if (j != i && name >= es[j].name_value && name < es[j].name_features + feature_count)
              after[i].push_back(static_cast<int>(j));
  }
  std::vector<int> state(n, 0);  // 0 new, 1 on the path, 2 done
  std::vector<int> path;
  bool cyclic = false;
  const auto visit = [&](auto&& self, int i) -> void {
    if (state[static_cast<std::size_t>(i)] == 2 || cyclic) return;
    if (state[static_cast<std::size_t>(i)] == 1) {
      cyclic = true;
      std::string chain;
      for (const int p : path) chain += es[static_cast<std::size_t>(p)].state.name + " → ";
      fail(specs_[static_cast<std::size_t>(i)]->at,
           "entities depend on each other in a cycle: " + chain + es[static_cast<std::size_t>(i)].state.name);
      return;
    }
    state[static_cast<std::size_t>(i)] = 1;
    path.push_back(i);
    for (const int j : after[static_cast<std::size_t>(i)]) self(self, j);
    path.pop_back();
    state[static_cast<std::size_t>(i)] = 2;
    impl_->order.push_back(i);
  };
  for (std::size_t i = 0; i < n; ++i) visit(visit, static_cast<int>(i));
}

void Builder::add_voices() {
  for (const VoiceSpec& v : patch_.voices) {
    VoiceState s;
    VoiceControls c;
    s.name = v.name;
    if (const auto e = entity_index(v.entity, v.entity_at, "voice " + named(v.name))) {
      s.entity = *e;
      const Entity& ent = impl_->entities[static_cast<std::size_t>(*e)];
      if (v.joint >= 0) {
        if (ent.state.kind != EntityKind::chain)
          fail(v.at, "voice " + named(v.name) + ": 'joint' needs a chain; " + named(v.entity) + " is not one");
        else if (v.joint > static_cast<int>(ent.chain.chain->size()))
          fail(v.at, "voice " + named(v.name) + ": joint " + std::to_string(v.joint) + " of a chain of " +
                         std::to_string(ent.chain.chain->size()) + " joints (0 … " +
                         std::to_string(ent.chain.chain->size()) + ", the last is the end)");
      }
    }
    s.joint = v.joint;
    s.waveform = v.waveform;
    s.seed = v.seed;
    s.air_absorption = v.air_absorption;
    s.attack = static_cast<float>(number(v.attack, "attack"));
    s.decay = static_cast<float>(number(v.decay, "decay"));
    s.sustain = static_cast<float>(number(v.sustain, "sustain"));
    s.release = static_cast<float>(number(v.release, "release"));
    const std::string& n = v.name;
    c.frequency =
        param({n + ".frequency", number(v.frequency, "frequency"), 1, 20000, "Hz", "the oscillator's frequency"});
    c.gain_db = param({n + ".gain_db", number(v.gain_db, "gain_db"), -120, 24, "dB", "the voice's level"});
    c.fm_ratio = param({n + ".fm_ratio", number(v.fm_ratio, "fm_ratio"), 0, 64, "", "FM: modulator / carrier"});
    c.fm_index = param({n + ".fm_index", number(v.fm_index, "fm_index"), 0, 64, "rad", "FM: phase deviation"});
    c.glide = param({n + ".glide", number(v.glide, "glide"), 0, 10, "s", "the time a frequency change takes"});
    c.spread = param({n + ".spread", number(v.spread, "spread"), 0, 1, "", "0 a point source … 1 everywhere"});
    c.directivity = param({n + ".directivity", number(v.directivity, "directivity"), 0, 1, "",
                           "0 omni, 0.5 cardioid, 1 figure-of-eight"});
    impl_->voices.push_back(s);
    impl_->voice_controls.push_back(c);
  }
}

void Builder::add_mappings() {
  auto& ex = impl_->expressions;
  const auto names = impl_->params.names();
  for (std::size_t k = 0; k < patch_.mappings.size(); ++k) {
    const MappingSpec& s = patch_.mappings[k];
    Mapping m;
    detail::ExpressionError err;
    if (s.from.empty()) {
      fail(s.at, "a mapping needs 'from' (a feature or an expression)");
    } else if (const auto id = ex.compile(s.from.text, err)) {
      m.expression = *id;
      const int alias = ex.alias_of(*id);
      for (std::size_t e = 0; alias >= 0 && e < impl_->entities.size(); ++e) {
        const Entity& ent = impl_->entities[e];
        if (alias >= ent.name_features && alias < ent.name_features + feature_count)
          m.direct = static_cast<int>(e) * feature_count + (alias - ent.name_features);
      }
    } else {
      fail(inside(s.from, err.offset), "mapping 'from': " + err.message);
    }
    if (const auto t = impl_->params.find(s.to))
      m.target = *t;
    else
      fail(s.to_at, "mapping 'to': unknown parameter " + named(s.to) + suggestion(s.to, names));
    m.transfer.in = {number(s.in[0], "in"), number(s.in[1], "in")};
    m.transfer.out = {number(s.out[0], "out"), number(s.out[1], "out")};
    m.transfer.curve = s.curve;
    m.transfer.exponent = number(s.exponent, "exponent");
    m.transfer.clamp = s.clamp;
    if (s.curve == Curve::exponential && !(m.transfer.out[0] * m.transfer.out[1] > 0))
      fail(s.at, "an exponential curve needs an output range of one sign without 0; out = [" +
                     std::to_string(m.transfer.out[0]) + ", " + std::to_string(m.transfer.out[1]) + "]");
    m.smoothing.set_tau(number(s.smooth, "smooth"));
    impl_->mappings.push_back(std::move(m));
  }
}

// Every expression is evaluated once on the initial state: its type must fit its use.
void Builder::check_types() {
  Scene::Impl& s = *impl_;
  settle(s);
  auto& ex = s.expressions;
  rt::Value v;
  std::string why;
  const auto check = [&](int id, const Expr& e, const char* what, auto&& fits, const char* expected) {
    if (id < 0) return;
    if (!ex.evaluate(id, v, why)) {
      // a value without a finite result now (two rounds that do not meet yet) is the run's to count;
      // any other failure (a function given types it does not take) is the patch's error
      if (!numeric_failure(why)) fail(e.at, std::string(what) + ": " + why);
      return;
    }
    if (!fits(v))
      fail(e.at, std::string(what) + " must be " + expected + "; " + named(e.text) + " gives " + kind_of(v));
  };
  const auto scalar = [](const rt::Value& x) { return x.is_scalar(); };
  const auto point = [](const rt::Value& x) {
    return x.algebra == rt::AlgebraId::cga && ((x.set & ~ga::cga_sets::Pnt) == 0 || (x.set & ~ga::cga_sets::Vec) == 0);
  };
  const auto vector = [](const rt::Value& x) { return (x.set & ~ga::cga_sets::Vec) == 0; };
  const auto cga_value = [](const rt::Value& x) { return x.algebra == rt::AlgebraId::cga; };
  for (std::size_t k = 0; k < s.mappings.size(); ++k)
    check(s.mappings[k].expression, s.patch.mappings[k].from, "mapping 'from'", scalar, "a number");
  for (std::size_t i = 0; i < s.entities.size(); ++i) {
    const Entity& e = s.entities[i];
    const EntitySpec& sp = *specs_[i];
    check(e.element, sp.element, "element", cga_value, "a value of CGA");
    check(e.chain.target, sp.target, "target", point, "a point or a vector");
    for (std::size_t k = 0; k < e.field.forces.size(); ++k)
      check(e.field.forces[k].expression, sp.forces[k].vector_expr, "force", vector, "a vector");
  }
}

// [[midi]] bindings (docs/midi.md): their parameters must exist, and their numbers are evaluated here, into
// the Scene's copy of the patch, which the MIDI input reads (an absent `out` becomes the parameter's range).
void Builder::check_midi() {
  const auto names = impl_->params.names();
  for (MidiSpec& m : impl_->patch.midi) {
    const auto resolve = [&](const std::string& name, const Where& at, const char* key) -> std::optional<int> {
      const auto i = impl_->params.find(name);
      if (!i)
        fail(at, std::string("MIDI binding '") + key + "': unknown parameter " + named(name) + suggestion(name, names));
      return i;
    };
    const auto to = resolve(m.to, m.to_at, "to");
    if (!m.gain.empty()) (void)resolve(m.gain, m.gain_at, "gain");
    const auto value = [&](Number& n, const char* what) {
      n.value = number(n, what);
      n.expr = {};
    };
    for (Number& n : m.out) value(n, "out");
    value(m.exponent, "exponent");
    value(m.smooth, "smooth");
    value(m.on, "on");
    value(m.off, "off");
    if (!m.out[0].given) {
      // notes: out spans the velocity's parameter; the others, their own
      const std::optional<int> range = m.source == MidiSource::notes ? impl_->params.find(m.gain) : to;
      if (range) {
        m.out[0].value = impl_->params[*range].min;
        m.out[1].value = impl_->params[*range].max;
      }
    }
    if (m.curve == Curve::exponential && !(m.out[0].value * m.out[1].value > 0))
      fail(m.at, "an exponential curve needs an output range of one sign without 0; out = [" +
                     std::to_string(m.out[0].value) + ", " + std::to_string(m.out[1].value) + "]" +
                     (m.out[0].given ? "" : " (the parameter's range)"));
  }
}

std::unique_ptr<Scene::Impl> Builder::build(std::vector<Diagnostic>& errors) {
  Scene::Impl& s = *impl_;
  s.fps = patch_.render.fps;
  s.dt = 1.0 / s.fps;
  s.random.seed(patch_.seed);
  add_entity(patch_.listener, true);
  std::set<std::string> seen{"listener"};
  for (const EntitySpec& e : patch_.entities) {
    if (!seen.insert(e.name).second) fail(e.at, "a second entity named " + named(e.name));
    add_entity(e, false);
  }
  resolve_references();
  declare_names();
  compile_expressions();
  order_entities();
  add_voices();
  s.output_gain =
      param({"output.gain_db", number(patch_.output.gain_db, "gain_db"), -120, 24, "dB", "the output level"});
  add_mappings();
  check_midi();
  if (errors_.empty()) check_types();
  if (!errors_.empty()) {
    errors = std::move(errors_);
    return nullptr;
  }
  return std::move(impl_);
}

}  // namespace

Scene::Built Scene::build(const Patch& patch) {
  Built out;
  Builder b(patch);
  auto impl = b.build(out.errors);
  if (impl) out.scene = std::unique_ptr<Scene>(new Scene(std::move(impl)));
  return out;
}

}  // namespace versor::scene
