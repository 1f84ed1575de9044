// `versor run`'s MIDI (docs/midi.md, docs/osc.md): the ports the patch's [[midi]] bindings name, and those of
// --midi-port NAME|INDEX and --midi-virtual, opened through RtMidi; the bindings made at the start and at
// every scene swap (hot reload); applied on the render thread before every step; /midi/learn arms learn for
// a peer, who is told `/midi/learned <parameter> <binding>` when a control is moved (the binding appended
// to the patch file by the library, whose hot reload then rebuilds it).
//
//     MidiControl midi(outbox);
//     if (auto e = midi.open(scene, {"nanoKONTROL"}, true); !e.empty()) { /* exit 1 */ }
//     session.on_scene = [&](auto& s) { midi.bind(s); };   session.before_step = [&](auto& s) { midi.apply(s); };
#pragma once

#include <memory>
#include <string>
#include <vector>
#include <versor/osc/commands.hpp>
#include <versor/scene/scene.hpp>

namespace versor::app {

class MidiControl {
 public:
  explicit MidiControl(osc::Outbox& outbox);
  ~MidiControl();
  // Opens the ports (given: names or indices, which must open; the patch's: warned about in `warnings`)
  // and binds the scene; "" or the first port given that failed.
  [[nodiscard]] std::string open(const scene::Scene& scene, const std::vector<std::string>& given, bool virtual_port,
                                 std::vector<std::string>& warnings);
  [[nodiscard]] bool active() const noexcept;
  [[nodiscard]] std::vector<std::string> port_names() const;
  // Render thread.
  void bind(const scene::Scene& scene);
  void apply(scene::Scene& scene);
  [[nodiscard]] std::string learn(const std::string& parameter, osc::Peer peer, const scene::Scene& scene);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace versor::app
