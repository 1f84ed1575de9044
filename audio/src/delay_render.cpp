// A delay line's block (DelayLine::process_block, delay_line.hpp: the write and the interpolated read),
// compiled once per instruction set as emission_render.cpp is (kernels.hpp).
#include <versor/audio/delay_line.hpp>

#include "kernels.hpp"

namespace versor::audio::detail::VERSOR_AUDIO_ISA_NS {

// flatten: every call inlined, so no header function is emitted from this object (for this target).
[[gnu::flatten]] void render_delay(DelayLine& d, const float* in, float* out, int n, float d0, float d1) noexcept {
  d.process_block(in, out, n, d0, d1);
}

}  // namespace versor::audio::detail::VERSOR_AUDIO_ISA_NS
