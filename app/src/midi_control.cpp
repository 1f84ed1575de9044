// `versor run`'s MIDI (midi_control.hpp).
#include "midi_control.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <versor/midi/input.hpp>
#include <versor/osc/packet.hpp>

namespace versor::app {

struct MidiControl::State {
  explicit State(osc::Outbox& o) : outbox(o) {}
  osc::Outbox& outbox;
  std::unique_ptr<midi::MidiInput> input;  // none until a port is asked for
  std::string armed;                       // the parameter learn is armed for
  osc::Peer peer = -1;                     // who armed it
};

MidiControl::MidiControl(osc::Outbox& outbox) : state_(std::make_unique<State>(outbox)) {}
MidiControl::~MidiControl() = default;

bool MidiControl::active() const noexcept { return state_->input && state_->input->port_count() > 0; }

std::vector<std::string> MidiControl::port_names() const {
  std::vector<std::string> out;
  if (state_->input)
    for (int p = 0; p < state_->input->port_count(); ++p) out.push_back(state_->input->port_name(p));
  return out;
}

std::string MidiControl::open(const scene::Scene& scene, const std::vector<std::string>& given, bool virtual_port,
                              std::vector<std::string>& warnings) {
  std::set<std::string> named;  // the patch's, each once
  for (const auto& m : scene.patch().midi)
    if (!m.port.empty()) named.insert(m.port);
  if (given.empty() && !virtual_port && named.empty()) {
    if (!scene.patch().midi.empty())
      warnings.push_back("the patch has [[midi]] bindings but no MIDI port is open (--midi-port, --midi-virtual)");
    return "";
  }
  state_->input = std::make_unique<midi::MidiInput>();
  midi::MidiInput& in = *state_->input;
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 6 && std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  };
  for (const auto& g : given) {
    const auto p = digits(g) ? in.open(std::stoi(g)) : in.open(g);
    if (!p) return "MIDI port " + g + ": " + p.error;
  }
  if (virtual_port)
    if (const auto p = in.open_virtual("control"); !p) return "a virtual MIDI port: " + p.error;
  for (const auto& n : named) {
    bool open = false;  // a port already opened by --midi-port serves the bindings that name it
    for (int p = 0; p < in.port_count(); ++p) open = open || in.port_name(p).find(n) != std::string::npos;
    if (open) continue;
    if (const auto p = in.open(n); !p) warnings.push_back("MIDI port '" + n + "' (named by the patch): " + p.error);
  }
  in.bind(scene);
  return "";
}

void MidiControl::bind(const scene::Scene& scene) {
  if (state_->input) state_->input->bind(scene);
}

void MidiControl::apply(scene::Scene& scene) {
  if (!state_->input) return;
  midi::MidiInput& in = *state_->input;
  in.apply(scene);
  if (state_->armed.empty() || in.learning()) return;
  // the learn completed this frame: tell who armed it what was bound (and why it was not written, if so)
  for (const auto& l : in.take_learned()) {
    if (state_->peer < 0) continue;
    osc::Writer w("/midi/learned");
    w.s(state_->armed).s(l.toml);
    if (!l.error.empty()) w.s("not written: " + l.error);
    state_->outbox.push({state_->peer, w.bytes(), false});
  }
  state_->armed.clear();
  state_->peer = -1;
}

std::string MidiControl::learn(const std::string& parameter, osc::Peer peer, const scene::Scene& scene) {
  if (!active()) return "no MIDI port is open (--midi-port, --midi-virtual, or a [[midi]] port)";
  std::string error;
  if (!state_->input->learn(parameter, scene, &error)) return error;
  state_->armed = parameter;
  state_->peer = peer;
  return "";
}

}  // namespace versor::app
