// Retarded-time evaluation of a sine voice, the delay line's exact and memory-light alternative.
// A sine emitted as A(t) sin 2πφ(t) is heard at time t as A(t - τ) sin 2πφ(t - τ). Each block the
// voice emits is kept as its formula instead of its samples — phase φ0, increment i0 and its slope
// di (φ(o) = φ0 + i0 o + ½ di o(o-1) at offset o, as the oscillator computes it), amplitude
// A(o) = a0 + da o, and while the voice fades, the fade sin(π/2 · w(o)), w(o) = w0 + dw o until
// it lands on w_end at o = w_left (voice.hpp) — and the heard sample is the formula evaluated at
// the fractional emission time: no interpolation error, and 56 bytes per block instead of 4 per
// sample (with a thousand voices, the delay lines' memory traffic is what costs). Runs of output
// samples that fall in one emitted block are found analytically,
// and evaluated with the vectorised sine.
//
//   versor::audio::EmissionHistory h;
//   h.init(max_delay_samples, 128);
//   h.push({t, n, phase, inc0, dinc, a0, da});       // each emitted block
//   h.render(out, t_now, n, tau0, tau1);             // heard block, delay from tau0 to tau1
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>
#include <versor/audio/gain.hpp>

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
  // True when every sample written is finite (checked as they are made, not in another pass).
  bool render(float* __restrict out, std::int64_t now, int n, float tau0, float tau1) const noexcept {
    tau0 = std::clamp(tau0, 0.0f, max_delay_);
    tau1 = std::clamp(tau1, 0.0f, max_delay_);
    tau1 = std::clamp(tau1, tau0 - 0.9f * static_cast<float>(n), tau0 + 0.9f * static_cast<float>(n));
    const float dtau = (tau1 - tau0) / static_cast<float>(n), slope = 1.0f - dtau;
    // emission time of sample i: now + c + slope·i, c = -(τ0 + dτ)
    const float whole = std::floor(tau0 + dtau);
    const float frac = (tau0 + dtau) - whole;                          // c = -whole - frac
    const std::int64_t base = now - static_cast<std::int64_t>(whole);  // emission = base - frac + slope·i
    // Start from where the last block ended (one push ago), not from the newest record: with a
    // delay of d samples the record sought is d/B records back.
    const int size = static_cast<int>(records_.size());
    int seen = std::clamp(last_back_ + 1, 0, std::max(count_ - 1, 0));
    int r = newest_ - seen < 0 ? newest_ - seen + size : newest_ - seen;  // (a ring: no division)
    while (seen > 0) {
      const int next = r + 1 == size ? 0 : r + 1;
      if (static_cast<float>(records_[static_cast<std::size_t>(next)].start - base) > -frac) break;
      r = next;
      --seen;
    }
    int i = 0, bad = 0;  // x - x is 0 for every finite x, NaN for NaN and ±inf
    while (i < n) {
      if (count_ == 0) {
        std::fill(out + i, out + n, 0.0f);
        return true;
      }
      // the record holding emission time e_i (walk back from the newest)
      const float e_rel_i = -frac + slope * static_cast<float>(i);  // e_i - base
      const EmittedBlock* b = &records_[static_cast<std::size_t>(r)];
      while (static_cast<float>(b->start - base) > e_rel_i && seen + 1 < count_) {
        r = r == 0 ? size - 1 : r - 1;
        ++seen;
        b = &records_[static_cast<std::size_t>(r)];
      }
      const float start_rel = static_cast<float>(b->start - base);
      if (start_rel > e_rel_i) {  // before the oldest record: silence until it begins
        const int j = std::clamp(static_cast<int>(std::ceil((start_rel + frac) / slope)), i + 1, n);
        std::fill(out + i, out + j, 0.0f);
        i = j;
        continue;
      }
      // this record covers e up to start + length: the run ends there
      const float end_rel = start_rel + static_cast<float>(b->length);
      const int j = std::clamp(static_cast<int>(std::ceil((end_rel + frac) / slope)), i + 1, n);
      const float ph0 = static_cast<float>(b->phase - std::floor(b->phase));
      const float i0 = b->inc0, di = b->dinc, a0 = b->amp0, da = b->damp;
      const float off0 = -frac - start_rel;  // o_m = off0 + slope·m
      // Over whole 16-lane groups, storing only the run's lanes (masked stores where the target has
      // them: a blend there is a masked load of what the run before just stored, which waits for
      // that store): a block usually falls in two runs, and scalar remainders would cost more than
      // the lanes computed in vain.
      const int from = i & ~15, to = std::min(n, (j + 15) & ~15);
      const float w0 = b->fade0, dw = b->dfade, end = b->fade_end, left = b->fade_left;
      const bool fading = !(w0 == 1.0f && left == 0.0f);
      // Bounded parameters give finite samples (in the run 0 ≤ o ≤ length ≤ 2048, so with these
      // bounds |φ| < 2 + 4096 + ½·¼·4096² < 2²², |A| < 1e34, |w| < 2²²);
      // only a block outside the bounds (NaN, inf, absurd) has its samples checked.
      const bool bounded = std::fabs(a0) <= 1e30f && std::fabs(da) <= 1e30f && std::fabs(i0) <= 1.0f &&
                           std::fabs(di) <= 0.25f && std::fabs(ph0) <= 2.0f &&
                           (!fading || (std::fabs(w0) <= 1e3f && std::fabs(dw) <= 1e3f && std::fabs(end) <= 1e3f));
      auto run = [&](auto fade, auto check) {
        for (int m = from; m < to; ++m) {
          const float o = off0 + slope * static_cast<float>(m);
          float v = (a0 + da * o) * sin_turns(ph0 + i0 * o + 0.5f * di * o * (o - 1.0f));
          if constexpr (fade) v *= sin_turns(0.25f * (o < left ? w0 + dw * o : end));  // sin(π/2 · w(o))
          const bool in = m >= i && m < j;
#if defined(__AVX__)
          if (in) out[m] = v;  // a masked store (AVX's vmaskmov, AVX-512's masks)
#else
          out[m] = in ? v : out[m];  // no masked store here (SSE): a blend, whose plain load forwards
#endif
          if constexpr (check) bad |= in & !(v - v == 0.0f);
        }
      };
      using yes = std::true_type;
      using no = std::false_type;
      if (bounded)
        fading ? run(yes{}, no{}) : run(no{}, no{});
      else
        fading ? run(yes{}, yes{}) : run(no{}, yes{});
      i = j;
      // later samples have later emission times: move forward again if a newer record holds them
      while (seen > 0) {
        const int next = r + 1 == size ? 0 : r + 1;
        const float next_start = static_cast<float>(records_[static_cast<std::size_t>(next)].start - base);
        if (next_start > -frac + slope * static_cast<float>(i)) break;
        r = next;
        --seen;
      }
    }
    last_back_ = seen;
    return bad == 0;
  }

 private:
  std::vector<EmittedBlock> records_;
  int count_ = 0, newest_ = -1;
  mutable int last_back_ = 0;  // records back from the newest where the last render ended (a search hint)
  float max_delay_ = 0;
};

}  // namespace versor::audio
