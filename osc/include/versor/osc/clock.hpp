// Timetags → the audio clock. A bundle's NTP timetag τ (2⁻³² s units) becomes the sample
//     n(τ) = n₀ + round((τ − τ₀) · sr / 2³²)
// for a reference pair (τ₀, n₀). Offline the pair is fixed (τ₀ is sample n₀ = 0, so a score's times land
// on exact samples: a τ written as round(n · 2³² / sr) comes back as n). Live, the OSC thread observes
// the engine's clock (the sample count at the start of the next block to render) against the wall
// clock and keeps the largest n − sr·τ seen, which is where the next block starts when the audio thread
// is on time; it decays by 1 sample per second so that a drifting sound card's clock is followed.
//
//     auto clock = versor::osc::AudioClock::fixed(versor::osc::AudioClock::ntp_now(), 48000);
//     std::int64_t n = clock.sample(tag);
#pragma once

#include <cstdint>

#include "versor/osc/packet.hpp"

namespace versor::osc {

class AudioClock {
 public:
  AudioClock() = default;
  // τ₀ is sample n₀ for ever (offline, and tests).
  [[nodiscard]] static AudioClock fixed(Timetag origin, int sample_rate, std::int64_t origin_sample = 0) noexcept;
  // Live: the clock follows observe().
  [[nodiscard]] static AudioClock live(int sample_rate) noexcept;

  // The engine's sample count `now` seen at wall time `wall` (live clocks only).
  void observe(std::int64_t now, Timetag wall) noexcept;
  [[nodiscard]] std::int64_t sample(Timetag t) const noexcept;
  // The timetag of sample n (the inverse, rounded to the nearest 2⁻³² s).
  [[nodiscard]] Timetag timetag(std::int64_t n) const noexcept;
  [[nodiscard]] bool ready() const noexcept { return ready_; }
  [[nodiscard]] int sample_rate() const noexcept { return rate_; }

  // The system clock as an NTP timetag.
  [[nodiscard]] static Timetag ntp_now() noexcept;

 private:
  int rate_ = 48000;
  Timetag origin_ = 0;
  std::int64_t origin_sample_ = 0;
  bool live_ = false, ready_ = false;
  Timetag last_wall_ = 0;
  std::uint64_t decay_ = 0;  // wall time not yet decayed, 2⁻³² s
};

}  // namespace versor::osc
