// The grouped voice loop's mix (engine_grouped.cpp): a group of voices' blocks, already rendered into
// rows, summed into the bus with each voice's gain ramp,
//   bus_c[i] += Σ_r sig_r[i] · (g0_rc + dg_rc · (i + 1)),
// the rows in order (the per-voice loop's order of additions, so the same bytes) and (r, c) skipped
// where g0 = dg = 0, as the per-voice loop skips them; the bus stays in registers across the rows.
#pragma once

namespace versor::audio::detail {

// bus: nb channel pointers (at the segment's first sample); sig: rows × n samples, row r at
// sig + r·sig_stride; g0, dg: rows × nb, row-major.
void mix_rows(float* const* bus, int nb, const float* sig, int sig_stride, int rows, const float* g0, const float* dg,
              int n) noexcept;

}  // namespace versor::audio::detail
