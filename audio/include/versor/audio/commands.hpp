// Commands to the audio thread, each at an exact sample time, through wait-free single-producer/
// single-consumer queues (spsc_ring.hpp: storage reserved up front; try_enqueue never allocates and
// fails when full). One queue per producer thread (OSC, MIDI, the engine).
// No member depends on build flags (NDEBUG and the like), so a program built with other flags than
// the library sees the same layout (docs/style.md: public headers expose no such type).
//
//   versor::audio::CommandQueue q(1024);
//   q.try_enqueue(versor::audio::Command::voice_on(7, t, {.frequency = 220}));
//   versor::audio::Command c;
//   while (q.try_dequeue(c)) { /* audio thread */ }
#pragma once
#include <cstddef>
#include <cstdint>
#include <versor/audio/coords.hpp>
#include <versor/audio/spsc_ring.hpp>
#include <versor/audio/voice.hpp>

namespace versor::audio {

struct SourceParams {
  float spread = 0.0f;  // 0 point source … 1 everywhere
  bool air_absorption = false;
  float directivity = 0.0f;  // a of (1 − a) + a cos θ (directivity.hpp): 0 omni, 0.5 cardioid, 1 figure-8
};

enum class SourceParam : std::uint8_t { spread = 200, directivity = 201 };  // beyond VoiceParam's values

struct Command {
  enum class Kind : std::uint8_t { voice_on, voice_off, set, fade };
  Kind kind = Kind::set;
  std::uint32_t id = 0;    // the source
  std::int64_t time = 0;   // sample time; earlier than now means "at the start of the next block"
  std::uint8_t param = 0;  // a VoiceParam or SourceParam
  float value = 0.0f;
  float duration = 0.0f;  // s (fade)
  VoiceParams voice{};
  SourceParams source{};
  Vec position{};  // engine axes; used until the first snapshot names this source

  [[nodiscard]] static Command voice_on(std::uint32_t id, std::int64_t t, const VoiceParams& v,
                                        Vec position = Vec(0, 0, -1), SourceParams s = {}) noexcept {
    Command c;
    c.kind = Kind::voice_on, c.id = id, c.time = t, c.voice = v, c.position = position, c.source = s;
    return c;
  }
  [[nodiscard]] static Command voice_off(std::uint32_t id, std::int64_t t) noexcept {
    Command c;
    c.kind = Kind::voice_off, c.id = id, c.time = t;
    return c;
  }
  [[nodiscard]] static Command set(std::uint32_t id, std::int64_t t, VoiceParam p, float v) noexcept {
    Command c;
    c.kind = Kind::set, c.id = id, c.time = t, c.param = static_cast<std::uint8_t>(p), c.value = v;
    return c;
  }
  [[nodiscard]] static Command set_spread(std::uint32_t id, std::int64_t t, float v) noexcept {
    Command c;
    c.kind = Kind::set, c.id = id, c.time = t, c.param = static_cast<std::uint8_t>(SourceParam::spread), c.value = v;
    return c;
  }
  // An equal-power fade of the voice, from sample t, to target 0 (silent) or 1 (full) over `seconds`:
  // amplitude sin(π/2 · u) rising, cos(π/2 · u) falling, u = (time − t)/seconds (voice.hpp); a fade
  // begun mid-way continues along the curve. For a hot reload: fade the old voice to 0 and release
  // it when the fade is over; start the new one with VoiceParams::fade_in (or fade(id, t, 0, 0) then
  // fade(id, t, 1, seconds)) — 50 ms is typical.
  [[nodiscard]] static Command fade(std::uint32_t id, std::int64_t t, float target, float seconds) noexcept {
    Command c;
    c.kind = Kind::fade, c.id = id, c.time = t, c.value = target, c.duration = seconds;
    return c;
  }
  // a ∈ [0, 1] (clamped), see directivity.hpp; the source's orientation comes with the snapshots.
  [[nodiscard]] static Command set_directivity(std::uint32_t id, std::int64_t t, float a) noexcept {
    Command c;
    c.kind = Kind::set, c.id = id, c.time = t, c.param = static_cast<std::uint8_t>(SourceParam::directivity),
    c.value = a;
    return c;
  }
};

// The engine's command queue: the control threads enqueue, the audio thread peeks, pops, dequeues.
using CommandQueue = SpscRing<Command>;

// The queue's size as the library was compiled: a program built with other flags can compare it with
// its own sizeof(CommandQueue) (tests/audio/consumer_main.cpp does).
[[nodiscard]] std::size_t command_queue_size_in_library() noexcept;

}  // namespace versor::audio
