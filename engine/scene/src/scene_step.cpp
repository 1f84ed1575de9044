// One step of the Scene (scene_step.hpp): fields, entities parents first, features, mappings, voices.
#include "scene_step.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <type_traits>
#include <versor/runtime/dispatch.hpp>

namespace versor::scene {
namespace {

using cga::Vec;
namespace Gen = ::versor::geo::Gen;
namespace Round = ::versor::geo::Round;
namespace Interp = ::versor::geo::Interp;

double param(const Scene::Impl& s, int i) { return i >= 0 ? s.params.get(i) : 0.0; }

// A rate's parameter after a step of dt with damping d per second: x d^dt.
void damp(Scene::Impl& s, int amount, int damping, double dt) {
  if (amount < 0 || damping < 0) return;
  const double d = s.params.get(damping);
  if (d < 1) s.params.set(amount, s.params.get(amount) * std::pow(d, dt));
}

rt::Value versor_value(const Even& v) {
  if (is_motor(v)) return rt::Value::from(cga::Mot(v));
  return rt::Value::from(v);
}

// V X Ṽ in X's grades.
rt::Value sandwich(const Even& v, const rt::Value& x) {
  const rt::Value vv = versor_value(v);
  rt::Value tmp, out;
  rt::product_into(rt::BinaryOp::geometric, vv, x, tmp);
  rt::product_into(rt::BinaryOp::geometric, tmp, rt::unary(rt::UnaryOp::reverse, vv), out);
  unsigned grades = 0;
  for (int k = 0; k < x.size; ++k) grades |= 1u << ga::grade(x.blade_at(k));
  return rt::grade_part(out, grades);
}

bool finite(const rt::Value& v) noexcept {
  for (int k = 0; k < v.size; ++k)
    if (!std::isfinite(v.c[static_cast<std::size_t>(k)])) return false;
  return true;
}

// A field's displacement of the world point p over dt (its flow).
Vec carried(const Entity& field, const Vec& p, double dt) {
  float x = static_cast<float>(p[0]), y = static_cast<float>(p[1]), z = static_cast<float>(p[2]);
  if (field.field.hyper) {
    field.field.hyper->warp(&x, &y, &z, 1, static_cast<float>(dt));
    return Vec(x - p[0], y - p[1], z - p[2]);
  }
  if (field.field.fluid) {
    const cgaf::Vec u = field.field.fluid->velocity().sample(cgaf::Vec(x, y, z));
    return Vec(dt * u[0], dt * u[1], dt * u[2]);
  }
  return Vec(0, 0, 0);
}

void step_field(Scene::Impl& s, Entity& e, double dt) {
  FieldPayload& f = e.field;
  if (!f.fluid && !f.hyper) return;
  const double gain = param(s, f.gain);
  for (Force& force : f.forces) {
    if (force.expression >= 0) {
      rt::Value v;
      std::string why;
      if (s.expressions.evaluate(force.expression, v, why) && finite(v))
        force.vector = v.to<ga::cga_sets::Vec>();
      else
        ++s.health.expression_errors;
    }
    // push the cells within the radius, with a smooth falloff (1 − (r/R)²)²
    const auto push = [&](auto& field, auto&& add) {
      const double h = field.spacing(), r = force.radius;
      for (int k = 0; k < field.nz(); ++k)
        for (int j = 0; j < field.ny(); ++j)
          for (int i = 0; i < field.nx(); ++i) {
            const auto c = field.position(i, j, k);
            const double dx = c[0] - force.position[0], dy = c[1] - force.position[1], dz = c[2] - force.position[2];
            const double q = (dx * dx + dy * dy + dz * dz) / (r * r);
            if (q >= 1) continue;
            const double w = (1 - q) * (1 - q) * dt * gain;
            add(field(i, j, k), static_cast<float>(w));
          }
      (void)h;
    };
    const Vec v = force.vector;
    if (f.fluid)
      push(f.fluid->velocity(), [&](cgaf::Vec& cell, float w) {
        cell = cgaf::Vec(cell[0] + w * static_cast<float>(v[0]), cell[1] + w * static_cast<float>(v[1]),
                         cell[2] + w * static_cast<float>(v[2]));
      });
    else
      push(f.hyper->velocity(), [&](cgaf::Tnv& cell, float w) {
        const cga::Tnv t = boost_rate(v);  // no∧v stored as −v
        cell = cgaf::Tnv(cell[0] + w * static_cast<float>(t[0]), cell[1] + w * static_cast<float>(t[1]),
                         cell[2] + w * static_cast<float>(t[2]));
      });
  }
  if (dt > 0) {
    if (f.fluid) f.fluid->step(static_cast<float>(dt));
    if (f.hyper) f.hyper->step(static_cast<float>(dt));
  }
}

// M / √⟨M M̃⟩₀ for a motor (its M M̃ is that scalar: rounding aside, no e123∞ part).
cga::Mot unit_motor(const cga::Mot& m) noexcept {
  const double n2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + m[3] * m[3];
  return n2 > 0 && std::isfinite(n2) ? (1.0 / std::sqrt(n2)) * m : m;
}
cga::Mot unit(const cga::Mot& m) noexcept { return unit_motor(m); }
Even unit(const Even& v) noexcept { return normalised(v); }

// The position of the versor v at the origin (cheap for a motor).
Vec origin_of(const cga::Mot& m) { return Gen::translation(cga::Trs(m * ~cga::Rot(m[0], m[1], m[2], m[3]))); }
Vec origin_of(const Even& v) { return read(v).position; }

// Every generator acts for dt on the left of the entity's motion so far (kinematics.hpp), in order move,
// spin, twist, scale, boost. V is cga::Mot when no scale or boost acts (the cheap path), else Even.
template <class V>
void generate(const Scene::Impl& s, const Entity& e, V& g, const V& placed, double dt) {
  const double mv = param(s, e.move.amount);
  if (mv != 0) g = V(Gen::trs(dt * move_rate(mv * e.move.direction)) * g);
  const double sp = param(s, e.spin.amount);
  if (sp != 0) {  // about the entity's own position now
    const cga::Trs tx = Gen::trs(origin_of(V(g * placed)));
    g = V(tx * Gen::rot(dt * spin_rate(e.spin.direction, sp)) * ~tx * g);
  }
  const double tw = param(s, e.twist.speed);
  if (tw != 0) g = V(Gen::mot(dt * twist_rate(e.twist.axis, e.twist.through, tw, param(s, e.twist.pitch))) * g);
  if constexpr (std::is_same_v<V, Even>) {
    const double k = param(s, e.scale);
    if (k != 1) g = V(Gen::dil(std::pow(k, dt)) * g);
    const double b = param(s, e.boost.amount);
    if (b != 0) g = V(Gen::trv((dt * b) * e.boost.direction) * g);
  }
  if (e.carrier >= 0) {  // the field's flow at the entity's last world position
    const Vec d = carried(s.entities[static_cast<std::size_t>(e.carrier)], e.state.placement.position, dt);
    g = V(Gen::trs(d) * g);
  }
  g = unit(g);
}

void damp_generators(Scene::Impl& s, const Entity& e, double dt) {
  damp(s, e.move.amount, e.move.damping, dt);
  damp(s, e.spin.amount, e.spin.damping, dt);
  damp(s, e.twist.speed, e.twist.damping, dt);
  damp(s, e.boost.amount, e.boost.damping, dt);
  if (e.scale >= 0 && e.scale_damping >= 0) {  // the scale factor decays towards 1
    const double d = s.params.get(e.scale_damping);
    if (d < 1) s.params.set(e.scale, std::pow(s.params.get(e.scale), std::pow(d, dt)));
  }
}

// The entity's local versor now: its generators' motion after its placement (keyframes, rest).
void place(Scene::Impl& s, Entity& e, double t, double dt) {
  cga::Mot placed = cga::Mot(e.rest);  // rest is a motor (a position and an orientation)
  if (!e.keyframes.empty()) {
    e.current_twist = keyframed_twist(e.keyframes, t);
    placed = Gen::mot(e.current_twist) * placed;
  }
  const bool conformal = param(s, e.scale) != 1 || param(s, e.boost.amount) != 0 || !is_motor(e.generated);
  if (conformal) {
    const Even p(placed);
    if (dt > 0) generate(s, e, e.generated, p, dt);
    e.local = Even(e.generated * p);
  } else {
    cga::Mot g(e.generated);
    if (dt > 0) generate(s, e, g, placed, dt);
    e.generated = Even(g);
    e.local = Even(g * placed);
  }
  e.placed = Even(placed);
  if (dt > 0) damp_generators(s, e, dt);
  if (e.keyframes.empty())
    e.current_twist = twist_rate(e.twist.axis, e.twist.through, param(s, e.twist.speed), param(s, e.twist.pitch));
}

void write_names(Scene::Impl& s, const Entity& e) {
  auto& ex = s.expressions;
  const Placement& p = e.state.placement;
  if (ex.used(e.name_value)) {
    if (e.state.kind == EntityKind::element)
      ex.value(e.name_value) = e.shape;
    else if (e.state.kind == EntityKind::chain && !e.chain.joints.empty())
      ex.value(e.name_value) = rt::Value::from(cga::point(e.chain.joints.back()));
    else
      ex.value(e.name_value) = rt::Value::from(cga::point(p.position));
  }
  if (ex.used(e.name_position)) ex.value(e.name_position) = rt::Value::from(p.position);
  if (ex.used(e.name_velocity)) ex.value(e.name_velocity) = rt::Value::from(e.state.velocity);
  if (ex.used(e.name_motor)) ex.value(e.name_motor) = versor_value(e.state.world);
}

void update_entity(Scene::Impl& s, int index, double dt) {
  Entity& e = s.entities[static_cast<std::size_t>(index)];
  const double t = static_cast<double>(s.frame) * s.dt;
  step_field(s, e, dt);
  place(s, e, t, dt);
  Even world = e.local;
  if (e.parent >= 0) {
    const Even& parent = s.entities[static_cast<std::size_t>(e.parent)].state.world;
    world = is_motor(parent) && is_motor(e.local) ? Even(unit_motor(cga::Mot(parent) * cga::Mot(e.local)))
                                                  : normalised(Even(parent * e.local));
  }
  const Placement p = read(world);
  if (!p.finite) {
    ++s.health.geometry_nan;
    if (e.finite)
      s.reports.push_back("entity '" + e.state.name + "' left Euclidean space at t = " + std::to_string(t) +
                          " s (its origin went to infinity or a value is not finite); it keeps its last place");
    e.finite = false;
  } else {
    e.finite = true;
    e.state.world = world;
    e.state.placement = p;
  }
  const Placement& now = e.state.placement;
  if (dt > 0) {
    e.state.velocity = (1.0 / dt) * (now.position - e.previous_position);
    const cga::Rot turn = now.rotation * ~e.previous_rotation;
    const double half =
        std::atan2(std::sqrt(turn[1] * turn[1] + turn[2] * turn[2] + turn[3] * turn[3]), std::abs(turn[0]));
    e.angular_speed = 2 * half / dt;
  }
  e.previous_position = now.position;
  e.previous_rotation = now.rotation;
  // payloads
  if (e.state.kind == EntityKind::element && e.element >= 0) {
    if (e.element_dynamic || e.shape0.size == 1) {
      rt::Value x;
      std::string why;
      if (s.expressions.evaluate(e.element, x, why) && finite(x))
        e.shape0 = x;
      else
        ++s.health.expression_errors;
    }
    const rt::Value moved = sandwich(e.state.world, e.shape0);
    if (finite(moved))
      e.shape = moved;
    else
      ++s.health.geometry_nan;
  }
  if (e.state.kind == EntityKind::chain && e.chain.chain) {
    sim::Chain<double>& c = *e.chain.chain;
    c.base().mot(Gen::trs(now.position) * now.rotation);
    if (e.chain.target >= 0) {
      rt::Value v;
      std::string why;
      if (s.expressions.evaluate(e.chain.target, v, why) && finite(v)) {
        const Vec target = (v.set & ~ga::cga_sets::Vec) == 0
                               ? v.to<ga::cga_sets::Vec>()
                               : Vec(v.get(1) / v.get(8), v.get(2) / v.get(8), v.get(4) / v.get(8));
        if (std::isfinite(target[0]) && std::isfinite(target[1]) && std::isfinite(target[2])) (void)c.solve(target);
      } else {
        ++s.health.expression_errors;
      }
    }
    c.fk();
    for (std::size_t k = 0; k < c.size(); ++k) e.chain.joints[k] = c.position(k);
    e.chain.joints[c.size()] = c.end();
  }
  if (e.state.kind == EntityKind::mesh) {
    if (e.mesh.field >= 0) {
      if (dt > 0)
        for (Vec& v : e.mesh.vertices) v = v + carried(s.entities[static_cast<std::size_t>(e.mesh.field)], v, dt);
    } else {
      for (std::size_t k = 0; k < e.mesh.rest.size(); ++k) {
        const cga::Pnt q(ga::sandwich(e.state.world, cga::point(e.mesh.rest[k])));
        if (q[3] != 0) e.mesh.vertices[k] = Vec(q[0] / q[3], q[1] / q[3], q[2] / q[3]);
      }
    }
  }
  // size: a round's, else the frame's size times the conformal factor
  e.state.size = (e.state.kind == EntityKind::element) ? round_size(e.shape).value_or(0.0) : e.state.size;
  if (index == 0) s.listener_motor = Gen::trs(now.position) * now.rotation;  // for azimuth(p) and the like
  write_names(s, e);
}

void compute_features(Scene::Impl& s) {
  const EntityState& l = s.entities[0].state;
  const cga::Mot listener = Gen::trs(l.placement.position) * l.placement.rotation;
  for (std::size_t i = 0; i < s.entities.size(); ++i) {
    const Entity& e = s.entities[i];
    double* f = &s.features[i * feature_count];
    const Placement& p = e.state.placement;
    const Vec pos = (e.state.kind == EntityKind::chain && !e.chain.joints.empty()) ? e.chain.joints.back() : p.position;
    const View v = view_from(listener, pos);
    const Screw screw = screw_of(e.current_twist);
    const auto set = [&](Feature k, double x) { f[static_cast<int>(k)] = x; };
    set(Feature::x, pos[0]);
    set(Feature::y, pos[1]);
    set(Feature::z, pos[2]);
    set(Feature::vx, e.state.velocity[0]);
    set(Feature::vy, e.state.velocity[1]);
    set(Feature::vz, e.state.velocity[2]);
    set(Feature::speed, ga::norm(e.state.velocity));
    set(Feature::distance, v.distance);
    set(Feature::azimuth, v.azimuth);
    set(Feature::elevation, v.elevation);
    set(Feature::angular_speed, e.angular_speed);
    set(Feature::twist_angle, screw.speed);
    set(Feature::twist_pitch, screw.pitch);
    set(Feature::boost, std::abs(param(s, e.boost.amount)));
    const double size = e.state.kind == EntityKind::element ? e.state.size : e.state.size * p.scale;
    set(Feature::size, size);
    set(Feature::radius, size < 0 ? -std::sqrt(-size) : std::sqrt(size));
    set(Feature::scale, p.scale);
    auto& ex = s.expressions;
    for (int k = 0; k < feature_count; ++k)
      if (ex.used(e.name_features + k)) ex.value(e.name_features + k) = rt::Value::scalar(f[k]);
  }
}

void compute_voices(Scene::Impl& s) {
  const EntityState& l = s.entities[0].state;
  const cga::Rot lr = l.placement.rotation;
  const cga::Mot listener = Gen::trs(l.placement.position) * lr;
  const double out_gain = param(s, s.output_gain);
  for (std::size_t i = 0; i < s.voices.size(); ++i) {
    VoiceState& v = s.voices[i];
    VoiceControls& c = s.voice_controls[i];
    if (v.entity < 0) continue;
    const Entity& e = s.entities[static_cast<std::size_t>(v.entity)];
    Vec p = e.state.placement.position, vel = e.state.velocity;
    if (v.joint >= 0 && static_cast<std::size_t>(v.joint) < e.chain.joints.size()) {
      p = e.chain.joints[static_cast<std::size_t>(v.joint)];
      vel = s.frame > 0 ? (1.0 / s.dt) * (p - c.previous_joint) : Vec(0, 0, 0);
      c.previous_joint = p;
    }
    v.position = local_of(listener, p);
    v.velocity = (vel - l.velocity).spin(~lr);
    v.orientation = ~lr * e.state.placement.rotation;
    v.frequency = static_cast<float>(param(s, c.frequency));
    v.gain_db = static_cast<float>(param(s, c.gain_db) + out_gain);
    v.fm_ratio = static_cast<float>(param(s, c.fm_ratio));
    v.fm_index = static_cast<float>(param(s, c.fm_index));
    v.glide = static_cast<float>(param(s, c.glide));
    v.spread = static_cast<float>(param(s, c.spread));
    v.directivity = static_cast<float>(param(s, c.directivity));
  }
}

}  // namespace

namespace {
// "mapping 3 ('ball.speed' to 'tone.gain_db')", for reports.
std::string describe_mapping(const Scene::Impl& s, std::size_t k) {
  const MappingSpec& m = s.patch.mappings[k];
  return "mapping " + std::to_string(k + 1) + " ('" + m.from.text + "' to '" + m.to + "')";
}
}  // namespace

void apply_mappings(Scene::Impl& s, double dt) {
  rt::Value v;
  std::string why;
  const double t = static_cast<double>(s.frame) * s.dt;
  for (std::size_t k = 0; k < s.mappings.size(); ++k) {
    Mapping& m = s.mappings[k];
    if (m.target < 0) continue;
    double x;
    if (m.direct >= 0) {
      x = s.features[static_cast<std::size_t>(m.direct)];
    } else {
      if (!s.expressions.evaluate(m.expression, v, why) || !v.is_scalar()) {
        ++s.health.expression_errors;
        if (!m.reported) {
          m.reported = true;
          s.reports.push_back(describe_mapping(s, k) + " failed at t = " + std::to_string(t) + " s: " + why);
        }
        continue;
      }
      x = v.get(0);
    }
    const double y = m.transfer(x);
    if (!std::isfinite(y)) {
      ++s.health.mapping_nan;
      if (!m.reported) {
        m.reported = true;
        s.reports.push_back(describe_mapping(s, k) + " gave a value that is not finite at t = " + std::to_string(t) +
                            " s; '" + s.patch.mappings[k].to + "' keeps its value (counted, reported once)");
      }
      continue;
    }
    s.params.set(m.target, m.smoothing.step(y, dt));
  }
}

void compute_fields(Scene::Impl& s) {
  const cga::Rot lr = s.entities[0].state.placement.rotation;
  const double out_gain = param(s, s.output_gain);
  for (std::size_t i = 0; i < s.fields.size(); ++i) {
    FieldState& f = s.fields[i];
    const Entity& e = s.entities[static_cast<std::size_t>(f.entity)];
    f.rotation = ~lr * e.state.placement.rotation;
    f.gain_db = static_cast<float>(param(s, s.field_controls[i][0]) + out_gain);
    f.rapidity = param(s, s.field_controls[i][1]);
  }
}

void settle(Scene::Impl& s) {
  if (s.name_t >= 0) s.expressions.value(s.name_t) = rt::Value::scalar(static_cast<double>(s.frame) * s.dt);
  for (const int i : s.order) update_entity(s, i, 0.0);
  compute_features(s);
  compute_voices(s);
  compute_fields(s);
}

void advance(Scene::Impl& s) {
  ++s.frame;
  if (s.name_t >= 0) s.expressions.value(s.name_t) = rt::Value::scalar(static_cast<double>(s.frame) * s.dt);
  for (const int i : s.order) update_entity(s, i, s.dt);
  compute_features(s);
  apply_mappings(s, s.dt);
  compute_voices(s);
  compute_fields(s);
}

std::vector<Vec> mesh_vertices(MeshShape shape, int rows, int columns, double r, double minor) {
  std::vector<Vec> out;
  rows = std::max(rows, 2);
  columns = std::max(columns, 2);
  out.reserve(static_cast<std::size_t>(rows * columns));
  constexpr double pi = std::numbers::pi;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j) {
      const double u = static_cast<double>(i) / (rows - 1), w = static_cast<double>(j) / (columns - 1);
      switch (shape) {
        case MeshShape::grid:
          out.emplace_back(r * (2 * w - 1), 0.0, r * (2 * u - 1));
          break;
        case MeshShape::sphere: {
          const double lat = pi * (u - 0.5), lon = 2 * pi * w;
          out.emplace_back(r * std::cos(lat) * std::cos(lon), r * std::sin(lat), -r * std::cos(lat) * std::sin(lon));
          break;
        }
        case MeshShape::torus: {
          const double a = 2 * pi * u, b = 2 * pi * w;
          const double ring = r + minor * std::cos(b);
          out.emplace_back(ring * std::cos(a), minor * std::sin(b), -ring * std::sin(a));
          break;
        }
      }
    }
  return out;
}

cga::Dll keyframed_twist(const Keyframes& k, double t) noexcept {
  const std::size_t n = k.twists.size();
  if (n == 0) return cga::Dll{};
  if (n == 1) return k.twists[0];
  const double t0 = k.times.front(), tn = k.times.back();
  const double period = tn - t0 + (tn - t0) / static_cast<double>(n - 1);  // a loop's closing segment
  if (k.loop) {
    t = t0 + std::fmod(t - t0, period);
    if (t < t0) t += period;
  } else {
    t = std::clamp(t, t0, tn);
  }
  // the segment of t and the fraction through it; u over the whole sequence for Interp
  std::size_t seg = 0;
  while (seg + 1 < n && t >= k.times[seg + 1]) ++seg;
  const double start = k.times[seg];
  const double end = seg + 1 < n ? k.times[seg + 1] : t0 + period;
  const double f = end > start ? (t - start) / (end - start) : 0.0;
  const std::size_t segments = k.loop ? n : n - 1;
  const double u = std::min((static_cast<double>(seg) + f) / static_cast<double>(segments), 1.0);
  const std::span<const cga::Dll> keys(k.twists);
  switch (k.interpolation) {
    case Interpolation::linear:
      return Interp::linear(keys, u, k.loop);
    case Interpolation::quadric:
      return Interp::quadric(keys, (t - t0) / (k.loop ? period : tn - t0), k.loop);
    case Interpolation::cubic:
      return Interp::cubic(keys, u, k.loop);
  }
  return keys[0];
}

std::optional<double> round_size(const rt::Value& v) noexcept {
  namespace sets = ga::cga_sets;
  if (v.algebra != rt::AlgebraId::cga || v.size == 0) return std::nullopt;
  const auto inside = [&](ga::BladeSet s) { return (v.set & ~s) == 0; };
  if (inside(sets::Pnt)) return Round::size(v.to<sets::Pnt>());
  if (inside(sets::Par)) return Round::size(v.to<sets::Par>());
  if (inside(sets::Cir)) return Round::size(v.to<sets::Cir>());
  if (inside(sets::Sph)) return Round::size(v.to<sets::Sph>());
  return std::nullopt;
}

}  // namespace versor::scene
