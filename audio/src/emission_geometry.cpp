// The emission geometry across voices (emission_geometry.hpp has the formula).
#include <algorithm>
#include <cmath>

#include "emission_geometry.hpp"

namespace versor::audio::detail {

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

}  // namespace versor::audio::detail
