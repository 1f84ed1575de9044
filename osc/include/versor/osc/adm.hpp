// ADM-OSC (the object-audio convention of spatial-audio tools, immersive-audio-live/ADM-OSC v1.0): an
// object k at /adm/obj/k/{xyz,aed,azim,elev,dist,x,y,z,gain,mute,w}, bound to an entity of the Scene.
//
// Frames. ADM-OSC's cartesian cube is x right, y front, z up, each in [−1, 1]; its polar form is
// azimuth a ∈ [−180, 180]° (0 ahead, positive to the left), elevation e ∈ [−90, 90]° and a normalised
// distance d ∈ [0, 1], with (ITU-R BS.2127 §6.8)
//     x = −d cos e sin a,   y = d cos e cos a,   z = d sin e.
// The engine's axes are x right, y up, −z ahead (docs/algebra.md); the audio's ADM frame
// (audio/coords.hpp) is x front, y left, z up. So ADM-OSC (x, y, z) is the audio frame's (y, −x, z), and
// the engine's point is R · adm_to_engine(y, −x, z) = R · (x, z, −y): R, the patch's [osc] adm_range in
// metres, is what 1 means (the cube's face, the unit sphere).
//
// Binding (the patch's [osc] table, which the loader keeps for the control surface):
//     [osc]
//     adm_range = 10                       # m (default 10)
//     [[osc.adm]]
//     object = 1
//     entity = "ball"
// Without [[osc.adm]], objects 1 … n are the sounding entities (those carrying a voice) in the order of
// their first voice. An object's position is its entity's placement in its parent's axes (the room, as
// /scene/<entity>/position); gain, mute and w (width) act on the voices it carries.
//
//     auto b = versor::osc::adm_bindings(scene.patch());         // objects, range, errors
//     versor::cga::Vec p = versor::osc::adm_xyz_to_engine(0, 1, 0, 10);   // (0, 0, −10): ahead
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>
#include <versor/cga.hpp>
#include <versor/scene/scene.hpp>

#include "versor/osc/commands.hpp"
#include "versor/osc/space.hpp"

namespace versor::osc {

// The parameters of an object, as Node::part.
enum class AdmPart : int { xyz, aed, azim, elev, dist, x, y, z, gain, mute, w };

struct AdmObject {
  int object = 0;  // 1, 2, ...
  std::string entity;
};
struct AdmBindings {
  std::vector<AdmObject> objects;
  double range = 10;                // m: ADM-OSC's 1
  std::vector<std::string> errors;  // "file:line: what" for each bad key of [osc]
};
// The patch's binding (parsed once per [osc] text, per thread).
[[nodiscard]] const AdmBindings& adm_bindings(const scene::Patch& patch);

// ADM-OSC's cartesian (x, y, z) and polar (a°, e°, d) to the engine's point, range R metres; and back.
[[nodiscard]] cga::Vec adm_xyz_to_engine(double x, double y, double z, double range);
[[nodiscard]] cga::Vec adm_aed_to_engine(double azimuth, double elevation, double distance, double range);
[[nodiscard]] std::array<double, 3> engine_to_adm_xyz(const cga::Vec& p, double range);
[[nodiscard]] std::array<double, 3> engine_to_adm_aed(const cga::Vec& p, double range);

// The address space's part: every bound object's nodes (Action::adm, index the entity, part the parameter).
void add_adm_nodes(const scene::Scene& scene, std::vector<Node>& nodes);
// Render thread: applies an accepted /adm command to the Scene; false (and why) when the Scene refuses.
bool adm_apply(scene::Scene& scene, const Command& c, std::string& why);
// A node's value now (what /get reads).
[[nodiscard]] std::vector<double> adm_read(const Node& n, const scene::Scene& scene);

// --adm-out HOST:PORT: every frame, a bundle of /adm/obj/k/aed and /adm/obj/k/xyz for every bound object as
// the listener hears it (its azimuth, elevation and distance features; distance and the cube clamped to 1),
// so that another renderer follows the Scene. Render thread; UDP.
class AdmSender {
 public:
  // target "HOST:PORT" (an IPv4 address or a name); throws std::runtime_error when it cannot be resolved.
  explicit AdmSender(const std::string& target);
  ~AdmSender();
  AdmSender(const AdmSender&) = delete;
  AdmSender& operator=(const AdmSender&) = delete;
  void send(const scene::Scene& scene);
  [[nodiscard]] std::uint64_t sent() const noexcept { return sent_; }
  // The bundle it sends for the Scene now (tests).
  [[nodiscard]] static std::string packet(const scene::Scene& scene);

 private:
  int fd_ = -1;
  std::uint64_t sent_ = 0;
};

}  // namespace versor::osc
