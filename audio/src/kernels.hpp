// The audio engine's per-sample loops — the retarded sine, the other voices' blocks and the grouped
// mix, nearly all of a render, and the emission geometry — compiled once per instruction set
// (emission_render.cpp, voice_render.cpp, delay_render.cpp, voice_mix.cpp, emission_geometry.cpp, each
// built three times: -march=x86-64-v4, x86-64-v3 and x86-64, into the namespaces isa_avx512, isa_avx2
// and isa_scalar), and a table of them per instruction set. The engine takes the table of its config's
// isa, or of ga::chosen_isa() (the best the CPU has, VERSOR_ISA overriding), so that a portable build
// still runs the loops on AVX-512 or AVX2 where the CPU has them.
//
// The loops:
//   render_emission: EmissionHistory::render (emission.hpp), the sine heard at retarded time;
//   render_voice: Voice::process_block (voice.hpp), a voice's block of any waveform but the retarded sine;
//   render_delay: DelayLine::process_block (delay_line.hpp), such a block through its propagation delay;
//   emission_geometry: each voice's emission direction, distance and delay (emission_geometry.cpp);
//   mix_rows: a group of voices' blocks, already rendered into rows, summed into the bus with each
//     voice's gain ramp, bus_c[i] += Σ_r sig_r[i] · (g0_rc + dg_rc · (i + 1)), the rows in order (the
//     per-voice loop's order of additions, so the same bytes) and (r, c) skipped where g0 = dg = 0, as
//     the per-voice loop skips them; the bus stays in registers across the rows. bus: nb channel
//     pointers (at the segment's first sample); sig: rows × n samples, row r at sig + r·sig_stride;
//     g0, dg: rows × nb, row-major.
//
//     const auto& k = versor::audio::detail::kernels_for(versor::ga::Isa::avx2);  // must be supported
//     k.mix_rows(bus, nb, rows, stride, count, g0, dg, n);
#pragma once
#include <cstdint>
#include <versor/audio/delay_line.hpp>
#include <versor/audio/emission.hpp>
#include <versor/audio/voice.hpp>
#include <versor/ga/isa.hpp>

namespace versor::audio::detail {

#define VERSOR_AUDIO_KERNELS                                                                                           \
  bool render_emission(const EmissionHistory& h, float* __restrict out, std::int64_t now, int n, float tau0,           \
                       float tau1) noexcept;                                                                           \
  void mix_rows(float* const* bus, int nb, const float* sig, int sig_stride, int rows, const float* g0,                \
                const float* dg, int n) noexcept;                                                                      \
  void render_voice(Voice& v, float* out, int n) noexcept;                                                             \
  void render_delay(DelayLine& d, const float* in, float* out, int n, float d0, float d1) noexcept;                    \
  void emission_geometry(const float* px, const float* py, const float* pz, const float* vx, const float* vy,          \
                         const float* vz, float* ux, float* uy, float* uz, float* d, float* tau, int count, int delay, \
                         float c, float max_delay_s, float fs) noexcept;
namespace isa_avx512 {
VERSOR_AUDIO_KERNELS
}
namespace isa_avx2 {
VERSOR_AUDIO_KERNELS
}
namespace isa_scalar {
VERSOR_AUDIO_KERNELS
}
#undef VERSOR_AUDIO_KERNELS

struct Kernels {
  ga::Isa isa;
  decltype(&isa_scalar::render_emission) render_emission;
  decltype(&isa_scalar::mix_rows) mix_rows;
  decltype(&isa_scalar::render_voice) render_voice;
  decltype(&isa_scalar::render_delay) render_delay;
  decltype(&isa_scalar::emission_geometry) emission_geometry;
};

// The table of one instruction set (which must be supported: ga::isa_supported), and of chosen_isa().
[[nodiscard]] const Kernels& kernels_for(ga::Isa) noexcept;
[[nodiscard]] const Kernels& chosen_kernels() noexcept;

}  // namespace versor::audio::detail
