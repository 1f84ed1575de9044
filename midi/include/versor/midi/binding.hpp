// A [[midi]] binding at run time (docs/midi.md): which events it takes, and the value each gives. An
// event's raw value becomes u ∈ [0, 1], which the binding's Transfer (engine/scene's mapping.hpp, in = [0, 1])
// carries onto `out` along its curve:
//
//     cc, aftertouch, poly, program, note velocity   u = v / 127
//     cc14                                           u = w / 16383        (w = (msb << 7) | lsb)
//     bend                                           u = (1 + b) / 2,  b = (v − 8192) / 8192 below the
//                                                    centre, (v − 8192) / 8191 above: 0 → 0, 8192 → ½, 16383 → 1
//     notes                                          the frequency 440 · 2^((k − 69) / 12) Hz of note k
//                                                    (equal temperament, A4 = note 69), to `to` as it is
//
//     versor::midi::Event e{.kind = versor::midi::EventKind::bend, .value = 8192};
//     double u = versor::midi::unit_value(versor::scene::MidiSource::bend, e);   // 0.5
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <versor/scene/mapping.hpp>
#include <versor/scene/patch.hpp>

#include "versor/midi/event.hpp"

namespace versor::midi {

// Whether a binding listening to `source` (with its number) takes the event (channel and port aside).
[[nodiscard]] constexpr bool takes(scene::MidiSource source, int number, const Event& e) noexcept {
  using S = scene::MidiSource;
  switch (source) {
    case S::cc:
      return e.kind == EventKind::control && e.number == number;
    case S::cc14:
      return e.kind == EventKind::control && e.number < 64 && (e.number & 31) == number;
    case S::note:
      return (e.kind == EventKind::note_on || e.kind == EventKind::note_off) && e.number == number;
    case S::notes:
      return e.kind == EventKind::note_on || e.kind == EventKind::note_off;
    case S::bend:
      return e.kind == EventKind::bend;
    case S::aftertouch:
      return e.kind == EventKind::aftertouch;
    case S::poly:
      return e.kind == EventKind::poly && e.number == number;
    case S::program:
      return e.kind == EventKind::program;
  }
  return false;
}

// The event's value as u ∈ [0, 1] for a binding of `source` (the header's table); notes: the velocity's.
[[nodiscard]] constexpr double unit_value(scene::MidiSource source, const Event& e) noexcept {
  using S = scene::MidiSource;
  if (source == S::cc14) return e.wide / 16383.0;
  if (source == S::bend) {
    const int b = static_cast<int>(e.value) - 8192;
    return 0.5 * (1.0 + (b < 0 ? b / 8192.0 : b / 8191.0));
  }
  return e.value / 127.0;
}

// 440 · 2^((k − 69) / 12) Hz.
[[nodiscard]] inline double note_frequency(int note) noexcept { return 440.0 * std::exp2((note - 69) / 12.0); }

// One binding, resolved against a Scene's parameters: what the drain keeps per binding (no allocation
// when it runs).
struct Binding {
  scene::MidiSpec spec;       // as the patch gives it, its numbers evaluated by Scene::build
  int to = -1, gain = -1;     // parameter indices (gain: notes only; −1 none)
  std::uint32_t ports = ~0u;  // the input's ports it listens to (bit p: port p)
  scene::Transfer transfer;   // in = [0, 1], out, curve, exponent
  // The value each parameter is heading for, and its smoother (stepped once a frame while active).
  struct Target {
    double value = 0;
    bool active = false;
    scene::Smoothing smoothing;
  };
  Target pitch, level;                  // pitch: `to` of notes; level: `to` of the others, `gain` of notes
  std::array<std::uint8_t, 16> held{};  // notes: the notes held, the latest last
  int held_count = 0;
};

}  // namespace versor::midi
