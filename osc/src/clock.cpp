// Timetags → the audio clock (clock.hpp).
#include "versor/osc/clock.hpp"

#include <chrono>

namespace versor::osc {
namespace {
constexpr std::uint64_t seconds_1900_to_1970 = 2208988800ull;
}

AudioClock AudioClock::fixed(Timetag origin, int sample_rate, std::int64_t origin_sample) noexcept {
  AudioClock c;
  c.rate_ = sample_rate, c.origin_ = origin, c.origin_sample_ = origin_sample, c.ready_ = true;
  return c;
}

AudioClock AudioClock::live(int sample_rate) noexcept {
  AudioClock c;
  c.rate_ = sample_rate, c.live_ = true;
  return c;
}

std::int64_t AudioClock::sample(Timetag t) const noexcept {
  const __int128 d = static_cast<__int128>(t) - static_cast<__int128>(origin_);
  const __int128 scaled = d * rate_;
  // round to nearest, halves up, for either sign: ⌊x + ½⌋
  const __int128 q = (scaled + (static_cast<__int128>(1) << 31)) >> 32;
  return origin_sample_ + static_cast<std::int64_t>(q);
}

Timetag AudioClock::timetag(std::int64_t n) const noexcept {
  const __int128 d = static_cast<__int128>(n - origin_sample_) << 32;
  const __int128 q = d >= 0 ? (d + rate_ / 2) / rate_ : -((-d + rate_ / 2) / rate_);
  return static_cast<Timetag>(static_cast<__int128>(origin_) + q);
}

void AudioClock::observe(std::int64_t now, Timetag wall) noexcept {
  if (!live_) return;
  if (!ready_) {
    origin_ = wall, origin_sample_ = now, ready_ = true, last_wall_ = wall;
    return;
  }
  // decay: the reference sample falls by 1 per second of wall time since the last observation
  const __int128 elapsed = static_cast<__int128>(wall) - static_cast<__int128>(last_wall_);
  last_wall_ = wall;
  if (elapsed > 0) {
    decay_ += static_cast<std::uint64_t>(elapsed);
    origin_sample_ -= static_cast<std::int64_t>(decay_ >> 32);
    decay_ &= 0xffffffffull;
  }
  // the engine is ahead of where the pair says: move the pair up to it
  const std::int64_t predicted = sample(wall);
  if (now > predicted) origin_sample_ += now - predicted;
}

Timetag AudioClock::ntp_now() noexcept {
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  const std::uint64_t sec = static_cast<std::uint64_t>(ns / 1000000000) + seconds_1900_to_1970;
  const std::uint64_t frac = (static_cast<std::uint64_t>(ns % 1000000000) << 32) / 1000000000ull;
  return (sec << 32) | frac;
}

}  // namespace versor::osc
