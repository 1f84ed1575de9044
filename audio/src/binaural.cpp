// Binaural set-up (SOFA → folded filters) and the partitioned convolution.
#include <fftw3.h>
#include <mysofa.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <versor/audio/binaural.hpp>
#include <versor/audio/detail/sphere.hpp>

namespace versor::audio {
namespace {
// The chord within which each measurement lists its neighbours (25°): a search for the nearest four
// of a direction close to a listed one looks only there when that provably finds them (filter_for).
constexpr float neighbourhood = 0.4329f;  // 2 sin(12.5°)

// The spectra are kept split (each partition: B+1 real parts, then B+1 imaginary), so the
// multiply-adds run across bins without shuffling FFTW's interleaved pairs apart.
void split(const float* interleaved, float* re, int bins, float divisor = 1.0f) noexcept {
  for (int i = 0; i < bins; ++i) re[i] = interleaved[2 * i] / divisor, re[bins + i] = interleaved[2 * i + 1] / divisor;
}
// acc += Σ_j x_j · h_j for T terms, bin by bin (complex, split), each bin's sum in a register
// across the terms and added in their order (the same sums as T passes, a quarter of the stores).
template <int T>
void multiply_add(float* __restrict acc, const float* const* x, const float* const* h, int bins) noexcept {
  float* __restrict ai = acc + bins;
  for (int i = 0; i < bins; ++i) {
    float re = acc[i], im = ai[i];
    for (int j = 0; j < T; ++j) {
      const float xr = x[j][i], xm = x[j][bins + i], hr = h[j][i], hm = h[j][bins + i];
      re += xr * hr - xm * hm;
      im += xr * hm + xm * hr;
    }
    acc[i] = re, ai[i] = im;
  }
}
// Terms gathered four at a time.
struct Products {
  float* acc;
  int bins, n = 0;
  const float* x[4] = {};
  const float* h[4] = {};
  void add(const float* xs, const float* hs) noexcept {
    x[n] = xs, h[n] = hs;
    if (++n == 4) flush();
  }
  void flush() noexcept {
    if (n == 4) multiply_add<4>(acc, x, h, bins);
    else if (n == 3) multiply_add<3>(acc, x, h, bins);
    else if (n == 2) multiply_add<2>(acc, x, h, bins);
    else if (n == 1) multiply_add<1>(acc, x, h, bins);
    n = 0;
  }
};
std::string mysofa_reason(int err) {
  switch (err) {
    case MYSOFA_INVALID_FORMAT:
      return "not a SOFA (HDF5) file";
    case MYSOFA_UNSUPPORTED_FORMAT:
      return "unsupported SOFA convention (SimpleFreeFieldHRIR is needed)";
    case MYSOFA_INVALID_ATTRIBUTES:
      return "invalid SOFA attributes";
    case MYSOFA_INVALID_DIMENSIONS:
      return "invalid SOFA dimensions";
    case MYSOFA_NO_MEMORY:
      return "out of memory";
    case MYSOFA_READ_ERROR:
      return "read error";
    default:
      return "libmysofa error " + std::to_string(err);
  }
}
}  // namespace

BinauralRenderer::BinauralRenderer(int order, const std::string& path, float sample_rate, int block_size, int vspk,
                                   int direct_sources)
    : AmbisonicEncoder(order), block_(block_size), bins_(block_size + 1), channels_(hoa::channels(order)) {
  if (direct_sources < 0 || direct_sources > 64)
    throw std::invalid_argument("binaural: " + std::to_string(direct_sources) + " direct sources (0 to 64)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error("SOFA file '" + path + "': no such file");
  int filter_length = 0, err = 0;
  MYSOFA_EASY* easy = mysofa_open(path.c_str(), sample_rate, &filter_length, &err);
  if (!easy || err != MYSOFA_OK) {
    if (easy) mysofa_close(easy);
    throw std::runtime_error("SOFA file '" + path + "': " + mysofa_reason(err));
  }
  // Virtual speakers mirror-symmetric left/right (a golden-angle spiral and its mirror image), so
  // the decoder itself favours neither ear.
  std::vector<Vec> dirs = detail::fibonacci_sphere(std::max(vspk / 2, 8));
  for (std::size_t i = 0, n = dirs.size(); i < n; ++i) dirs.push_back(Vec(dirs[i][0], -dirs[i][1], dirs[i][2]));
  vspk = static_cast<int>(dirs.size());
  const auto d = ambisonic_decoder_matrix(order, dirs, AmbisonicDecoder::Method::sampling, true);
  // Each virtual speaker's HRIR pair, delays applied as whole samples.
  std::vector<float> left(static_cast<std::size_t>(filter_length)), right(static_cast<std::size_t>(filter_length));
  std::vector<std::vector<float>> h(static_cast<std::size_t>(vspk * 2));
  int longest = 0;
  for (int v = 0; v < vspk; ++v) {
    float dl = 0, dr = 0;
    const Vec u = dirs[static_cast<std::size_t>(v)];
    mysofa_getfilter_float(easy, u[0], u[1], u[2], left.data(), right.data(), &dl, &dr);
    const int sl = static_cast<int>(std::lround(dl * sample_rate)),
              sr = static_cast<int>(std::lround(dr * sample_rate));
    auto& hl = h[static_cast<std::size_t>(2 * v)];
    auto& hr = h[static_cast<std::size_t>(2 * v + 1)];
    hl.assign(static_cast<std::size_t>(sl), 0.0f);
    hl.insert(hl.end(), left.begin(), left.end());
    hr.assign(static_cast<std::size_t>(sr), 0.0f);
    hr.insert(hr.end(), right.begin(), right.end());
    longest = std::max({longest, static_cast<int>(hl.size()), static_cast<int>(hr.size())});
  }
  // The direct path's measurements: each pair as libmysofa gives it at its own direction (no
  // interpolation), split into an onset delay and the response from there.
  const MYSOFA_HRTF* hrtf = easy->hrtf;
  const int m_count = static_cast<int>(hrtf->M);
  std::vector<std::vector<float>> resp(static_cast<std::size_t>(2 * m_count));
  float latest = 0;
  int aligned_length = 0;
  for (int m = 0; m < m_count && direct_sources > 0; ++m) {
    const float* p = &hrtf->SourcePosition.values[3 * m];  // cartesian (mysofa_open converts), SOFA = ADM axes
    const Vec u = unit(Vec(p[0], p[1], p[2]));
    measured_.push_back(u);
    float dl = 0, dr = 0;
    mysofa_getfilter_float_nointerp(easy, u[0], u[1], u[2], left.data(), right.data(), &dl, &dr);
    for (int e = 0; e < 2; ++e) {
      const std::vector<float>& h = e == 0 ? left : right;
      float peak = 0;
      for (float x : h) peak = std::max(peak, std::fabs(x));
      int first = 0;
      while (first + 1 < filter_length && std::fabs(h[static_cast<std::size_t>(first)]) < 0.1f * peak) ++first;
      const int cut = std::max(first - 8, 0);
      onset_.push_back(static_cast<float>(cut) + (e == 0 ? dl : dr) * sample_rate);
      resp[static_cast<std::size_t>(2 * m + e)].assign(h.begin() + cut, h.end());
      latest = std::max(latest, onset_.back());
      aligned_length = std::max(aligned_length, filter_length - cut);
    }
  }
  mysofa_close(easy);
  // The cubic interpolation reads two samples past the delayed time: every delay ≥ 2 samples
  // (one latency for both ears, so the interaural difference stays).
  if (!onset_.empty()) {
    const float shift = std::max(0.0f, 2.0f - *std::min_element(onset_.begin(), onset_.end()));
    for (float& d : onset_) d += shift;
    latest += shift;
  }
  hrir_length_ = longest;
  partitions_ = (longest + block_ - 1) / block_;
  // Folded filters F_ke in time, then partitioned spectra.
  const int n2 = 2 * block_, cb = 2 * bins_;
  time_ = fftwf_alloc_real(static_cast<std::size_t>(n2));
  spectrum_ = reinterpret_cast<float*>(fftwf_alloc_complex(static_cast<std::size_t>(bins_)));
  pair_in_ = reinterpret_cast<float*>(fftwf_alloc_complex(static_cast<std::size_t>(n2)));
  pair_out_ = reinterpret_cast<float*>(fftwf_alloc_complex(static_cast<std::size_t>(n2)));
  // FFTW_ESTIMATE: the plan comes from FFTW's model, not from timing trials as with FFTW_MEASURE, so
  // every run rounds alike and gives the same bytes (the stage's CPU time: 0.046 s per 10 s against
  // 0.040 s measured; docs/audio.md, Speed).
  forward_ = fftwf_plan_dft_r2c_1d(n2, time_, reinterpret_cast<fftwf_complex*>(spectrum_), FFTW_ESTIMATE);
  auto* zi = reinterpret_cast<fftwf_complex*>(pair_in_);
  auto* zo = reinterpret_cast<fftwf_complex*>(pair_out_);
  pair_forward_ = fftwf_plan_dft_1d(n2, zi, zo, FFTW_FORWARD, FFTW_ESTIMATE);
  pair_inverse_ = fftwf_plan_dft_1d(n2, zi, zo, FFTW_BACKWARD, FFTW_ESTIMATE);
  filters_.assign(static_cast<std::size_t>(channels_ * 2 * partitions_ * cb), 0.0f);
  std::vector<float> f(static_cast<std::size_t>(partitions_ * block_));
  for (int k = 0; k < channels_; ++k)
    for (int e = 0; e < 2; ++e) {
      std::fill(f.begin(), f.end(), 0.0f);
      for (int v = 0; v < vspk; ++v) {
        const float w = d[static_cast<std::size_t>(v * channels_ + k)];
        const auto& hv = h[static_cast<std::size_t>(2 * v + e)];
        for (std::size_t i = 0; i < hv.size(); ++i) f[i] += w * hv[i];
      }
      for (int p = 0; p < partitions_; ++p) {
        std::fill(time_, time_ + n2, 0.0f);
        std::copy(f.begin() + p * block_, f.begin() + (p + 1) * block_, time_);
        fftwf_execute(static_cast<fftwf_plan>(forward_));
        // 1/(2B) of the unnormalised inverse folded in here
        float* dst = &filters_[static_cast<std::size_t>(((k * 2 + e) * partitions_ + p) * cb)];
        split(spectrum_, dst, bins_, static_cast<float>(n2));
      }
    }
  history_.assign(static_cast<std::size_t>(channels_ * n2), 0.0f);
  split_.assign(static_cast<std::size_t>(4 * cb), 0.0f);
  valid_.assign(static_cast<std::size_t>(4 * block_), 0.0f);
  fdl_.assign(static_cast<std::size_t>(channels_ * partitions_ * cb), 0.0f);
  direct_count_ = direct_sources;
  if (direct_count_ == 0) return;
  time2_ = fftwf_alloc_real(static_cast<std::size_t>(n2));
  direct_partitions_ = (aligned_length + block_ - 1) / block_;
  const int pc = direct_partitions_ * cb;
  aligned_.assign(static_cast<std::size_t>(m_count) * 2 * static_cast<std::size_t>(pc), 0.0f);
  for (int q = 0; q < 2 * m_count; ++q) {
    const auto& r = resp[static_cast<std::size_t>(q)];
    for (int p = 0; p < direct_partitions_; ++p) {
      std::fill(time_, time_ + n2, 0.0f);
      for (int i = 0; i < block_ && p * block_ + i < static_cast<int>(r.size()); ++i)
        time_[i] = r[static_cast<std::size_t>(p * block_ + i)];
      fftwf_execute(static_cast<fftwf_plan>(forward_));
      float* dst =
          &aligned_[static_cast<std::size_t>(q) * static_cast<std::size_t>(pc) + static_cast<std::size_t>(p * cb)];
      split(spectrum_, dst, bins_, static_cast<float>(n2));
    }
  }
  // The slot's input history: a block and the longest delay, 3 samples more for the interpolation.
  history_length_ = block_ + static_cast<int>(std::ceil(latest)) + 4;
  slots_.resize(static_cast<std::size_t>(direct_count_));
  for (Slot& sl : slots_) {
    sl.input.assign(static_cast<std::size_t>(history_length_), 0.0f);
    for (int e = 0; e < 2; ++e) {
      sl.last[static_cast<std::size_t>(e)].assign(static_cast<std::size_t>(block_), 0.0f);
      sl.fdl[static_cast<std::size_t>(e)].assign(static_cast<std::size_t>(pc), 0.0f);
      for (auto& f : sl.filter) f[static_cast<std::size_t>(e)].assign(static_cast<std::size_t>(pc), 0.0f);
    }
  }
  delayed_.assign(static_cast<std::size_t>(block_), 0.0f);
  frac_.assign(static_cast<std::size_t>(block_), 0.0f);
  whole_.assign(static_cast<std::size_t>(block_), 0);
  around_at_.push_back(0);
  for (int m = 0; m < m_count; ++m) {
    for (int j = 0; j < m_count; ++j) {
      const Vec d = measured_[static_cast<std::size_t>(j)] - measured_[static_cast<std::size_t>(m)];
      if (std::sqrt(dot(d, d)) < neighbourhood) around_.push_back(j);
    }
    around_at_.push_back(static_cast<int>(around_.size()));
  }
}

void BinauralRenderer::gains(const Vec& u, float spread, float* g, int& hint) const noexcept {
  AmbisonicEncoder::gains(u, spread, g, hint);
  for (int k = 0; k < direct_count_; ++k) g[channels_ + k] = 0.0f;
}

void BinauralRenderer::gains_batch(const float* ux, const float* uy, const float* uz, const float* spread, int* hint,
                                   int count, float* g, int stride, float* scratch) const noexcept {
  AmbisonicEncoder::gains_batch(ux, uy, uz, spread, hint, count, g, stride, scratch);
  for (int k = 0; k < direct_count_; ++k)
    for (int v = 0; v < count; ++v) g[(channels_ + k) * stride + v] = 0.0f;
}

void BinauralRenderer::direct(int slot, const Vec& u, bool fresh) noexcept {
  if (slot < 0 || slot >= direct_count_) return;
  Slot& s = slots_[static_cast<std::size_t>(slot)];
  s.u = u;
  s.fresh = s.fresh || fresh;
  s.idle = 0;
}

// The filter for u: the three nearest measurements weighted by 1/θ_i − 1/θ_4 (θ chord distances).
// The nearest four are searched first among the neighbours of `nearest` (the last search's nearest
// h): every measurement m outside them has |m − h| ≥ R, so |m − u| ≥ R − |u − h| by the triangle
// inequality, and when that exceeds the fourth distance found (with a margin for rounding) no such m
// can be among the four: the result is the whole search's, in the same order. Otherwise all are searched.
void BinauralRenderer::filter_for(const Vec& u, std::array<std::vector<float>, 2>& f, std::array<float, 2>& delay,
                                  int& nearest) const noexcept {
  int near[4] = {0, 0, 0, 0};
  float dist[4] = {1e9f, 1e9f, 1e9f, 1e9f};
  auto consider = [&](int m) {
    const Vec d = measured_[static_cast<std::size_t>(m)] - u;
    float c = dot(d, d);
    if (c >= dist[3]) return;
    int at = 3;
    for (; at > 0 && dist[at - 1] > c; --at) dist[at] = dist[at - 1], near[at] = near[at - 1];
    dist[at] = c, near[at] = m;
  };
  bool found = false;
  if (nearest >= 0) {
    const auto h = static_cast<std::size_t>(nearest);
    for (int j = around_at_[h]; j < around_at_[h + 1]; ++j) consider(around_[static_cast<std::size_t>(j)]);
    const Vec dh = measured_[static_cast<std::size_t>(nearest)] - u;
    found = std::sqrt(dist[3]) < neighbourhood - std::sqrt(dot(dh, dh)) - 1e-4f;
  }
  if (!found) {
    for (float& d : dist) d = 1e9f;
    for (int m = 0; m < static_cast<int>(measured_.size()); ++m) consider(m);
  }
  nearest = near[0];
  float w[3], sum = 0;
  const float far = std::sqrt(dist[3]);
  for (int i = 0; i < 3; ++i) {
    const float t = std::sqrt(dist[i]);
    w[i] = t < 1e-6f ? (i == 0 ? 1.0f : 0.0f) : 1.0f / t - 1.0f / far;
    if (std::sqrt(dist[0]) < 1e-6f && i > 0) w[i] = 0.0f;  // on a measurement: that one alone
    sum += w[i];
  }
  if (!(sum > 0)) w[0] = 1, w[1] = w[2] = 0, sum = 1;  // four equidistant: the nearest found
  const int pc = direct_partitions_ * 2 * bins_;
  for (int e = 0; e < 2; ++e) {
    float* out = f[static_cast<std::size_t>(e)].data();
    float wi[3];
    const float* a[3];
    int terms = 0;
    delay[static_cast<std::size_t>(e)] = 0;
    for (int i = 0; i < 3; ++i) {
      if (w[i] == 0.0f) continue;
      wi[terms] = w[i] / sum;
      a[terms++] = &aligned_[static_cast<std::size_t>(2 * near[i] + e) * static_cast<std::size_t>(pc)];
      delay[static_cast<std::size_t>(e)] += wi[terms - 1] * onset_[static_cast<std::size_t>(2 * near[i] + e)];
    }
    // Σ w_i a_i summed from 0 in the order of the terms, one pass over the filter (each bin in a register)
    if (terms == 1)
      for (int j = 0; j < pc; ++j) out[j] = 0.0f + wi[0] * a[0][j];
    else if (terms == 2)
      for (int j = 0; j < pc; ++j) out[j] = 0.0f + wi[0] * a[0][j] + wi[1] * a[1][j];
    else
      for (int j = 0; j < pc; ++j) out[j] = 0.0f + wi[0] * a[0][j] + wi[1] * a[1][j] + wi[2] * a[2][j];
  }
}

// One slot's block: the ears' fractional delays, then the partitioned convolution with the slot's
// filter (crossfaded into the next one when the direction changed), added to the ears.
void BinauralRenderer::render_direct(Slot& s, const float* in, float* const* out) noexcept {
  const int n = block_, cb = 2 * bins_;
  float* hist = s.input.data();
  std::memmove(hist, hist + n, sizeof(float) * static_cast<std::size_t>(history_length_ - n));
  std::memcpy(hist + history_length_ - n, in, sizeof(float) * static_cast<std::size_t>(n));
  bool crossfade = false;
  if (s.fresh) {  // a new source: its filter at once, no ramp from the last one's
    filter_for(s.u, s.filter[static_cast<std::size_t>(s.cur)], s.delay_to, s.nearest);
    s.delay = s.delay_to;
    s.u_filter = s.u;
    for (int e = 0; e < 2; ++e) {
      std::fill(s.fdl[static_cast<std::size_t>(e)].begin(), s.fdl[static_cast<std::size_t>(e)].end(), 0.0f);
      std::fill(s.last[static_cast<std::size_t>(e)].begin(), s.last[static_cast<std::size_t>(e)].end(), 0.0f);
    }
    s.fresh = false;
  } else if (s.u[0] != s.u_filter[0] || s.u[1] != s.u_filter[1] || s.u[2] != s.u_filter[2]) {
    filter_for(s.u, s.filter[static_cast<std::size_t>(1 - s.cur)], s.delay_to, s.nearest);
    s.u_filter = s.u;
    crossfade = true;
  }
  s.fdl_at = (s.fdl_at + 1) % direct_partitions_;
  const int newest = history_length_ - 1;  // index of this block's last sample
  for (int e = 0; e < 2; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    // x_e[i] = x(t_i − d_i), d_i ramped from the last block's delay to this one's, by 4-point
    // cubic Hermite (Catmull–Rom) interpolation between the four samples round t_i − d_i.
    const float d0 = s.delay[ue], dd = (s.delay_to[ue] - d0) / static_cast<float>(n);
    float* frac = frac_.data();
    int* whole = whole_.data();
    for (int i = 0; i < n; ++i) {
      const float pos = static_cast<float>(newest - (n - 1 - i)) - (d0 + dd * static_cast<float>(i + 1));
      whole[i] = static_cast<int>(std::floor(pos));
      frac[i] = pos - static_cast<float>(whole[i]);
    }
    // The read position less i is constant over runs of the block (the delay moves by a fraction of a
    // sample per block, so one run or two): each run reads consecutive samples, and vectorises.
    for (int i0 = 0; i0 < n;) {
      const int off = whole[i0] - i0;
      int i1 = i0 + 1;
      while (i1 < n && whole[i1] - i1 == off) ++i1;
      const float* __restrict h = hist + off;
      float* __restrict x = delayed_.data();
      for (int i = i0; i < i1; ++i) {
        const float t = frac[i];
        const float xm = h[i - 1], x0 = h[i], x1 = h[i + 1], x2 = h[i + 2];
        x[i] = x0 + t * (0.5f * (x1 - xm) +
                         t * (xm - 2.5f * x0 + 2.0f * x1 - 0.5f * x2 + t * (1.5f * (x0 - x1) + 0.5f * (x2 - xm))));
      }
      i0 = i1;
    }
    float* block = e == 0 ? time_ : time2_;  // [the last delayed block, this one]
    std::memcpy(block, s.last[ue].data(), sizeof(float) * static_cast<std::size_t>(n));
    std::memcpy(block + n, delayed_.data(), sizeof(float) * static_cast<std::size_t>(n));
    std::memcpy(s.last[ue].data(), delayed_.data(), sizeof(float) * static_cast<std::size_t>(n));
  }
  const auto at_now = static_cast<std::size_t>(s.fdl_at * cb);
  forward_pair(time_, time2_, &s.fdl[0][at_now], &s.fdl[1][at_now]);
  // The sums of products with the current filter (and the new one, crossfading), per ear; then
  // both ears' blocks through one inverse FFT per filter.
  const int passes = crossfade ? 2 : 1;
  for (int pass = 0; pass < passes; ++pass) {
    for (int e = 0; e < 2; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      float* sum = &split_[static_cast<std::size_t>((2 * pass + e) * cb)];
      const float* filter = s.filter[static_cast<std::size_t>(pass == 0 ? s.cur : 1 - s.cur)][ue].data();
      std::fill(sum, sum + cb, 0.0f);
      Products sp{sum, bins_};
      for (int p = 0; p < direct_partitions_; ++p) {
        const int at = (s.fdl_at - p + direct_partitions_) % direct_partitions_;
        sp.add(&s.fdl[ue][static_cast<std::size_t>(at * cb)], filter + p * cb);
      }
      sp.flush();
    }
    const auto q = static_cast<std::size_t>(2 * pass);
    inverse_pair(&split_[q * cb], &split_[(q + 1) * cb], &valid_[q * n], &valid_[(q + 1) * n]);
  }
  for (int e = 0; e < 2; ++e) {
    float* o = out[e];
    const float* y = &valid_[static_cast<std::size_t>(e * n)];  // the current filter's
    const float* y2 = &valid_[static_cast<std::size_t>((2 + e) * n)];  // the new one's
    if (!crossfade) {
      for (int i = 0; i < n; ++i) o[i] += y[i];
    } else {  // from the last filter to the new one across the block
      for (int i = 0; i < n; ++i) {
        const float a = static_cast<float>(i + 1) / static_cast<float>(n);
        o[i] += y[i] + a * (y2[i] - y[i]);
      }
    }
  }
  if (crossfade) s.cur = 1 - s.cur;
  s.delay = s.delay_to;
}

BinauralRenderer::~BinauralRenderer() {
  for (void* plan : {forward_, pair_forward_, pair_inverse_})
    if (plan) fftwf_destroy_plan(static_cast<fftwf_plan>(plan));
  fftwf_free(time_);
  fftwf_free(spectrum_);
  fftwf_free(pair_in_);
  fftwf_free(pair_out_);
  fftwf_free(time2_);
}

// Two real blocks a, b of 2B through one complex FFT of z = a + i b, and their half spectra (split)
// out of it: A_k = (Z_k + conj Z_{N−k}) / 2, B_k = (Z_k − conj Z_{N−k}) / 2i (N = 2B, k ≤ B). One
// complex FFT of N costs less than two real ones here (FFTW: ~210 ns against 2 × ~275).
void BinauralRenderer::forward_pair(const float* a, const float* b, float* fa, float* fb) noexcept {
  const int n2 = 2 * block_;
  for (int i = 0; i < n2; ++i) pair_in_[2 * i] = a[i], pair_in_[2 * i + 1] = b ? b[i] : 0.0f;
  fftwf_execute(static_cast<fftwf_plan>(pair_forward_));
  const float* z = pair_out_;
  for (int k = 0; k < bins_; ++k) {
    const int m = k == 0 ? 0 : n2 - k;
    const float zr = z[2 * k], zi = z[2 * k + 1], mr = z[2 * m], mi = z[2 * m + 1];
    fa[k] = 0.5f * (zr + mr), fa[bins_ + k] = 0.5f * (zi - mi);
    if (fb) fb[k] = 0.5f * (zi + mi), fb[bins_ + k] = 0.5f * (mr - zr);
  }
}

// The inverse: two half spectra (split, Hermitian) through one complex inverse FFT of
// Z_k = A_k + i B_k, Z_{N−k} = conj A_k + i conj B_k, whose real and imaginary parts are a and b
// (unnormalised, as FFTW's c2r; the imaginary parts of bins 0 and B are taken as 0, as c2r does);
// the valid half of each (overlap-save: samples B … 2B − 1) into va, vb.
void BinauralRenderer::inverse_pair(const float* fa, const float* fb, float* va, float* vb) noexcept {
  const int n2 = 2 * block_;
  float* z = pair_in_;
  for (int k = 0; k < bins_; ++k) {
    const bool edge = k == 0 || k == block_;
    const float ar = fa[k], ai = edge ? 0.0f : fa[bins_ + k], br = fb[k], bi = edge ? 0.0f : fb[bins_ + k];
    z[2 * k] = ar - bi, z[2 * k + 1] = ai + br;
    if (!edge) z[2 * (n2 - k)] = ar + bi, z[2 * (n2 - k) + 1] = br - ai;
  }
  fftwf_execute(static_cast<fftwf_plan>(pair_inverse_));
  const float* y = pair_out_ + 2 * block_;
  for (int i = 0; i < block_; ++i) va[i] = y[2 * i], vb[i] = y[2 * i + 1];
}

void BinauralRenderer::finish(float* const* bus, float* const* out, int frames) noexcept {
  if (frames != block_) {
    for (int e = 0; e < 2; ++e) std::fill(out[e], out[e] + std::max(frames, 0), 0.0f);
    return;
  }
  const int n2 = 2 * block_, cb = 2 * bins_;
  slot_ = (slot_ + 1) % partitions_;
  // Spectra of [previous block, this block] per channel into the frequency delay line, two
  // channels an FFT.
  for (int k = 0; k < channels_; ++k) {
    float* hist = &history_[static_cast<std::size_t>(k * n2)];
    std::memmove(hist, hist + block_, sizeof(float) * static_cast<std::size_t>(block_));
    std::memcpy(hist + block_, bus[k], sizeof(float) * static_cast<std::size_t>(block_));
  }
  for (int k = 0; k < channels_; k += 2) {
    const bool two = k + 1 < channels_;  // an odd count: the last one with silence beside it
    const auto h = [&](int c) { return &history_[static_cast<std::size_t>(c * n2)]; };
    const auto f = [&](int c) { return &fdl_[static_cast<std::size_t>((c * partitions_ + slot_) * cb)]; };
    forward_pair(h(k), two ? h(k + 1) : nullptr, f(k), two ? f(k + 1) : nullptr);
  }
  for (int e = 0; e < 2; ++e) {
    float* sum = &split_[static_cast<std::size_t>(e * cb)];
    std::fill(sum, sum + cb, 0.0f);
    Products sp{sum, bins_};
    for (int k = 0; k < channels_; ++k)
      for (int p = 0; p < partitions_; ++p) {
        const int s = (slot_ - p + partitions_) % partitions_;
        sp.add(&fdl_[static_cast<std::size_t>((k * partitions_ + s) * cb)],
               &filters_[static_cast<std::size_t>(((k * 2 + e) * partitions_ + p) * cb)]);
      }
    sp.flush();
  }
  inverse_pair(split_.data(), &split_[static_cast<std::size_t>(cb)], out[0], out[1]);
  // The direct slots in use, and those whose source left within the tail (still ringing).
  for (int k = 0; k < direct_count_; ++k) {
    Slot& sl = slots_[static_cast<std::size_t>(k)];
    if (sl.idle < direct_tail_blocks()) render_direct(sl, bus[channels_ + k], out);
    if (sl.idle < (1 << 20)) ++sl.idle;
  }
}

}  // namespace versor::audio
