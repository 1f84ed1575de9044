// The grouped mix (kernels.hpp) with GCC's vector types: one register per W samples, U registers of
// bus at a time, so each bus sample is loaded and stored once per group, not per voice. Compiled once
// per instruction set, as emission_render.cpp is (VERSOR_AUDIO_ISA_NS, -march).
#include "kernels.hpp"
#include "simd.hpp"

namespace versor::audio::detail::VERSOR_AUDIO_ISA_NS {
namespace {
using simd::load, simd::store, simd::vf;
constexpr int W = simd::width;
constexpr int U = W == 16 ? 8 : 4;  // registers of bus at a time: 8 of 32 (AVX-512), 4 of 16
}  // namespace

void mix_rows(float* const* bus, int nb, const float* sig, int sig_stride, int rows, const float* g0, const float* dg,
              int n) noexcept {
  vf lane1;  // 1, 2, …, W: the sample index + 1 of each lane
  for (int l = 0; l < W; ++l) lane1[l] = static_cast<float>(l + 1);
  for (int c = 0; c < nb; ++c) {
    float* o = bus[c];
    int i0 = 0;
    for (; i0 + U * W <= n; i0 += U * W) {
      vf acc[U], fi[U];
      for (int j = 0; j < U; ++j) {
        acc[j] = load(o + i0 + j * W);
        fi[j] = lane1 + static_cast<float>(i0 + j * W);
      }
      for (int r = 0; r < rows; ++r) {
        const float a = g0[r * nb + c], b = dg[r * nb + c];
        if (a == 0.0f && b == 0.0f) continue;
        const float* s = sig + r * sig_stride + i0;
        for (int j = 0; j < U; ++j) acc[j] += load(s + j * W) * (a + b * fi[j]);
      }
      for (int j = 0; j < U; ++j) store(o + i0 + j * W, acc[j]);
    }
    for (; i0 + W <= n; i0 += W) {
      vf acc = load(o + i0);
      const vf fi = lane1 + static_cast<float>(i0);
      for (int r = 0; r < rows; ++r) {
        const float a = g0[r * nb + c], b = dg[r * nb + c];
        if (a == 0.0f && b == 0.0f) continue;
        acc += load(sig + r * sig_stride + i0) * (a + b * fi);
      }
      store(o + i0, acc);
    }
    for (; i0 < n; ++i0) {
      float acc = o[i0];
      const float fi = static_cast<float>(i0 + 1);
      for (int r = 0; r < rows; ++r) {
        const float a = g0[r * nb + c], b = dg[r * nb + c];
        if (a == 0.0f && b == 0.0f) continue;
        acc += sig[r * sig_stride + i0] * (a + b * fi);
      }
      o[i0] = acc;
    }
  }
}

}  // namespace versor::audio::detail::VERSOR_AUDIO_ISA_NS
