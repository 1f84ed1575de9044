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

struct GeometryIn {
  const float *px, *py, *pz, *vx, *vy, *vz;
};
struct GeometryOut {
  float *ux, *uy, *uz, *d, *tau;  // tau in samples
};

// Out of line, so that the per-voice loop's one voice runs the very instructions of the loop's
// remainder (inlined into another function GCC may fuse a different product).
void emission_geometry(GeometryIn in, GeometryOut out, int count, bool delay, float c, float max_delay_s,
                       float fs) noexcept;

}  // namespace versor::audio::detail
