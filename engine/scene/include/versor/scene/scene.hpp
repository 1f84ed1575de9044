// The Scene: named entities moved by versors, the features they show, the voices they carry, and the
// mappings from features to parameters — the piece of the performance server between the algebra and
// the sound (docs/scene.md). Built from a Patch, stepped at the patch's frame rate with a fixed dt and
// seeded randomness, so a patch gives the same states on every run.
//
// One step (dt = 1/fps), in order:
//   1. fields: forces added, then one fluid step (sim::Fluid, sim::HyperFluid);
//   2. entities, parents first: the generators read their parameters (speeds, amounts), each rate g acts
//      on the entity's versor, V ← exp(dt g) V (kinematics.hpp), keyframes set the placement exp(L(t)) M₀,
//      a carrier's flow moves it; world = parent's world versor · V; elements re-evaluated (V X₀ Ṽ),
//      chains solved for their target, meshes moved;
//   3. features of every entity: position, velocity, speed, distance/azimuth/elevation from the listener
//      (in its frame), angular speed, the twist's angle and pitch, the boost's amount, the size of a round,
//      the conformal scale factor;
//   4. mappings in patch order: from (a feature or an expression over features, entities and t) through
//      the transfer curve and smoothing (mapping.hpp) into a parameter; a parameter read by step 2 takes
//      effect on the next step;
//   5. voices: position, velocity and orientation in the listener's frame and their parameters, ready for
//      the audio bridge (sound.hpp).
// Nothing is allocated by a step after the first. A NaN or infinity from a mapping or a degenerate
// geometry never reaches a voice: the last finite value is kept, the event counted and reported once.
//
//     auto loaded = versor::scene::load_patch("patches/orbit.toml");
//     auto built = versor::scene::Scene::build(*loaded.patch);
//     if (!built) for (auto& d : built.errors) std::cerr << d.to_string() << '\n';
//     versor::scene::Scene& scene = *built.scene;
//     for (int k = 0; k < 60; ++k) scene.step();        // one second
//     double az = scene.feature(*scene.find_feature("orbiter.azimuth"));
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "versor/cga.hpp"
#include "versor/scene/kinematics.hpp"
#include "versor/scene/mapping.hpp"
#include "versor/scene/params.hpp"
#include "versor/scene/patch.hpp"
#include "versor/scene/runtime_names.hpp"
#include "versor/sim/stable_fluid.hpp"

namespace versor::sim {
template <class T>
class HyperFluid;
}

namespace versor::scene {

// The features every entity shows, in this order (name: "<entity>.<feature>").
enum class Feature : std::uint8_t {
  x,
  y,
  z,  // world position, m
  vx,
  vy,
  vz,             // velocity, m/s
  speed,          // |velocity|
  distance,       // from the listener, m
  azimuth,        // degrees, ADM convention: 0 ahead, positive to the listener's left
  elevation,      // degrees, positive up
  angular_speed,  // rad/s of the entity's rotation
  twist_angle,    // the current twist: rad/s of a twist rate, or rad of a keyframed twist exp(L(t))
  twist_pitch,    // m per rad
  boost,          // |t| of the boost rate, per second
  size,           // a round's signed squared radius (frames: the frame's size)
  radius,         // sign(size) √|size|
  scale,          // the conformal factor of the entity's versor at its own origin
  count
};
inline constexpr int feature_count = static_cast<int>(Feature::count);
[[nodiscard]] std::string_view feature_name(Feature f) noexcept;

// A read-only view of one entity, for the picture and the control surface.
struct EntityState {
  std::string name;
  EntityKind kind = EntityKind::frame;
  Even world = identity();  // its world versor
  Placement placement;      // what the world versor says at the entity's origin
  cga::Vec velocity{0, 0, 0};
  double size = 1;
};

// One sounding voice, as the audio bridge needs it (positions in the listener's frame, engine axes).
struct VoiceState {
  std::string name;
  int entity = -1;
  int joint = -1;
  WaveformName waveform = WaveformName::sine;
  std::uint32_t seed = 1;
  bool air_absorption = false;
  float attack = 0.005f, decay = 0.05f, sustain = 1, release = 0.05f;
  // current, after the frame's mappings
  cga::Vec position{0, 0, -1}, velocity{0, 0, 0};
  cga::Rot orientation{1, 0, 0, 0};
  float frequency = 440, gain_db = -12, fm_ratio = 1, fm_index = 0, glide = 0, spread = 0, directivity = 0;
};

// One sound field (kind = "field"), as the audio bridge needs it: its rotation in the listener's frame (engine
// axes) and its boost, the sphere versor V = R · exp(−½ φ t̂∧e−) (docs/audio.md, Sound fields).
struct FieldState {
  std::string name;
  int entity = -1;
  std::filesystem::path file;  // empty for the bus
  FieldInput input = FieldInput::file;
  FieldWeight weight = FieldWeight::dominance;
  bool repeat = true, moves_voices = false;
  // current, after the frame's mappings
  cga::Rot rotation{1, 0, 0, 0};
  cga::Vec toward{0, 0, -1};  // unit, in the field's axes
  double rapidity = 0;
  float gain_db = 0;
};

// How the run went: values refused because they were not finite, by where they arose.
struct Health {
  std::uint64_t mapping_nan = 0;        // a mapping gave NaN/inf: the parameter kept its value
  std::uint64_t geometry_nan = 0;       // an entity's placement or shape went non-finite or to infinity
  std::uint64_t expression_errors = 0;  // an expression failed at run time (e.g. a log of a non-versor)
};

class Scene {
 public:
  struct Built {
    std::unique_ptr<Scene> scene;
    std::vector<Diagnostic> errors;
    [[nodiscard]] explicit operator bool() const noexcept { return scene != nullptr && errors.empty(); }
  };
  // Resolves every name and expression of the patch; nothing is returned unless all of it is valid.
  [[nodiscard]] static Built build(const Patch& patch);

  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  void step();
  // Takes over the state of `previous` (a hot reload): entities that keep their names keep their
  // motion (versors, fields, meshes), parameters the patch gives as before keep their current values (a
  // value set live survives an edit elsewhere; a value edited in the patch wins), mappings with the same
  // from and to keep their smoothing; new ones start from the patch.
  void adopt(const Scene& previous);

  // --- control: what the control surface (OSC, MIDI, the browser) changes, on the render thread between
  // steps (never during one). Each takes effect from the next step; an index out of range does nothing
  // and returns false.
  // The entity's placement in its parent's axes is m from now (its generators go on from there).
  bool set_pose(int entity, const cga::Mot& m) noexcept;
  // A twist rate (a dual line per second): its screw's axis and point become the twist's line, its
  // speed and pitch the parameters <entity>.twist.speed and .twist.pitch.
  bool set_twist(int entity, const cga::Dll& rate) noexcept;
  // A spin about `axis` through the entity's position at `speed` rad/s; a move with `velocity`; a boost
  // no∧t per second: each a direction and its parameter (.spin.speed, .move.speed, .boost.amount).
  bool set_spin(int entity, const cga::Vec& axis, double speed) noexcept;
  bool set_move(int entity, const cga::Vec& velocity) noexcept;
  bool set_boost(int entity, const cga::Vec& t) noexcept;
  // The generators as they are now (rates per second, from their directions and parameters).
  [[nodiscard]] cga::Dll twist_rate(int entity) const noexcept;
  [[nodiscard]] cga::Vec spin_axis(int entity) const noexcept;
  [[nodiscard]] cga::Vec move_velocity(int entity) const noexcept;
  [[nodiscard]] cga::Vec boost_vector(int entity) const noexcept;
  // The mappings, in patch order: what each reads and writes, and its transfer (ranges, curve, clamp)
  // and smoothing time constant, which the control surface may change.
  [[nodiscard]] int mapping_count() const noexcept;
  [[nodiscard]] const MappingSpec& mapping(int k) const noexcept;
  [[nodiscard]] const Transfer& transfer(int k) const noexcept;
  [[nodiscard]] double smoothing(int k) const noexcept;
  bool set_transfer(int k, const Transfer& t) noexcept;
  bool set_smoothing(int k, double tau) noexcept;

  [[nodiscard]] double time() const noexcept;  // s, of the state now (frame() · dt)
  [[nodiscard]] std::int64_t frame() const noexcept;
  [[nodiscard]] double fps() const noexcept;
  [[nodiscard]] const Patch& patch() const noexcept;

  [[nodiscard]] int entity_count() const noexcept;  // the listener is entity 0
  [[nodiscard]] const EntityState& entity(int i) const noexcept;
  [[nodiscard]] std::optional<int> find_entity(std::string_view name) const;
  [[nodiscard]] const EntityState& listener() const noexcept { return entity(0); }
  // What an entity carries (empty or nullptr when it carries nothing of the kind): an element's shape
  // in world axes, a chain's joint positions (0 … n, n the end), a mesh's vertices, a field.
  [[nodiscard]] const rt::Value* shape(int entity) const noexcept;
  [[nodiscard]] std::span<const cga::Vec> joints(int entity) const noexcept;
  [[nodiscard]] std::span<const cga::Vec> vertices(int entity) const noexcept;
  [[nodiscard]] const sim::Fluid<cgaf::Vec>* fluid(int entity) const noexcept;
  [[nodiscard]] const sim::HyperFluid<float>* hyper_fluid(int entity) const noexcept;

  [[nodiscard]] ParamTable& params() noexcept;
  [[nodiscard]] const ParamTable& params() const noexcept;

  // Feature values, index = entity · feature_count + feature (names "<entity>.<feature>").
  [[nodiscard]] std::optional<int> find_feature(std::string_view name) const;
  [[nodiscard]] double feature(int index) const noexcept;
  [[nodiscard]] const std::vector<std::string>& feature_names() const noexcept;

  [[nodiscard]] std::span<const VoiceState> voices() const noexcept;
  [[nodiscard]] std::span<const FieldState> fields() const noexcept;
  [[nodiscard]] const Health& health() const noexcept;
  // Messages of events reported once each (the first NaN of a mapping, ...), cleared by the call.
  [[nodiscard]] std::vector<std::string> take_reports();

  struct Impl;

 private:
  explicit Scene(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace versor::scene
