// Where and when the sound heard now left each source (docs/audio.md, Per-source path): for the
// source at p moving at v (the snapshot's velocity), τ solves c τ = |p − v τ|,
//   τ = d / (u·v + √((u·v)² + c² − |v|²)),  d = |p|, u = p/d,
// the closing speed in the denominator kept ≥ c/2 and τ ≤ the longest delay; then the emission
// position p_e = p − v τ gives d_e = |p_e| and u_e = p_e/d_e ((1, 0, 0) at the listener). Written as
// a loop over arrays (emission_geometry.cpp) so that the grouped voice loop runs it across voices
// (square roots and divisions round alike in vector and scalar form, and the per-voice loop calls
// it for one voice, so both get the same bits).
#pragma once
namespace versor::audio::detail {

// Positions p and velocities v in, per voice k: directions u_e, distances d_e and delays τ (samples)
// out; delay 0 (no propagation delay): τ = 0 and p_e = p. Out of line, so that the per-voice loop's
// one voice runs the very instructions of the loop's remainder (inlined into another function GCC
// may fuse a different product). Plain pointer parameters: with them in a struct GCC does not
// vectorise the loop, nor with a bool for `delay`.
void emission_geometry(const float* px, const float* py, const float* pz, const float* vx, const float* vy,
                       const float* vz, float* ux, float* uy, float* uz, float* d, float* tau, int count, int delay,
                       float c, float max_delay_s, float fs) noexcept;

}  // namespace versor::audio::detail
