// The address space: one tree of OSC addresses built from a loaded Scene, each node with the types it
// takes, its ranges, unit, description, and a way to read its current value from the Scene. Rebuilt
// after every reload with a new version number, so that a command validated against an older tree is
// recognised (and refused as stale) after the swap. docs/osc.md is generated from the tree of a known
// patch (tests/osc check it).
//
// The scheme (docs/osc.md): /scene/<entity>/{pose,position,orientation,twist,spin,move,boost} by
// components, and every parameter <entity>.<a>.<b> of the Scene's ParamTable at /scene/<entity>/<a>/<b>;
// /voice/<voice>/<parameter>; /output/gain_db; /mapping/<k>/{in,out,curve,exponent,clamp,smooth,from,to};
// /entity/{new,remove}; /patch/{reload,load}; /record/{start,stop}; /transport/{play,stop,seek}; and the
// server's own /status, /sync, /notify, /get; ADM-OSC's /adm/obj/<k>/... (adm.hpp); the navigation's
// /mx ... /halt and the hub's /handshake, /handshake/bye (devices.hpp).
//
//     auto space = versor::osc::build_space(scene, sound.ids(), 1);
//     const versor::osc::Node* n = space.find("/voice/tone/frequency");
//     auto value = space.read(*n, scene);      // {440}
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>
#include <versor/scene/scene.hpp>

namespace versor::osc {

enum class Action : std::uint8_t {
  param,  // a parameter of the Scene's ParamTable
  pose,
  position,
  orientation,
  twist,
  spin,
  move,
  boost,  // an entity's placement and generators
  mapping_in,
  mapping_out,
  mapping_curve,
  mapping_exponent,
  mapping_clamp,
  mapping_smooth,
  mapping_from,
  mapping_to,
  entity_new,
  entity_remove,
  patch_reload,
  patch_load,
  record_start,
  record_stop,
  transport_play,
  transport_stop,
  transport_seek,
  status,
  sync,
  notify,
  get,
  adm,             // an ADM-OSC object's position, gain, mute or width (adm.hpp)
  navigate,        // the device server's navigation vocabulary (devices.hpp)
  handshake,       // a controller app registering with this server as its hub (devices.hpp)
  handshake_bye,   // and unregistering
  midi_learn,      // arms MIDI learn for a parameter (the host's MIDI input)
  transport_load,  // a score for the transport (transport.hpp)
  record_score_start,
  record_score_stop,  // the session written as a score
  bind                // a surface's own address bound to nodes of the tree (bind.hpp)
};

enum class Access : std::uint8_t { read = 1, write = 2, read_write = 3 };

struct Node {
  std::string address;
  // The argument lists it accepts, by type tag: f a number (i h f d accepted), i an integer (i h, or an
  // integral f d), T a truth (T F, or an integer 0/1), s a string (s S). "" takes no arguments.
  std::vector<std::string> signatures;
  std::string value_types;                        // what its value reads back as ("" when it has none)
  std::vector<std::pair<double, double>> ranges;  // per numeric argument of the longest signature
  std::string unit, description;
  Action action = Action::param;
  Access access = Access::read_write;
  int index = -1;  // the entity, parameter or mapping it acts on
  int voice = -1;  // a voice's parameter: the voice, the engine's source id and parameter
  std::uint32_t source = 0;
  std::uint8_t audio_param = 0;  // audio::VoiceParam, or audio::SourceParam (≥ 200)
  bool output_gain = false;      // the engine hears this value plus output.gain_db
  int part = 0;                  // ADM: the parameter (adm.hpp); navigation: the command (devices.hpp)
  // a binding (bind.hpp): argument k mapped from bound_in onto bound_out[k] and applied to node targets[k]
  std::vector<std::string> bound_to;
  std::vector<int> targets;  // bound_to's nodes, found by the AddressSpace
  std::pair<double, double> bound_in{0, 1};
  std::vector<std::pair<double, double>> bound_out;
};

// A node's current value: numbers (written with value_types' tags) and the text of an 's'.
struct Value {
  std::vector<double> numbers;
  std::string text;
};

class Writer;
// Appends the value to an OSC message by the node's value types: a string for 's', an integer (rounded)
// for 'i', a boolean for 'T', a float otherwise; a missing number is 0. (/get.reply, LISTEN, the hub's listing.)
void append_value(Writer& w, const Node& n, const Value& v);
// A number as replies and messages write it: printf's %g (0.5, 440, 1e+06).
[[nodiscard]] std::string number_text(double x);

class AddressSpace {
 public:
  AddressSpace() = default;
  AddressSpace(std::vector<Node> nodes, std::uint32_t version, std::vector<std::string> errors = {});

  [[nodiscard]] std::uint32_t version() const noexcept { return version_; }
  // What the patch asked of the tree that it could not have (its [[osc.bind]] in error), where and why.
  [[nodiscard]] const std::vector<std::string>& errors() const noexcept { return errors_; }
  [[nodiscard]] const std::vector<Node>& nodes() const noexcept { return nodes_; }
  [[nodiscard]] const Node& operator[](int i) const noexcept { return nodes_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] int size() const noexcept { return static_cast<int>(nodes_.size()); }
  // The node at exactly this address (-1 when none).
  [[nodiscard]] int find(std::string_view address) const;
  // Every node an OSC address pattern matches (* ? [..] {..}, liblo's lo_pattern_match), in order.
  void match(std::string_view pattern, std::vector<int>& out) const;
  // The known address nearest to `address` (edit distance), for a /fail's hint.
  [[nodiscard]] std::string nearest(std::string_view address) const;
  // Its value now, read from the Scene the tree was built from (or one that adopted it).
  [[nodiscard]] Value read(const Node& n, const scene::Scene& s) const;

 private:
  std::vector<Node> nodes_;
  std::unordered_map<std::string, int> index_;
  std::uint32_t version_ = 0;
  std::vector<std::string> errors_;
};

// True when an address holds OSC pattern characters.
[[nodiscard]] bool is_pattern(std::string_view address) noexcept;

// The tree of `scene`; voice_ids[v] is voice v's source id in the audio engine (SceneSound::ids()).
[[nodiscard]] AddressSpace build_space(const scene::Scene& scene, std::span<const std::uint32_t> voice_ids,
                                       std::uint32_t version);

// The tree as Markdown (one table: address, types, range, unit, access, value, description), the
// generated part of docs/osc.md.
[[nodiscard]] std::string markdown(const AddressSpace& space, const scene::Scene& scene);

}  // namespace versor::osc
