// A voice's block (Voice::process_block, voice.hpp: the oscillators, FM, noise, envelope and fade),
// compiled once per instruction set as emission_render.cpp is (kernels.hpp): the phase loops of the
// oscillators vectorise only where the target has a vector floor (SSE4.1 and up), so the baseline
// build ran them at a fifth of the speed. Everything the block calls from the headers is inlined here.
#include <versor/audio/voice.hpp>

#include "kernels.hpp"

namespace versor::audio::detail::VERSOR_AUDIO_ISA_NS {

// flatten: every call inlined, so no header function is emitted from this object (for this target).
[[gnu::flatten]] void render_voice(Voice& v, float* out, int n) noexcept { v.process_block(out, n); }

}  // namespace versor::audio::detail::VERSOR_AUDIO_ISA_NS
