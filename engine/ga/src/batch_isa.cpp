// The batch transform's loop for three instruction sets, and the run-time choice among them
// (versor/ga/batch_isa.hpp). The map is built by PointMap (compiled with this file's flags); only the
// loop is compiled per target, written out here (not the always_inline apply_rigid, whose target is
// this file's and may not be inlined into a narrower one).
#include "versor/ga/batch_isa.hpp"

#include "versor/ga/batch.hpp"

namespace versor::ga {
namespace {

// x ↦ Q x + d over the arrays: q[k][0..2] row k of Q, q[k][3] = d_k (PointMap's a, weight folded in).
#define VERSOR_RIGID_LOOP                                                  \
  for (std::size_t i = 0; i < n; ++i) {                                    \
    const double px = x[i], py = y[i], pz = z[i];                          \
    x[i] = q[0][0] * px + q[0][1] * py + q[0][2] * pz + q[0][3];           \
    y[i] = q[1][0] * px + q[1][1] * py + q[1][2] * pz + q[1][3];           \
    z[i] = q[2][0] * px + q[2][1] * py + q[2][2] * pz + q[2][3];           \
  }

using Rows = double[3][4];
// AVX-512's instructions on 256-bit vectors: with 512-bit ones this loop ran at 0.87 ns a point against
// 0.47 for AVX2's (AMD EPYC here, bench/ga BM_IsaOnMillionPoints_*).
__attribute__((target("arch=x86-64-v4,prefer-vector-width=256"))) void loop_avx512(const Rows& q, double* __restrict x,
                                                            double* __restrict y, double* __restrict z,
                                                            std::size_t n) noexcept {
  VERSOR_RIGID_LOOP
}
__attribute__((target("arch=x86-64-v3"))) void loop_avx2(const Rows& q, double* __restrict x, double* __restrict y,
                                                          double* __restrict z, std::size_t n) noexcept {
  VERSOR_RIGID_LOOP
}
__attribute__((target("arch=x86-64"))) void loop_scalar(const Rows& q, double* __restrict x, double* __restrict y,
                                                        double* __restrict z, std::size_t n) noexcept {
  VERSOR_RIGID_LOOP
}
#undef VERSOR_RIGID_LOOP

using Loop = void (*)(const Rows&, double*, double*, double*, std::size_t) noexcept;
Loop loop_of(Isa isa) noexcept {
  return isa == Isa::avx512 ? loop_avx512 : isa == Isa::avx2 ? loop_avx2 : loop_scalar;
}

}  // namespace

void transform_points_isa(Isa isa, const MotD& m, double* x, double* y, double* z, std::size_t n) noexcept {
  const PointMap<MotD> map(m);
  static_assert(PointMap<MotD>::constant_weight && !PointMap<MotD>::needs_ni);
  Rows q;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j) q[k][j] = map.a[k][j];
  loop_of(isa)(q, x, y, z, n);
}
void transform_points_dispatched(const MotD& m, double* x, double* y, double* z, std::size_t n) noexcept {
  transform_points_isa(chosen_isa(), m, x, y, z, n);
}

}  // namespace versor::ga
