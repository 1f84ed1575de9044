// One interface for every spatialiser, chosen per output. For a source in direction u (unit, ADM
// frame) with spread s ∈ [0, 1] a spatialiser gives one gain per bus channel; the engine ramps each
// voice's gains linearly across the block and sums into the bus. finish() turns the bus into the
// output (identity for panners, a decoder for Ambisonics, HRIR convolution for binaural).
//
//   versor::audio::StereoPanner pan;
//   float g[2];
//   int hint = 0;
//   pan.gains(versor::audio::adm_direction(30, 0), 0.0f, g, hint);
#pragma once
#include <versor/audio/channels.hpp>
#include <versor/audio/coords.hpp>

namespace versor::audio {

class Spatialiser {
 public:
  virtual ~Spatialiser() = default;
  [[nodiscard]] virtual int bus_channels() const noexcept = 0;
  [[nodiscard]] virtual int output_channels() const noexcept { return bus_channels(); }
  // g has bus_channels() entries; hint is per-voice state a spatialiser may keep (VBAP's last
  // triangle), 0 on a voice's first call.
  virtual void gains(const Vec& direction, float spread, float* g, int& hint) const noexcept = 0;
  // The gains of `count` directions at once, channel-major: g[c·stride + k] for direction k = (ux, uy,
  // uz)[k], each the value gains() gives for it (the engine's grouped voice loop asks once a block).
  // scratch holds bus_channels() floats. Panners with a closed form override it with a loop across
  // the directions that vectorises; the default asks gains() for each.
  virtual void gains_batch(const float* ux, const float* uy, const float* uz, const float* spread, int* hint,
                           int count, float* g, int stride, float* scratch) const noexcept {
    const int nb = bus_channels();
    for (int k = 0; k < count; ++k) {
      gains(Vec(ux[k], uy[k], uz[k]), spread[k], scratch, hint[k]);
      for (int c = 0; c < nb; ++c) g[c * stride + k] = scratch[c];
    }
  }
  // bus: bus_channels() planar buffers; out: output_channels(). May be the same pointers when the
  // counts agree and the spatialiser is a pure panner.
  // Direct paths (the binaural renderer's): a spatialiser may offer K slots, each a bus channel that
  // carries one source's signal alone (gain law(d)·D(θ), nothing else), rendered in finish() from
  // the direction last given by direct(). The engine gives them to its nearest point sources and
  // leaves a slot it gave up unused for direct_tail_blocks() blocks, while its tail plays out.
  // gains() give 0 on them; when they are the bus's last K channels the engine mixes each only from
  // the voice holding it (or ramping out of it), not from every voice.
  [[nodiscard]] virtual int direct_slots() const noexcept { return 0; }
  [[nodiscard]] virtual int direct_channel(int /*slot*/) const noexcept { return -1; }
  [[nodiscard]] virtual int direct_tail_blocks() const noexcept { return 0; }
  // Audio thread, each block (segment) a slot carries a source: its direction (unit, ADM) at the
  // segment's last sample; `fresh` on the first block after the slot was given to a new source.
  virtual void direct(int /*slot*/, const Vec& /*direction*/, bool /*fresh*/) noexcept {}
  // What the output channels are, for a file's header (channels.hpp): unlabelled unless said.
  [[nodiscard]] virtual ChannelLabels channel_labels() const { return {}; }
  virtual void finish(float* const* bus, float* const* out, int frames) noexcept {
    const int n = bus_channels();
    for (int c = 0; c < n; ++c)
      if (bus[c] != out[c])
        for (int i = 0; i < frames; ++i) out[c][i] = bus[c][i];
  }
};

}  // namespace versor::audio
