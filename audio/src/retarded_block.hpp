// A retarded sine voice's block, for both voice loops (engine.cpp, engine_grouped.cpp): the voice
// describes the block instead of rendering it, its formula is kept in the history, and the block as heard
// at delays τ0 → τ1 is rendered into out (emission.hpp). A voice gone quiet counts its tail down. Inline
// in a header, for both loops; the render runs on the engine's instruction set (kernels.hpp).
#pragma once
#include <cstdint>
#include <versor/audio/emission.hpp>
#include <versor/audio/voice.hpp>

#include "kernels.hpp"

namespace versor::audio::detail {

// False when a sample came out non-finite.
inline bool render_retarded(const Kernels& kernels, EmissionHistory& history, int& tail, Voice& voice, float* out,
                            std::int64_t start, int n, float tau0, float tau1) noexcept {
  EmittedBlock blk;
  blk.start = start;
  blk.length = n;
  if (!voice.active() || !voice.describe(n, blk.phase, blk.inc0, blk.dinc, blk.amp0, blk.damp, blk.fade0, blk.dfade,
                                         blk.fade_end, blk.fade_left))
    tail -= n;
  history.push(blk);
  return kernels.render_emission(history, out, start, n, tau0, tau1);
}

}  // namespace versor::audio::detail
