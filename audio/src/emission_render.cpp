// The retarded sine's per-sample loop (EmissionHistory::render, emission.hpp), compiled once per
// instruction set (audio/CMakeLists.txt: VERSOR_AUDIO_ISA_NS names the namespace, -march the target;
// kernels.hpp), so that a portable build still runs it on AVX-512 or AVX2 where the CPU has them.
// Everything defined here is in that namespace or inlined: no shared inline function is emitted
// from this file compiled for a wider target (tests/audio/isa_symbols.py checks the objects).
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <versor/audio/gain.hpp>

#include "kernels.hpp"

namespace versor::audio::detail::VERSOR_AUDIO_ISA_NS {

bool render_emission(const EmissionHistory& h, float* __restrict out, std::int64_t now, int n, float tau0,
                     float tau1) noexcept {
  const EmittedBlock* const ring = h.ring();
  const int count = h.count(), newest = h.newest();
  const float max_delay = h.max_delay();
  tau0 = std::clamp(tau0, 0.0f, max_delay);
  tau1 = std::clamp(tau1, 0.0f, max_delay);
  tau1 = std::clamp(tau1, tau0 - 0.9f * static_cast<float>(n), tau0 + 0.9f * static_cast<float>(n));
  const float dtau = (tau1 - tau0) / static_cast<float>(n), slope = 1.0f - dtau;
  // emission time of sample i: now + c + slope·i, c = -(τ0 + dτ)
  const float whole = std::floor(tau0 + dtau);
  const float frac = (tau0 + dtau) - whole;                          // c = -whole - frac
  const std::int64_t base = now - static_cast<std::int64_t>(whole);  // emission = base - frac + slope·i
  // Start from where the last block ended (one push ago), not from the newest record: with a
  // delay of d samples the record sought is d/B records back.
  const int size = h.ring_size();
  int seen = std::clamp(h.search_hint() + 1, 0, std::max(count - 1, 0));
  int r = newest - seen < 0 ? newest - seen + size : newest - seen;  // (a ring: no division)
  while (seen > 0) {
    const int next = r + 1 == size ? 0 : r + 1;
    if (static_cast<float>(ring[static_cast<std::size_t>(next)].start - base) > -frac) break;
    r = next;
    --seen;
  }
  int i = 0, bad = 0;  // x - x is 0 for every finite x, NaN for NaN and ±inf
  while (i < n) {
    if (count == 0) {
      for (int k = i; k < n; ++k) out[k] = 0.0f;
      return true;
    }
    // the record holding emission time e_i (walk back from the newest)
    const float e_rel_i = -frac + slope * static_cast<float>(i);  // e_i - base
    const EmittedBlock* b = &ring[static_cast<std::size_t>(r)];
    while (static_cast<float>(b->start - base) > e_rel_i && seen + 1 < count) {
      r = r == 0 ? size - 1 : r - 1;
      ++seen;
      b = &ring[static_cast<std::size_t>(r)];
    }
    const float start_rel = static_cast<float>(b->start - base);
    if (start_rel > e_rel_i) {  // before the oldest record: silence until it begins
      const int j = std::clamp(static_cast<int>(std::ceil((start_rel + frac) / slope)), i + 1, n);
      for (int k = i; k < j; ++k) out[k] = 0.0f;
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
      const float next_start = static_cast<float>(ring[static_cast<std::size_t>(next)].start - base);
      if (next_start > -frac + slope * static_cast<float>(i)) break;
      r = next;
      --seen;
    }
  }
  h.search_hint() = seen;
  return bad == 0;
}

}  // namespace versor::audio::detail::VERSOR_AUDIO_ISA_NS
