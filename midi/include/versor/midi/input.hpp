// MIDI input (docs/midi.md): ports opened through RtMidi (ALSA sequencer or JACK), each delivering on its
// own thread (RtMidi's callback) into a decoder (decoder.hpp) and a wait-free SPSC ring of events
// (audio/spsc_ring.hpp: a full ring drops the event and counts it, never blocks); once a frame, on the render
// thread and before Scene::step, apply() drains every ring and sends each event to the [[midi]]
// bindings that take it (binding.hpp): value u → the binding's Transfer → the parameter, through its
// smoother, s ← s + (1 − e^(−Δt/τ)) (y − s), Δt = 1/fps, stepped once a frame from the parameter's
// value when the event came. apply() allocates nothing, but on the frame a learn completes.
//
// MIDI learn: learn("tone.frequency") arms a parameter; the next controller, note, bend, aftertouch or
// program change that comes in is bound to it — live from that frame, and appended to the patch file
// as a [[midi]] table (the rest of the file kept byte for byte), so the hot reload that follows
// rebuilds it from the file.
//
// Every member is called on the render thread (the control surface's commands are applied there, between
// steps, as the Scene's control API is); counts() may be called from any thread once the ports are open.
//
//     versor::midi::MidiInput midi({.api = versor::midi::Api::jack});
//     if (auto p = midi.open("nanoKONTROL"); !p) std::cerr << p.error << '\n';
//     midi.bind(scene);                        // after every build or hot reload
//     // every frame: midi.apply(scene); scene.step();
//     midi.learn("ball.twist.speed", scene);   // from OSC /midi/learn
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>
#include <versor/scene/scene.hpp>

#include "versor/midi/binding.hpp"
#include "versor/midi/decoder.hpp"
#include "versor/midi/event.hpp"

namespace versor::midi {

// The MIDI system to use: ALSA's sequencer or JACK's MIDI ports; any: ALSA when it can be opened, else JACK.
enum class Api : std::uint8_t { any, alsa, jack };

// A port another program offers (a controller, a keyboard, another program's output), to open by index or name.
struct PortInfo {
  int index = 0;
  std::string name;
};
// The ports of the system (empty, and `error` said, when it cannot be opened).
[[nodiscard]] std::vector<PortInfo> list_ports(Api api = Api::any, std::string* error = nullptr);

// What came in and what became of it, summed over the ports.
struct Counts {
  std::uint64_t received = 0;   // channel messages decoded
  std::uint64_t applied = 0;    // of those, taken by at least one binding (or by learn)
  std::uint64_t unbound = 0;    // taken by none
  std::uint64_t dropped = 0;    // lost to a full ring
  std::uint64_t sysex = 0;      // system exclusive messages, ignored
  std::uint64_t realtime = 0;   // clock and the other real-time bytes, ignored
  std::uint64_t system = 0;     // system common messages, ignored
  std::uint64_t truncated = 0;  // messages cut short
  std::uint64_t stray = 0;      // data bytes with no status
  std::uint64_t learned = 0;    // bindings made by learn
};

// What a completed learn made.
struct Learned {
  std::string toml;   // the [[midi]] table, as appended
  std::string file;   // the patch file it was appended to (empty: not written)
  std::string error;  // why it was not written (no patch file, the file refused, ...)
};

class MidiInput {
 public:
  struct Options {
    Api api = Api::any;
    std::string client = "versor";  // the client's name (JACK: its ports are client:port)
    std::size_t queue = 1024;       // events per port between two frames
  };
  // Opened ports: the index among this input's ports, the port's name, or why it failed.
  struct Opened {
    int port = -1;
    std::string name, error;
    [[nodiscard]] explicit operator bool() const noexcept { return port >= 0; }
  };

  MidiInput();
  explicit MidiInput(Options options);
  ~MidiInput();
  MidiInput(const MidiInput&) = delete;
  MidiInput& operator=(const MidiInput&) = delete;

  // A system port whose name holds `name` (any case), the first of list_ports() that does; or by index.
  [[nodiscard]] Opened open(std::string_view name);
  [[nodiscard]] Opened open(int index);
  // A port of our own that other programs connect to (ALSA: a virtual port; JACK: client:name).
  [[nodiscard]] Opened open_virtual(std::string_view name);
  // A port fed by the program itself rather than RtMidi (MIDI bytes arriving another way: over the
  // network, from a file, a benchmark): feed() is its callback, called from one thread at a time.
  [[nodiscard]] Opened open_feed(std::string_view name);
  void feed(int port, std::span<const std::uint8_t> bytes) noexcept;
  [[nodiscard]] int port_count() const noexcept;
  [[nodiscard]] const std::string& port_name(int port) const noexcept;

  // The bindings of the scene's patch (Scene::build has checked their parameters); a binding that was
  // bound before (the same from, channel, port and to) keeps its smoothing. Call after every build and
  // every hot reload (swap_in), before the next apply.
  void bind(const scene::Scene& scene);
  [[nodiscard]] int binding_count() const noexcept { return static_cast<int>(bindings_.size()); }
  [[nodiscard]] const Binding& binding(int k) const noexcept { return bindings_[static_cast<std::size_t>(k)]; }

  // Drains every port and sets the bound parameters; once a frame, before scene.step().
  void apply(scene::Scene& scene);

  // Arms learn for a parameter of the scene (false, and `error` said, for an unknown one); the next
  // event a binding could take binds it. Arming again replaces the parameter; cancel_learn disarms.
  [[nodiscard]] bool learn(std::string_view parameter, const scene::Scene& scene, std::string* error = nullptr);
  void cancel_learn() noexcept { learning_ = -1; }
  [[nodiscard]] bool learning() const noexcept { return learning_ >= 0; }
  // The learns completed since the last call.
  [[nodiscard]] std::vector<Learned> take_learned();

  [[nodiscard]] Counts counts() const noexcept;

  struct Port;

 private:
  Opened add_port(std::string_view name, int index, bool virtual_port, bool fed = false);
  void take(Binding& b, const Event& e, const scene::ParamTable& params) noexcept;
  void finish_learn(scene::Scene& scene);
  void match_ports(Binding& b) const;

  Options options_;
  std::vector<std::unique_ptr<Port>> ports_;
  std::vector<Binding> bindings_;
  int learning_ = -1;  // the parameter armed, −1 none
  struct Candidate {
    Event event;
    bool wide = false;  // a CC 0–31 followed by its LSB: a 14-bit pair
    bool found = false;
  } candidate_;
  std::vector<Learned> learned_;
  std::atomic<std::uint64_t> applied_{0}, unbound_{0}, learned_count_{0};
};

}  // namespace versor::midi
