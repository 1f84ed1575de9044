// The batch transform's loop for three instruction sets, and the run-time choice among them
// (versor/ga/batch_isa.hpp). The map is built by PointMap (compiled with this file's flags); only the
// loop is compiled per target, written out here (not the always_inline apply_rigid, whose target is
// this file's and may not be inlined into a narrower one).
#include "versor/ga/batch_isa.hpp"

#include <cstdio>
#include <cstdlib>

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

Isa best_supported() noexcept {
  if (isa_supported(Isa::avx512)) return Isa::avx512;
  if (isa_supported(Isa::avx2)) return Isa::avx2;
  return Isa::scalar;
}
Isa choose() noexcept {
  const char* env = std::getenv("VERSOR_ISA");
  if (env == nullptr || *env == '\0') return best_supported();
  const auto want = parse_isa(env);
  if (!want) {
    std::fprintf(stderr, "versor: VERSOR_ISA=%s is not scalar, avx2 or avx512; using %s\n", env,
                 isa_name(best_supported()));
    return best_supported();
  }
  if (!isa_supported(*want)) {
    std::fprintf(stderr, "versor: VERSOR_ISA=%s: this CPU lacks it; using %s\n", env, isa_name(best_supported()));
    return best_supported();
  }
  return *want;
}
}  // namespace

const char* isa_name(Isa isa) noexcept {
  return isa == Isa::avx512 ? "avx512" : isa == Isa::avx2 ? "avx2" : "scalar";
}
std::optional<Isa> parse_isa(std::string_view s) noexcept {
  if (s == "scalar") return Isa::scalar;
  if (s == "avx2") return Isa::avx2;
  if (s == "avx512") return Isa::avx512;
  return std::nullopt;
}
bool isa_supported(Isa isa) noexcept {
  __builtin_cpu_init();
  switch (isa) {
    case Isa::avx512:  // x86-64-v4
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case Isa::avx2:  // x86-64-v3
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2");
    case Isa::scalar:
      return true;
  }
  return false;
}
Isa batch_isa() noexcept {
  static const Isa chosen = choose();  // once
  return chosen;
}

void transform_points_isa(Isa isa, const MotD& m, double* x, double* y, double* z, std::size_t n) noexcept {
  const PointMap<MotD> map(m);
  static_assert(PointMap<MotD>::constant_weight && !PointMap<MotD>::needs_ni);
  Rows q;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j) q[k][j] = map.a[k][j];
  loop_of(isa)(q, x, y, z, n);
}
void transform_points_dispatched(const MotD& m, double* x, double* y, double* z, std::size_t n) noexcept {
  transform_points_isa(batch_isa(), m, x, y, z, n);
}

}  // namespace versor::ga
