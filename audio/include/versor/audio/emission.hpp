// Retarded-time evaluation of a sine voice, the delay line's exact and memory-light alternative.
// A sine emitted as A(t) sin 2πφ(t) is heard at time t as A(t - τ) sin 2πφ(t - τ). Each block the
// voice emits is kept as its formula instead of its samples — phase φ0, increment i0 and its slope
// di (φ(o) = φ0 + i0 o + ½ di o(o-1) at offset o, as the oscillator computes it), amplitude
// A(o) = a0 + da o, and while the voice fades, the fade sin(π/2 · w(o)), w(o) = w0 + dw o until
// it lands on w_end at o = w_left (voice.hpp) — and the heard sample is the formula evaluated at
// the fractional emission time: no interpolation error, and 56 bytes per block instead of 4 per
// sample (with a thousand voices, the delay lines' memory traffic is what costs). Runs of output
// samples that fall in one emitted block are found analytically,
// and evaluated with the vectorised sine (audio/src/emission_render.cpp, compiled per instruction set).
//
//   versor::audio::EmissionHistory h;
//   h.init(max_delay_samples, 128);
//   h.push({t, n, phase, inc0, dinc, a0, da});       // each emitted block
//   h.render(out, t_now, n, tau0, tau1);             // heard block, delay from tau0 to tau1
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

namespace versor::audio {

struct EmittedBlock {
  std::int64_t start = 0;  // emission sample time of offset 0
  int length = 0;
  double phase = 0;  // turns, at offset 0
  float inc0 = 0, dinc = 0, amp0 = 0, damp = 0;
  float fade0 = 1, dfade = 0, fade_end = 1, fade_left = 0;  // w(o) = o < fade_left ? fade0 + dfade o : fade_end
};

class EmissionHistory {
 public:
  void init(int max_delay_samples, int block) {
    records_.assign(static_cast<std::size_t>(4 * (max_delay_samples / std::max(block, 1)) + 64), EmittedBlock{});
    max_delay_ = static_cast<float>(max_delay_samples);
    clear();
  }
  void clear() noexcept {
    count_ = 0;
    newest_ = -1;
    last_back_ = 0;
  }
  void push(const EmittedBlock& b) noexcept {
    newest_ = newest_ + 1 == static_cast<int>(records_.size()) ? 0 : newest_ + 1;
    records_[static_cast<std::size_t>(newest_)] = b;
    count_ = std::min(count_ + 1, static_cast<int>(records_.size()));
  }
  // out[i] = the emission at t - τ_i, t = now + i, τ_i = τ0 + (τ1 - τ0)(i+1)/n; silence before the
  // first pushed block (and past the newest, which cannot happen for τ ≥ 0 after a push for [now, now+n)).
  // True when every sample written is finite (checked as they are made, not in another pass). The loop
  // runs on the instruction set chosen at run time (ga::chosen_isa; audio/src/kernels.hpp).
  bool render(float* out, std::int64_t now, int n, float tau0, float tau1) const noexcept;

  // What the per-instruction-set loops read: the ring of records, and the search hint they move.
  [[nodiscard]] const EmittedBlock* ring() const noexcept { return records_.data(); }
  [[nodiscard]] int ring_size() const noexcept { return static_cast<int>(records_.size()); }
  [[nodiscard]] int count() const noexcept { return count_; }
  [[nodiscard]] int newest() const noexcept { return newest_; }
  [[nodiscard]] float max_delay() const noexcept { return max_delay_; }
  [[nodiscard]] int& search_hint() const noexcept { return last_back_; }

 private:
  std::vector<EmittedBlock> records_;
  int count_ = 0, newest_ = -1;
  mutable int last_back_ = 0;  // records back from the newest where the last render ended (a search hint)
  float max_delay_ = 0;
};

}  // namespace versor::audio
