// Where and when the sound heard now left each source (docs/audio.md, Per-source path): for the
// source at p moving at v (the snapshot's velocity), τ solves c τ = |p − v τ|,
//   τ = d / (u·v + √((u·v)² + c² − |v|²)),  d = |p|, u = p/d,
// the closing speed in the denominator kept ≥ c/2 and τ ≤ the longest delay; then the emission
// position p_e = p − v τ gives d_e = |p_e| and u_e = p_e/d_e ((1, 0, 0) at the listener). Written as
// a loop over arrays so that the grouped voice loop runs it across voices
// (square roots and divisions round alike in vector and scalar form, and the per-voice loop calls
// it for one voice, so both get the same bits).
// kernels.hpp's emission_geometry: positions p and velocities v in, per voice k: directions
// u_e, distances d_e and delays τ (samples) out; delay 0 (no propagation delay): τ = 0 and p_e = p. Out of
// line, so that the per-voice loop's one voice runs the very instructions of the loop's remainder
// (inlined into another function GCC may fuse a different product). Plain pointer parameters: with them
// in a struct GCC does not vectorise the loop, nor with a bool for `delay`.
// Compiled once per instruction set as emission_render.cpp is (kernels.hpp): on SSE2 alone the loop
// took a tenth of a portable build's render.
#include <algorithm>
#include <cmath>

#include "kernels.hpp"

namespace versor::audio::detail::VERSOR_AUDIO_ISA_NS {

void emission_geometry(const float* __restrict px, const float* __restrict py, const float* __restrict pz,
                       const float* __restrict vx, const float* __restrict vy, const float* __restrict vz,
                       float* __restrict ux, float* __restrict uy, float* __restrict uz, float* __restrict dist,
                       float* __restrict taus, int count, int delay, float c, float max_delay_s, float fs) noexcept {
  for (int k = 0; k < count; ++k) {
    float x = px[k], y = py[k], z = pz[k], tau = 0.0f;
    if (delay != 0) {  // (an int: GCC finds no vector type for a loop testing a bool parameter)
      const float d_now = std::sqrt(x * x + y * y + z * z);
      const bool away = d_now > 1e-6f;
      const float inv = 1.0f / d_now;
      // u·v with u named first: so GCC fuses the products as it did in the per-voice loop's Vec form
      const float ux0 = away ? inv * x : 1.0f, uy0 = away ? inv * y : 0.0f, uz0 = away ? inv * z : 0.0f;
      const float uv = ux0 * vx[k] + uy0 * vy[k] + uz0 * vz[k];
      const float vv = vx[k] * vx[k] + vy[k] * vy[k] + vz[k] * vz[k];
      const float root = std::sqrt(std::max(uv * uv + c * c - vv, 0.0f));
      const float seconds = std::min(d_now / std::max(uv + root, 0.5f * c), max_delay_s);
      x = x - seconds * vx[k], y = y - seconds * vy[k], z = z - seconds * vz[k];
      tau = seconds * fs;
    }
    const float d = std::sqrt(x * x + y * y + z * z);
    const bool away = d > 1e-6f;
    const float inv = 1.0f / d;
    ux[k] = away ? inv * x : 1.0f, uy[k] = away ? inv * y : 0.0f, uz[k] = away ? inv * z : 0.0f;
    dist[k] = d, taus[k] = tau;
  }
}

}  // namespace versor::audio::detail::VERSOR_AUDIO_ISA_NS
