// The Scene's state (private): entities with their generators and payloads, voices, mappings, the
// names offered to expressions. scene_build.cpp makes it from a Patch, scene_step.cpp advances it.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>
#include <versor/runtime/functions.hpp>
#include <versor/sim/chain.hpp>
#include <versor/sim/hyper_fluid.hpp>
#include <versor/sim/stable_fluid.hpp>

#include "expressions.hpp"
#include "versor/scene/mapping.hpp"
#include "versor/scene/scene.hpp"

namespace versor::scene {

// A generator's direction, fixed by the patch; its magnitude is a parameter.
struct TwistGenerator {
  cga::Vec axis{0, 1, 0}, through{0, 0, 0};
  int speed = -1, pitch = -1, damping = -1;  // parameter indices
};
struct AxisGenerator {  // spin (axis), move (direction), boost (direction)
  cga::Vec direction{0, 1, 0};
  int amount = -1, damping = -1;
};
struct Keyframes {
  std::vector<double> times;
  std::vector<cga::Dll> twists;
  Interpolation interpolation = Interpolation::cubic;
  bool loop = false;
  [[nodiscard]] bool empty() const noexcept { return twists.empty(); }
};

struct Force {
  cga::Vec position{0, 0, 0}, vector{0, 0, 0};
  double radius = 0.25;
  int expression = -1;  // re-evaluated every frame when ≥ 0 (a Vec)
};

struct FieldPayload {
  std::unique_ptr<sim::Fluid<cgaf::Vec>> fluid;
  std::unique_ptr<sim::HyperFluid<float>> hyper;
  std::vector<Force> forces;
  int gain = -1;  // parameter: the forces' gain
};

struct ChainPayload {
  std::unique_ptr<sim::Chain<double>> chain;
  int target = -1;               // expression (Vec or Pnt)
  std::vector<cga::Vec> joints;  // world positions of joints 0 … n (n: the end)
};

struct MeshPayload {
  MeshShape shape = MeshShape::grid;
  int rows = 0, columns = 0;
  std::vector<cga::Vec> rest, vertices;  // in the entity's axes; current world positions
  int field = -1;                        // entity index of the field that warps it, or −1
};

struct Entity {
  EntityState state;
  int parent = -1, carrier = -1;
  std::vector<int> children;
  Even rest = identity();       // M₀, the placement the patch gives
  Even generated = identity();  // every generator's motion so far (applied on the left of the placement)
  Even placed = identity();     // keyframes(t) · rest
  Even local = identity();      // generated · placed, in the parent's axes
  TwistGenerator twist;
  AxisGenerator spin, move, boost;
  int scale = -1, scale_damping = -1;
  Keyframes keyframes;
  cga::Dll current_twist{};  // the keyframed twist L(t), or the twist rate
  // previous frame, for velocities
  cga::Vec previous_position{0, 0, 0};
  cga::Rot previous_rotation{1, 0, 0, 0};
  double angular_speed = 0;
  // element
  int element = -1;              // expression of its shape X₀
  bool element_dynamic = false;  // it reads names (re-evaluated every frame)
  rt::Value shape0, shape;
  // payloads
  FieldPayload field;
  ChainPayload chain;
  MeshPayload mesh;
  // picture parameters
  int color = -1, alpha = -1, line_width = -1, visible = -1;
  // names offered to expressions: the entity's value, its features, position, velocity, motor
  int name_value = -1, name_position = -1, name_velocity = -1, name_motor = -1;
  int name_features = -1;  // first of feature_count
  bool finite = true;      // its last placement was finite (a NaN is reported once per entity)
};

// A voice's parameters (indices into the table); its state is Impl::voices[i].
struct VoiceControls {
  int frequency = -1, gain_db = -1, fm_index = -1, fm_ratio = -1, glide = -1, spread = -1, directivity = -1;
  cga::Vec previous_joint{0, 0, 0};  // for a voice on a chain's joint: its position last frame
};

// What a step reads of a mapping, kept small so that a thousand of them stay in cache; its spec is
// Impl::patch.mappings at the same index.
struct Mapping {
  int expression = -1;  // its `from`
  int direct = -1;      // the feature index when `from` is one feature (no evaluation)
  int target = -1;      // parameter index
  Transfer transfer;
  Smoothing smoothing;
  bool reported = false;  // its first NaN was reported
};

struct Scene::Impl {
  Patch patch;
  double fps = 60, dt = 1.0 / 60;
  std::int64_t frame = 0;
  std::mt19937_64 random;
  std::vector<Entity> entities;  // 0 is the listener; parents before children
  std::vector<int> order;        // stepping order (parents first)
  std::vector<VoiceState> voices;
  std::vector<VoiceControls> voice_controls;
  std::vector<FieldState> fields;
  std::vector<std::array<int, 2>> field_controls;  // per field: its gain_db and rapidity parameters
  std::vector<Mapping> mappings;
  ParamTable params;
  std::vector<std::string> feature_names;
  std::vector<double> features;
  rt::FunctionSet functions;                        // the language's, and the Scene's own (scene_functions.cpp)
  cga::Mot listener_motor{1, 0, 0, 0, 0, 0, 0, 0};  // read by azimuth(p) and the like
  detail::Expressions expressions;
  int name_t = -1;
  int output_gain = -1;
  Health health;
  std::vector<std::string> reports;

  void report_once(bool& flag, std::string message);
};

// Adds the Scene's functions to s.functions: azimuth(p), elevation(p), distance(p) seen from the listener,
// meets(a, b) and meet_size(a, b) of two rounds.
void add_scene_functions(Scene::Impl& s);

}  // namespace versor::scene
