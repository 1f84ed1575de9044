// Equal-power stereo: the lateral component y = u·left ∈ [-1, 1] sets the pan angle
//   θ = π/4 (1 - y),   gL = cos θ,  gR = sin θ,  gL² + gR² = 1,
// so straight ahead gives 1/√2 each, hard left (y = 1) gives (1, 0). Spread s narrows θ toward π/4.
//
//   versor::audio::StereoPanner pan;
//   float g[2]; int hint = 0;
//   pan.gains(versor::audio::adm_direction(30, 0), 0, g, hint);   // gL/gR = cot(π/8)
#pragma once
#include <cmath>
#include <versor/audio/gain.hpp>
#include <versor/audio/spatialiser.hpp>

namespace versor::audio {

class StereoPanner final : public Spatialiser {
 public:
  [[nodiscard]] int bus_channels() const noexcept override { return 2; }
  [[nodiscard]] ChannelLabels channel_labels() const override { return stereo_labels(); }
  void gains(const Vec& u, float spread, float* g, int&) const noexcept override {
    const float y = u[1] < -1.0f ? -1.0f : (u[1] > 1.0f ? 1.0f : u[1]);
    const float turns = 0.125f * (1.0f - (1.0f - spread) * y);  // θ / 2π
    g[0] = sin_turns(turns + 0.25f);  // cos θ (the polynomial sine: no libm call per voice-block)
    g[1] = sin_turns(turns);
  }
  // The same formula across the directions (a loop the compiler vectorises).
  void gains_batch(const float*, const float* uy, const float*, const float* spread, int*, int count, float* g,
                   int stride, float*) const noexcept override {
    float* __restrict gl = g;
    float* __restrict gr = g + stride;
    for (int k = 0; k < count; ++k) {
      const float y = uy[k] < -1.0f ? -1.0f : (uy[k] > 1.0f ? 1.0f : uy[k]);
      const float turns = 0.125f * (1.0f - (1.0f - spread[k]) * y);
      gl[k] = sin_turns(turns + 0.25f);
      gr[k] = sin_turns(turns);
    }
  }
};

}  // namespace versor::audio
