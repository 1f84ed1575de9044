// The benchmark's scene, shared by audio_bench, scsynth_compare and the scsynth tests so all render
// the same thing (workload.hpp writes it for scsynth):
// voice v is a sine at 100 + 3.7 v Hz, −40 dB, on an orbit of radius r_v = 2 + 18 (v mod 97)/96 m
// at ω_v = 0.2 + 0.01 (v mod 31) rad/s from the angle φ_v = 0.37 v, in engine axes
//   p(t) = (r cos α, 0.5 sin α, r sin α),  α = ω t + φ,   v(t) = dp/dt,
// so distance, direction and radial speed change all the time (gains and delays move every sample).
// With a directivity a > 0 every source also spins about the vertical (engine y) at its orbit's rate,
// forward (sin α, 0, cos α), so its directional gain changes all the time too.
//
//   versor::scsynth::start_orbits(engine, 1024);                  // voices at sample 0
//   versor::audio::OfflineRenderer r(engine, 60.0);
//   r.render(frames, [&](std::int64_t, std::int64_t t) { versor::scsynth::publish_orbits(engine, 1024, t); }, sink);
#pragma once
#include <cmath>
#include <cstdint>
#include <versor/audio/engine.hpp>

namespace versor::scsynth {

struct Orbit {
  float radius, rate, phase, frequency, gain_db;
};

[[nodiscard]] inline Orbit orbit(int v) noexcept {
  return {2.0f + 18.0f * static_cast<float>(v % 97) / 96.0f, 0.2f + 0.01f * static_cast<float>(v % 31),
          0.37f * static_cast<float>(v), 100.0f + 3.7f * static_cast<float>(v), -40.0f};
}

// Starts `voices` voices at sample 0 (sines unless told), of directivity a (directivity.hpp; 0 omni).
inline void start_orbits(audio::Engine& e, int voices, float directivity = 0.0f,
                         audio::Waveform waveform = audio::Waveform::sine) {
  for (int v = 0; v < voices; ++v) {
    const Orbit o = orbit(v);
    audio::VoiceParams p{.waveform = waveform, .frequency = o.frequency, .gain_db = o.gain_db};
    (void)e.command_queue(0).try_enqueue(
        audio::Command::voice_on(static_cast<std::uint32_t>(v), 0, p, {0, 0, -1}, {.directivity = directivity}));
  }
}

// The snapshot of every orbit at sample t_end (the OfflineRenderer's frame callback); `spinning`
// fills in the orientations.
inline void publish_orbits(audio::Engine& e, int voices, std::int64_t t_end, bool spinning = false) {
  auto& f = e.snapshots().writer();
  const float t = static_cast<float>(t_end) / e.config().sample_rate;
  f.time = t_end;
  f.count = voices;
  for (int v = 0; v < voices; ++v) {
    const Orbit o = orbit(v);
    const float radius = o.radius, w = o.rate;
    const float c = std::cos(w * t + o.phase), s = std::sin(w * t + o.phase);
    f.sources[static_cast<std::size_t>(v)] = {.id = static_cast<std::uint32_t>(v),
                                              .position = {radius * c, 0.5f * s, radius * s},
                                              .velocity = {-radius * w * s, 0.5f * w * c, radius * w * c}};
    if (spinning) {  // R = exp(−α/2 e2·I3) = cos α/2 + sin α/2 e13: a turn by α about y
      const float half = 0.5f * (w * t + o.phase);
      f.sources[static_cast<std::size_t>(v)].orientation = audio::Rot(std::cos(half), 0.0f, std::sin(half), 0.0f);
    }
  }
  e.snapshots().publish();
}

}  // namespace versor::scsynth
