// Higher-order Ambisonics, orders 1-3, AmbiX: ACN channel order (acn = n² + n + m) and SN3D
// normalisation, without the Condon-Shortley phase:
//   Y_n^m(φ, θ) = N_n^|m| P_n^|m|(sin θ) · { cos(m φ) m ≥ 0 ; sin(|m| φ) m < 0 },
//   N_n^|m| = √((2 - δ_m0) (n - |m|)! / (n + |m|)!).
// Written out in Cartesian u = (x, y, z) (ADM: x front, y left, z up), e.g. W = 1, Y = y, Z = z, X = x.
// Decoders to a layout of L speakers with directions u_l (K = (N+1)² channels, a_n max-rE weights
// a_n = P_n(cos(137.9° / (N + 1.51))), Zotter & Frank):
//   sampling       D_lk = (2n+1) a_n Y_k(u_l) / L             (the projection onto each speaker)
//   mode-matching  D = Yᵀ (Y Yᵀ + λ I)⁻¹ diag(a_n)             (Y the K×L matrix of Y_k(u_l))
// both scaled so the energy Σ g_l², averaged over all directions, is 1. LFE rows are zero; trims apply.
//
//   versor::audio::AmbisonicEncoder bformat(3);                      // 16 channels out
//   versor::audio::AmbisonicDecoder dec(3, layout, versor::audio::AmbisonicDecoder::Method::sampling);
#pragma once
#include <vector>
#include <versor/audio/layout.hpp>
#include <versor/audio/spatialiser.hpp>

namespace versor::audio {
namespace hoa {

[[nodiscard]] constexpr int channels(int order) noexcept { return (order + 1) * (order + 1); }
[[nodiscard]] constexpr int degree_of(int acn) noexcept {
  int n = 0;
  while ((n + 1) * (n + 1) <= acn) ++n;
  return n;
}
// The (order+1)² real SN3D spherical harmonics at unit direction u, in ACN order.
void sn3d(int order, const Vec& u, float* y) noexcept;
// max-rE weight of degree n for an order-N decoder.
[[nodiscard]] float max_re_weight(int n, int order) noexcept;

}  // namespace hoa

// B-format (AmbiX) output. Spread s scales degree n by (1 - s)^n (s = 1 leaves only W).
class AmbisonicEncoder : public Spatialiser {
 public:
  explicit AmbisonicEncoder(int order);
  [[nodiscard]] int bus_channels() const noexcept override { return hoa::channels(order_); }
  void gains(const Vec& direction, float spread, float* g, int& hint) const noexcept override;
  void gains_batch(const float* ux, const float* uy, const float* uz, const float* spread, int* hint, int count,
                   float* g, int stride, float* scratch) const noexcept override;
  [[nodiscard]] ChannelLabels channel_labels() const override { return ambisonic_labels(order_); }  // AmbiX
  [[nodiscard]] int order() const noexcept { return order_; }

 protected:
  int order_;
};

class AmbisonicDecoder final : public AmbisonicEncoder {
 public:
  enum class Method { sampling, mode_matching };
  AmbisonicDecoder(int order, const Layout& layout, Method method = Method::sampling, bool max_re = true);
  [[nodiscard]] int output_channels() const noexcept override { return speakers_; }
  [[nodiscard]] ChannelLabels channel_labels() const override { return labels_; }
  void finish(float* const* bus, float* const* out, int frames) noexcept override;
  // Row-major L × K: out_l = Σ_k D[l][k] bus_k.
  [[nodiscard]] const std::vector<float>& matrix() const noexcept { return matrix_; }

 private:
  int speakers_;
  std::vector<float> matrix_;
  ChannelLabels labels_;
};

// The decoding matrix alone (also used by the binaural renderer's virtual speakers).
[[nodiscard]] std::vector<float> ambisonic_decoder_matrix(int order, const std::vector<Vec>& directions,
                                                          AmbisonicDecoder::Method method, bool max_re);

}  // namespace versor::audio
