// The Scene's public face (scene.hpp) over its state (scene_impl.hpp).
#include "versor/scene/scene.hpp"

#include <cmath>

#include "scene_impl.hpp"
#include "scene_step.hpp"

namespace versor::scene {

std::string_view feature_name(Feature f) noexcept {
  constexpr std::string_view names[] = {"x",
                                        "y",
                                        "z",
                                        "vx",
                                        "vy",
                                        "vz",
                                        "speed",
                                        "distance",
                                        "azimuth",
                                        "elevation",
                                        "angular_speed",
                                        "twist_angle",
                                        "twist_pitch",
                                        "boost",
                                        "size",
                                        "radius",
                                        "scale"};
  static_assert(std::size(names) == feature_count);
  return names[static_cast<int>(f)];
}

void Scene::Impl::report_once(bool& flag, std::string message) {
  if (flag) return;
  flag = true;
  reports.push_back(std::move(message));
}

Scene::Scene(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {
  settle(*impl_);
  apply_mappings(*impl_, 0.0);
  settle(*impl_);
}
Scene::~Scene() = default;

void Scene::step() { advance(*impl_); }

namespace {
bool valid(const Scene::Impl& s, int entity) {
  return entity >= 0 && static_cast<std::size_t>(entity) < s.entities.size();
}
bool finite(const cga::Vec& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
template <class X>
bool finite_all(const X& x) {
  for (const double c : x.c)
    if (!std::isfinite(c)) return false;
  return true;
}
}  // namespace

bool Scene::set_pose(int entity, const cga::Mot& m) noexcept {
  if (!valid(*impl_, entity) || !finite_all(m)) return false;
  Entity& e = impl_->entities[static_cast<std::size_t>(entity)];
  // local = generated · placed: the generated motion becomes m ~placed
  e.generated = Even(cga::Mot(m * ~cga::Mot(e.placed)));  // placed is a motor: so is this
  return true;
}

bool Scene::set_twist(int entity, const cga::Dll& rate) noexcept {
  if (!valid(*impl_, entity) || !finite_all(rate)) return false;
  Entity& e = impl_->entities[static_cast<std::size_t>(entity)];
  const Screw screw = screw_of(rate);
  e.twist.axis = screw.axis;
  e.twist.through = screw.through;
  impl_->params.set(e.twist.speed, screw.speed);
  impl_->params.set(e.twist.pitch, screw.pitch);
  return true;
}

bool Scene::set_spin(int entity, const cga::Vec& axis, double speed) noexcept {
  if (!valid(*impl_, entity) || !finite(axis) || !std::isfinite(speed) || !(ga::norm(axis) > 0)) return false;
  Entity& e = impl_->entities[static_cast<std::size_t>(entity)];
  e.spin.direction = ga::unit(axis);
  impl_->params.set(e.spin.amount, speed);
  return true;
}

namespace {
// A generator given as a vector: its direction (kept when the vector is zero) and its length.
bool set_direction(Scene::Impl& s, AxisGenerator& g, const cga::Vec& v) {
  if (!finite(v)) return false;
  const double n = ga::norm(v);
  if (n > 0) g.direction = (1.0 / n) * v;
  s.params.set(g.amount, n);
  return true;
}
}  // namespace

bool Scene::set_move(int entity, const cga::Vec& velocity) noexcept {
  return valid(*impl_, entity) &&
         set_direction(*impl_, impl_->entities[static_cast<std::size_t>(entity)].move, velocity);
}
bool Scene::set_boost(int entity, const cga::Vec& t) noexcept {
  return valid(*impl_, entity) && set_direction(*impl_, impl_->entities[static_cast<std::size_t>(entity)].boost, t);
}

cga::Dll Scene::twist_rate(int entity) const noexcept {
  if (!valid(*impl_, entity)) return cga::Dll{};
  const Entity& e = impl_->entities[static_cast<std::size_t>(entity)];
  return scene::twist_rate(e.twist.axis, e.twist.through, impl_->params.get(e.twist.speed),
                           impl_->params.get(e.twist.pitch));
}
cga::Vec Scene::spin_axis(int entity) const noexcept {
  return valid(*impl_, entity) ? impl_->entities[static_cast<std::size_t>(entity)].spin.direction : cga::Vec(0, 1, 0);
}
cga::Vec Scene::move_velocity(int entity) const noexcept {
  if (!valid(*impl_, entity)) return cga::Vec(0, 0, 0);
  const Entity& e = impl_->entities[static_cast<std::size_t>(entity)];
  return impl_->params.get(e.move.amount) * e.move.direction;
}
cga::Vec Scene::boost_vector(int entity) const noexcept {
  if (!valid(*impl_, entity)) return cga::Vec(0, 0, 0);
  const Entity& e = impl_->entities[static_cast<std::size_t>(entity)];
  return impl_->params.get(e.boost.amount) * e.boost.direction;
}

int Scene::mapping_count() const noexcept { return static_cast<int>(impl_->mappings.size()); }
const MappingSpec& Scene::mapping(int k) const noexcept { return impl_->patch.mappings[static_cast<std::size_t>(k)]; }
const Transfer& Scene::transfer(int k) const noexcept { return impl_->mappings[static_cast<std::size_t>(k)].transfer; }
double Scene::smoothing(int k) const noexcept { return impl_->mappings[static_cast<std::size_t>(k)].smoothing.tau(); }
bool Scene::set_transfer(int k, const Transfer& t) noexcept {
  if (k < 0 || k >= mapping_count()) return false;
  if (!std::isfinite(t.in[0]) || !std::isfinite(t.in[1]) || !std::isfinite(t.out[0]) || !std::isfinite(t.out[1]) ||
      !std::isfinite(t.exponent))
    return false;
  if (t.curve == Curve::exponential && !(t.out[0] * t.out[1] > 0)) return false;
  impl_->mappings[static_cast<std::size_t>(k)].transfer = t;
  return true;
}
bool Scene::set_smoothing(int k, double tau) noexcept {
  if (k < 0 || k >= mapping_count() || !(tau >= 0) || !std::isfinite(tau)) return false;
  impl_->mappings[static_cast<std::size_t>(k)].smoothing.set_tau(tau);
  return true;
}

double Scene::time() const noexcept { return static_cast<double>(impl_->frame) * impl_->dt; }
std::int64_t Scene::frame() const noexcept { return impl_->frame; }
double Scene::fps() const noexcept { return impl_->fps; }
const Patch& Scene::patch() const noexcept { return impl_->patch; }

int Scene::entity_count() const noexcept { return static_cast<int>(impl_->entities.size()); }
const EntityState& Scene::entity(int i) const noexcept { return impl_->entities[static_cast<std::size_t>(i)].state; }
std::optional<int> Scene::find_entity(std::string_view name) const {
  for (std::size_t i = 0; i < impl_->entities.size(); ++i)
    if (impl_->entities[i].state.name == name) return static_cast<int>(i);
  return std::nullopt;
}

const rt::Value* Scene::shape(int i) const noexcept {
  const Entity& e = impl_->entities[static_cast<std::size_t>(i)];
  return e.state.kind == EntityKind::element ? &e.shape : nullptr;
}
std::span<const cga::Vec> Scene::joints(int i) const noexcept {
  return impl_->entities[static_cast<std::size_t>(i)].chain.joints;
}
std::span<const cga::Vec> Scene::vertices(int i) const noexcept {
  return impl_->entities[static_cast<std::size_t>(i)].mesh.vertices;
}
const sim::Fluid<cgaf::Vec>* Scene::fluid(int i) const noexcept {
  return impl_->entities[static_cast<std::size_t>(i)].field.fluid.get();
}
const sim::HyperFluid<float>* Scene::hyper_fluid(int i) const noexcept {
  return impl_->entities[static_cast<std::size_t>(i)].field.hyper.get();
}

ParamTable& Scene::params() noexcept { return impl_->params; }
const ParamTable& Scene::params() const noexcept { return impl_->params; }

std::optional<int> Scene::find_feature(std::string_view name) const {
  for (std::size_t i = 0; i < impl_->feature_names.size(); ++i)
    if (impl_->feature_names[i] == name) return static_cast<int>(i);
  return std::nullopt;
}
double Scene::feature(int index) const noexcept { return impl_->features[static_cast<std::size_t>(index)]; }
const std::vector<std::string>& Scene::feature_names() const noexcept { return impl_->feature_names; }

std::span<const VoiceState> Scene::voices() const noexcept { return impl_->voices; }
std::span<const FieldState> Scene::fields() const noexcept { return impl_->fields; }
const Health& Scene::health() const noexcept { return impl_->health; }
std::vector<std::string> Scene::take_reports() {
  std::vector<std::string> out;
  out.swap(impl_->reports);
  return out;
}

void Scene::adopt(const Scene& previous) {
  const Impl& p = *previous.impl_;
  Impl& s = *impl_;
  s.frame = p.frame;
  for (Entity& e : s.entities)
    for (const Entity& old : p.entities)
      if (old.state.name == e.state.name && old.state.kind == e.state.kind) {
        e.generated = old.generated;
        e.previous_position = old.previous_position;
        e.previous_rotation = old.previous_rotation;
        e.state.velocity = old.state.velocity;
        e.angular_speed = old.angular_speed;
        if (e.field.fluid && old.field.fluid && e.field.fluid->velocity().size() == old.field.fluid->velocity().size())
          *e.field.fluid = *old.field.fluid;
        if (e.field.hyper && old.field.hyper && e.field.hyper->velocity().size() == old.field.hyper->velocity().size())
          *e.field.hyper = *old.field.hyper;
        if (e.mesh.field >= 0 && e.mesh.vertices.size() == old.mesh.vertices.size())
          e.mesh.vertices = old.mesh.vertices;
      }
  // a parameter the new patch gives as the old one did keeps its value (one set live, or mapped); one the
  // patch now gives differently takes the patch's new value
  for (int i = 0; i < p.params.size(); ++i)
    if (const auto j = s.params.find(p.params.name(i)))
      if (s.params.declared(*j) == p.params.declared(i)) s.params.set(*j, p.params.get(i));
  for (std::size_t k = 0; k < s.mappings.size(); ++k)
    for (std::size_t j = 0; j < p.mappings.size(); ++j) {
      const MappingSpec &now = s.patch.mappings[k], &was = p.patch.mappings[j];
      if (was.to == now.to && was.from.text == now.from.text && p.mappings[j].smoothing.started())
        s.mappings[k].smoothing.reset(p.mappings[j].smoothing.value());
    }
  settle(s);
}

}  // namespace versor::scene
