// Binaural rendering from a SOFA set of head-related impulse responses (libmysofa, resampled to the
// engine's rate), in two parts.
//
// The bed: an Ambisonic bus decoded (sampling decoder, max-rE) to V virtual speakers spread evenly
// over the sphere, each convolved with the HRIR pair measured nearest its direction. Decoding and
// convolution are linear, so they are folded at set-up into one filter per (ACN channel k, ear e):
//   F_ke = Σ_v D_vk · h_ve,   ear_e = Σ_k F_ke ∗ bus_k
// by uniformly-partitioned overlap-save convolution (FFTW, FFT size 2B for blocks of B, a frequency
// delay line per channel; two real blocks a complex FFT, spectra kept split into real and imaginary
// parts). Its cost depends on the order and the HRIR length, never on the voices;
// but an order-3 decode blurs the interaural cues (at 90°: ITD 0.51 ms, ILD 15.8 dB against the
// KEMAR set's own 0.72 ms, 11.8 dB; docs/audio.md).
//
// The direct path, for the engine's K nearest sources (Spatialiser::direct_slots): each slot is a
// bus channel carrying one source alone, rendered with the HRIRs themselves. At set-up every
// measured pair is split into its onset delay δ_me (the first sample reaching 10 % of its peak, less
// 8) and the response from there, a_me, kept as partitioned spectra. For a direction u the three
// nearest measurements m_i (chord distances θ_1 ≤ θ_2 ≤ θ_3 ≤ θ_4; searched among the last nearest's
// neighbours when the triangle inequality proves that finds them, else among all) are weighted
//   w_i ∝ 1/θ_i − 1/θ_4      (continuous as u moves, and the measurement itself where u is one),
// the aligned responses and the delays interpolated apart (Σ w_i a, Σ w_i δ, so two onsets never
// comb), the delay applied by a 4-point cubic Hermite (Catmull–Rom) fractional delay ramped
// across the block, and, when the direction has changed, the block convolved with the last filter
// and the new one and crossfaded linearly across it. At a measured direction the rendered pair is the measured one.
//
//   versor::audio::BinauralRenderer bin(3, versor::audio::BinauralRenderer::default_sofa_path(), 48000, 128);
//   // bus_channels() == 16 + 8 (the bed, then 8 direct slots), output_channels() == 2;
//   // throws std::runtime_error for a bad SOFA file
#pragma once
#include <array>
#include <string>
#include <vector>
#include <versor/audio/ambisonics.hpp>

namespace versor::audio {

class BinauralRenderer final : public AmbisonicEncoder {
 public:
  BinauralRenderer(int order, const std::string& sofa_path, float sample_rate, int block_size,
                   int virtual_speakers = 50, int direct_sources = 8);
  ~BinauralRenderer() override;
  BinauralRenderer(const BinauralRenderer&) = delete;
  BinauralRenderer& operator=(const BinauralRenderer&) = delete;

  [[nodiscard]] int bus_channels() const noexcept override { return channels_ + direct_count_; }
  [[nodiscard]] int output_channels() const noexcept override { return 2; }
  [[nodiscard]] ChannelLabels channel_labels() const override { return stereo_labels(); }
  // The bed's gains (AmbiX), nothing on the direct channels.
  void gains(const Vec& direction, float spread, float* g, int& hint) const noexcept override;
  void gains_batch(const float* ux, const float* uy, const float* uz, const float* spread, int* hint, int count,
                   float* g, int stride, float* scratch) const noexcept override;
  [[nodiscard]] int direct_slots() const noexcept override { return direct_count_; }
  [[nodiscard]] int direct_channel(int slot) const noexcept override { return channels_ + slot; }
  [[nodiscard]] int direct_tail_blocks() const noexcept override { return direct_partitions_ + 2; }
  void direct(int slot, const Vec& direction, bool fresh) noexcept override;
  // frames must equal the block size given at construction (otherwise silence).
  void finish(float* const* bus, float* const* out, int frames) noexcept override;

  [[nodiscard]] static std::string default_sofa_path() { return "/usr/share/libmysofa/default.sofa"; }
  [[nodiscard]] int hrir_length() const noexcept { return hrir_length_; }
  [[nodiscard]] int partitions() const noexcept { return partitions_; }
  [[nodiscard]] int measurements() const noexcept { return static_cast<int>(measured_.size()); }

 private:
  struct Slot {
    bool fresh = false, changed = false;
    int idle = 1 << 20;  // blocks since direct() last named the slot; rendered while < the tail
    int cur = 0;         // which of filter[] is current
    int nearest = -1;    // the measurement nearest the last filter's direction (where the next search starts)
    int fdl_at = 0;
    Vec u{1, 0, 0}, u_filter{2, 0, 0};                        // the direction given, and the one filter[cur] is for
    std::array<float, 2> delay{0, 0}, delay_to{0, 0};         // the ears' delays (samples): last block's, this one's
    std::vector<float> input;                                 // the last history_ samples of the slot's channel
    std::array<std::vector<float>, 2> last;                   // each ear's delayed previous block
    std::array<std::vector<float>, 2> fdl;                    // each ear: partitions × 2(B+1), split
    std::array<std::array<std::vector<float>, 2>, 2> filter;  // [which][ear]: partitions × 2(B+1)
  };
  void filter_for(const Vec& u, std::array<std::vector<float>, 2>& f, std::array<float, 2>& delay,
                  int& nearest) const noexcept;
  void render_direct(Slot& s, const float* in, float* const* out) noexcept;
  void forward_pair(const float* a, const float* b, float* fa, float* fb) noexcept;  // b, fb may be null
  void inverse_pair(const float* fa, const float* fb, float* va, float* vb) noexcept;

  int block_, bins_, partitions_ = 0, hrir_length_ = 0, channels_, slot_ = 0;
  void* forward_ = nullptr;       // fftwf_plan: real, 2B (set-up)
  void* pair_forward_ = nullptr;  // complex, 2B, pair_in_ → pair_out_ (two real blocks at once)
  void* pair_inverse_ = nullptr;
  float* time_ = nullptr;         // 2B, fftwf_malloc
  float* spectrum_ = nullptr;     // 2 (B+1) interleaved complex
  float* time2_ = nullptr;        // 2B
  float* pair_in_ = nullptr;      // 2B complex
  float* pair_out_ = nullptr;     // 2B complex
  std::vector<float> history_;  // channels × 2B: previous and current block
  std::vector<float> split_;    // 4 × 2 (B+1): sums of products, split (B+1 real parts, B+1 imaginary)
  std::vector<float> valid_;    // 4 × B: the direct path's output blocks (2 ears × 2 filters)
  std::vector<float> filters_;  // channels × 2 ears × partitions × 2(B+1), split (binaural.cpp)
  std::vector<float> fdl_;      // channels × partitions × 2(B+1), split
  // The direct path.
  int direct_count_ = 0, direct_partitions_ = 0, history_length_ = 0;
  std::vector<Vec> measured_;   // M directions (ADM, unit)
  std::vector<float> onset_;    // M × 2 ears: δ_me in samples
  std::vector<float> aligned_;  // M × 2 ears × direct_partitions_ × 2(B+1): a_me's spectra, 1/(2B) folded in
  std::vector<int> around_, around_at_;  // each measurement's neighbours within neighbourhood_ (CSR, by index)
  std::vector<Slot> slots_;
  std::vector<float> delayed_, frac_;  // B: the delayed block; each sample's fractional read position
  std::vector<int> whole_;             // B: and its whole part
};

}  // namespace versor::audio
