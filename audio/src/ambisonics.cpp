// Spherical harmonics (AmbiX), max-rE weights and the two decoders.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <versor/audio/ambisonics.hpp>
#include <versor/audio/detail/sphere.hpp>
#include <versor/audio/gain.hpp>

#include "simd.hpp"

namespace versor::audio {
namespace hoa {

namespace {
// The harmonics of degree ≤ Order at (x, y, z), put(acn, value), for one direction (T float) or a
// vector of them (simd::vf): sn3d and the batch share this one formula.
template <int Order, class T, class Put>
inline void sn3d_terms(T x, T yy, T z, Put put) noexcept {
  put(0, T{} + 1.0f);
  if constexpr (Order >= 1) {
    put(1, yy);
    put(2, z);
    put(3, x);
  }
  if constexpr (Order >= 2) {
    const float s3 = 1.7320508075688772f;
    put(4, s3 * x * yy);
    put(5, s3 * yy * z);
    put(6, 0.5f * (3.0f * z * z - 1.0f));
    put(7, s3 * x * z);
    put(8, 0.5f * s3 * (x * x - yy * yy));
  }
  if constexpr (Order >= 3) {
    const float a = 0.7905694150420949f;  // √(5/8)
    const float b = 3.872983346207417f;   // √15
    const float c = 0.6123724356957945f;  // √(3/8)
    put(9, a * yy * (3.0f * x * x - yy * yy));
    put(10, b * x * yy * z);
    put(11, c * yy * (5.0f * z * z - 1.0f));
    put(12, 0.5f * z * (5.0f * z * z - 3.0f));
    put(13, c * x * (5.0f * z * z - 1.0f));
    put(14, 0.5f * b * z * (x * x - yy * yy));
    put(15, a * x * (x * x - 3.0f * yy * yy));
  }
}
}  // namespace

void sn3d(int order, const Vec& u, float* y) noexcept {
  auto put = [y](int c, float v) { y[c] = v; };
  const float x = u[0], yy = u[1], z = u[2];
  if (order < 1) return sn3d_terms<0>(x, yy, z, put);
  if (order < 2) return sn3d_terms<1>(x, yy, z, put);
  if (order < 3) return sn3d_terms<2>(x, yy, z, put);
  sn3d_terms<3>(x, yy, z, put);
}

float max_re_weight(int n, int order) noexcept {
  const double t = std::cos(137.9 * std::numbers::pi / 180.0 / (order + 1.51));
  return static_cast<float>(std::legendre(static_cast<unsigned>(n), t));
}

}  // namespace hoa

namespace {
void check_order(int order) {
  if (order < 1 || order > 3)
    throw std::invalid_argument("Ambisonics: order " + std::to_string(order) + " is not supported (1 to 3)");
}
}  // namespace

std::vector<float> ambisonic_decoder_matrix(int order, const std::vector<Vec>& dirs, AmbisonicDecoder::Method method,
                                            bool max_re) {
  check_order(order);
  const int k = hoa::channels(order), l = static_cast<int>(dirs.size());
  if (l == 0) throw std::invalid_argument("Ambisonics: a decoder needs at least one speaker");
  std::vector<double> y(static_cast<std::size_t>(k * l));  // K × L
  for (int s = 0; s < l; ++s) {
    float t[16];
    hoa::sn3d(order, dirs[static_cast<std::size_t>(s)], t);
    for (int c = 0; c < k; ++c) y[static_cast<std::size_t>(c * l + s)] = t[c];
  }
  std::vector<double> d(static_cast<std::size_t>(l * k));  // L × K
  if (method == AmbisonicDecoder::Method::sampling) {
    for (int s = 0; s < l; ++s)
      for (int c = 0; c < k; ++c)
        d[static_cast<std::size_t>(s * k + c)] =
            (2 * hoa::degree_of(c) + 1) * y[static_cast<std::size_t>(c * l + s)] / l;
  } else {
    // (Y Yᵀ + λI)⁻¹ by Gauss-Jordan, then Yᵀ times it.
    std::vector<double> a(static_cast<std::size_t>(k * 2 * k), 0.0);
    double trace = 0;
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        double s = 0;
        for (int q = 0; q < l; ++q)
          s += y[static_cast<std::size_t>(i * l + q)] * y[static_cast<std::size_t>(j * l + q)];
        a[static_cast<std::size_t>(i * 2 * k + j)] = s;
        if (i == j) trace += s;
      }
    const double lambda = 1e-3 * trace / k;
    for (int i = 0; i < k; ++i) {
      a[static_cast<std::size_t>(i * 2 * k + i)] += lambda;
      a[static_cast<std::size_t>(i * 2 * k + k + i)] = 1.0;
    }
    for (int col = 0; col < k; ++col) {
      int piv = col;
      for (int r = col + 1; r < k; ++r)
        if (std::fabs(a[static_cast<std::size_t>(r * 2 * k + col)]) >
            std::fabs(a[static_cast<std::size_t>(piv * 2 * k + col)]))
          piv = r;
      for (int j = 0; j < 2 * k; ++j)
        std::swap(a[static_cast<std::size_t>(col * 2 * k + j)], a[static_cast<std::size_t>(piv * 2 * k + j)]);
      const double p = a[static_cast<std::size_t>(col * 2 * k + col)];
      for (int j = 0; j < 2 * k; ++j) a[static_cast<std::size_t>(col * 2 * k + j)] /= p;
      for (int r = 0; r < k; ++r) {
        if (r == col) continue;
        const double f = a[static_cast<std::size_t>(r * 2 * k + col)];
        for (int j = 0; j < 2 * k; ++j)
          a[static_cast<std::size_t>(r * 2 * k + j)] -= f * a[static_cast<std::size_t>(col * 2 * k + j)];
      }
    }
    for (int s = 0; s < l; ++s)
      for (int c = 0; c < k; ++c) {
        double v = 0;
        for (int q = 0; q < k; ++q)
          v += y[static_cast<std::size_t>(q * l + s)] * a[static_cast<std::size_t>(q * 2 * k + k + c)];
        d[static_cast<std::size_t>(s * k + c)] = v;
      }
  }
  if (max_re)
    for (int s = 0; s < l; ++s)
      for (int c = 0; c < k; ++c)
        d[static_cast<std::size_t>(s * k + c)] *= hoa::max_re_weight(hoa::degree_of(c), order);
  // Energy over the sphere, averaged, to 1.
  const auto probe = detail::fibonacci_sphere(2000);
  double e = 0;
  for (const Vec& u : probe) {
    float t[16];
    hoa::sn3d(order, u, t);
    for (int s = 0; s < l; ++s) {
      double g = 0;
      for (int c = 0; c < k; ++c) g += d[static_cast<std::size_t>(s * k + c)] * t[c];
      e += g * g;
    }
  }
  const double scale = 1.0 / std::sqrt(e / static_cast<double>(probe.size()));
  std::vector<float> out(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) out[i] = static_cast<float>(d[i] * scale);
  return out;
}

AmbisonicEncoder::AmbisonicEncoder(int order) : order_(order) { check_order(order); }

namespace {
// Degree n's factor (1 − min(s, 1))^n for spread s > 0 (1 otherwise), as gains() multiplies it in;
// for one direction (T float) or a vector of them.
template <int Order, class T>
inline void encode(T x, T y, T z, T s, float* g, int stride) noexcept {
  const T w = 1.0f - (s < 1.0f ? s : T{} + 1.0f);
  const auto spreading = s > 0.0f;
  const T one = T{} + 1.0f;
  const T f1 = spreading ? w : one, f2 = spreading ? w * w : one, f3 = spreading ? w * w * w : one;
  hoa::sn3d_terms<Order>(x, y, z, [&](int c, T v) {
    const int n = c < 1 ? 0 : (c < 4 ? 1 : (c < 9 ? 2 : 3));
    const T out = n == 0 ? v : v * (n == 1 ? f1 : (n == 2 ? f2 : f3));
    if constexpr (sizeof(T) == sizeof(float))
      g[c * stride] = out;
    else
      simd::store(g + c * stride, out);
  });
}

template <int Order>
void encode_batch(const float* ux, const float* uy, const float* uz, const float* spread, int count, float* g,
                  int stride) noexcept {
  constexpr int w = simd::width;
  int k = 0;
  for (; k + w <= count; k += w)
    encode<Order, simd::vf>(simd::load(ux + k), simd::load(uy + k), simd::load(uz + k), simd::load(spread + k), g + k,
                            stride);
  for (; k < count; ++k) encode<Order, float>(ux[k], uy[k], uz[k], spread[k], g + k, stride);
}
}  // namespace

void AmbisonicEncoder::gains_batch(const float* ux, const float* uy, const float* uz, const float* spread, int*,
                                   int count, float* g, int stride, float*) const noexcept {
  if (order_ == 1) return encode_batch<1>(ux, uy, uz, spread, count, g, stride);
  if (order_ == 2) return encode_batch<2>(ux, uy, uz, spread, count, g, stride);
  encode_batch<3>(ux, uy, uz, spread, count, g, stride);
}

// One direction through the batch's loop: the same instructions, so the same bits as gains_batch
// (compiled apart, GCC may fuse a different product of x² − y² into its multiply-add).
void AmbisonicEncoder::gains(const Vec& u, float spread, float* g, int& hint) const noexcept {
  const float x = u[0], y = u[1], z = u[2];
  AmbisonicEncoder::gains_batch(&x, &y, &z, &spread, &hint, 1, g, 1, nullptr);
}

AmbisonicDecoder::AmbisonicDecoder(int order, const Layout& layout, Method method, bool max_re)
    : AmbisonicEncoder(order), speakers_(layout.channels()), labels_(speaker_labels(layout)) {
  std::vector<Vec> dirs;
  std::vector<int> chan;
  for (int c = 0; c < speakers_; ++c)
    if (!layout.speakers[static_cast<std::size_t>(c)].lfe) {
      dirs.push_back(layout.speakers[static_cast<std::size_t>(c)].direction());
      chan.push_back(c);
    }
  const auto d = ambisonic_decoder_matrix(order, dirs, method, max_re);
  const int k = hoa::channels(order);
  matrix_.assign(static_cast<std::size_t>(speakers_ * k), 0.0f);
  for (std::size_t s = 0; s < chan.size(); ++s) {
    const float trim = db_to_gain(layout.speakers[static_cast<std::size_t>(chan[s])].trim_db);
    for (int c = 0; c < k; ++c)
      matrix_[static_cast<std::size_t>(chan[s] * k + c)] =
          trim * d[s * static_cast<std::size_t>(k) + static_cast<std::size_t>(c)];
  }
}

void AmbisonicDecoder::finish(float* const* bus, float* const* out, int frames) noexcept {
  const int k = bus_channels();
  for (int s = 0; s < speakers_; ++s) {
    float* o = out[s];
    for (int i = 0; i < frames; ++i) o[i] = 0.0f;
    const float* row = &matrix_[static_cast<std::size_t>(s * k)];
    for (int c = 0; c < k; ++c) {
      const float w = row[c];
      if (w == 0.0f) continue;
      const float* b = bus[c];
      for (int i = 0; i < frames; ++i) o[i] += w * b[i];
    }
  }
}

}  // namespace versor::audio
