// Sound fields: an Ambisonic bed (AmbiX, orders 1–3) played by the engine and moved by a sphere versor
// (sphere_versor.hpp) — turned by rotors, warped by boosts — through any spatialiser it has
// (docs/audio.md, Sound fields).
//
// Each block, with V(t) the versor's path (normalised linear interpolation between the states the
// engine thread sets, like a source's path) and g(t) the gain, the field's K channels b become
//   bus += T b,   T = g · F · M(V),   ramped linearly across the block from the last block's T,
// M from field_matrix.hpp (the rotation recursion for rotors, the projection for other sphere maps)
// and F the bus's reading of a field: the identity into the first channels of an Ambisonic bus (AmbiX
// out, decoders, the binaural bed: a lower-order bus drops the higher degrees), and for stereo and VBAP
// the field decoded to the 32 virtual sources of the degree-7 t-design (a sampling decoder with max-rE
// weights) panned by the spatialiser, scaled so a plane wave's power averages 1 over the sphere.
//
// Input: an AmbiX file (AmbixStream: libsndfile, read ahead on a reader thread into a lock-free ring;
// the audio thread takes what is there and never waits: a shortfall is silence, counted as an underrun),
// or the engine's own Ambisonic bus (the voices' mix, transformed in place before the bus is finished).
//
//   auto field = std::make_unique<versor::audio::SoundField>(
//       std::make_unique<versor::audio::AmbixStream>("forest.wav", 48000, true));
//   engine.attach_field(field.get());                    // set-up: prepares it for the spatialiser
//   field->set(versor::audio::sphere_rotor(r), 0.5f, t); // any thread but the audio one, each frame
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>
#include <versor/audio/field_matrix.hpp>
#include <versor/audio/snapshot.hpp>
#include <versor/audio/spatialiser.hpp>

struct sf_private_tag;

namespace versor::audio {

// An AmbiX file read ahead from disk. The order is that of the channel count, (N+1)² for N = 1, 2, 3.
class AmbixStream {
 public:
  // Throws std::runtime_error naming the file: unreadable, a channel count that is no order's, a sample
  // rate other than the engine's.
  AmbixStream(const std::string& path, int sample_rate, bool loop, double ring_seconds = 0.5);
  ~AmbixStream();
  AmbixStream(const AmbixStream&) = delete;
  AmbixStream& operator=(const AmbixStream&) = delete;

  [[nodiscard]] int order() const noexcept { return order_; }
  [[nodiscard]] int channels() const noexcept { return channels_; }
  [[nodiscard]] std::int64_t file_frames() const noexcept { return file_frames_; }
  // Audio thread: `frames` frames into planar out[0 … channels); what is not there is zero.
  void pull(float* const* out, int frames) noexcept;
  // Not the audio thread: waits until `frames` frames are ready or the file has ended (offline renders,
  // which must not underrun: the same inputs give the same bytes).
  void wait_ready(int frames) const noexcept;
  // Blocks that came up short before the file's end, and the frames missing.
  [[nodiscard]] std::uint64_t underruns() const noexcept { return underruns_.load(std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t frames_missed() const noexcept { return missed_.load(std::memory_order_relaxed); }
  [[nodiscard]] bool ended() const noexcept;  // not looping, read to the end and played out

 private:
  void read_ahead();
  std::string path_;
  sf_private_tag* file_ = nullptr;
  int channels_ = 0, order_ = 0;
  std::int64_t file_frames_ = 0;
  bool loop_;
  std::vector<float> ring_, chunk_;
  std::size_t capacity_ = 0;                      // frames
  alignas(64) std::atomic<std::size_t> head_{0};  // frames written (reader thread)
  alignas(64) std::atomic<std::size_t> tail_{0};  // frames taken (audio thread)
  std::atomic<bool> eof_{false}, running_{true};
  std::atomic<std::uint64_t> underruns_{0}, missed_{0};
  std::thread reader_;
};

class SoundField {
 public:
  enum class Input : std::uint8_t { file, bus };
  // A field played from an AmbiX file.
  explicit SoundField(std::unique_ptr<AmbixStream> stream, hoa::Weight weight = hoa::Weight::dominance);
  // The engine's own Ambisonic bus of this order (its first (order+1)² channels), moved in place.
  SoundField(int order, hoa::Weight weight = hoa::Weight::dominance);
  SoundField(const SoundField&) = delete;
  SoundField& operator=(const SoundField&) = delete;

  [[nodiscard]] Input input() const noexcept { return input_; }
  [[nodiscard]] int order() const noexcept { return order_; }
  [[nodiscard]] AmbixStream* stream() noexcept { return stream_.get(); }
  // Set-up (Engine::attach_field calls it): F for the spatialiser, the scratch for the block size.
  // Throws std::invalid_argument for a bus field on a bus that is not Ambisonic or is of lower order.
  void prepare(const Spatialiser& spatialiser, int block_size);
  // The versor (unit or not: normalised here) and the linear gain the field has at sample time t; the
  // path runs from where it is when the audio thread takes this to there. Any one non-audio thread.
  void set(const SphereVersor& v, float gain, std::int64_t t) noexcept;
  void set_weight(hoa::Weight w) noexcept { weight_.store(w, std::memory_order_relaxed); }

  // Audio thread: one block (segment) [now, now + frames) added to / transformed on the bus.
  void render(float* const* bus, std::int64_t now, int frames) noexcept;
  // The matrix T the last block ended with (bus rows × field channels, row-major), for tests.
  [[nodiscard]] const std::vector<float>& last_matrix() const noexcept { return t_now_; }

 private:
  struct Target {
    SphereVersor v{1.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    float gain = 1;
    std::int64_t time = 0;
  };
  void update_matrix(std::int64_t end) noexcept;

  Input input_;
  int order_, channels_, rows_ = 0, block_ = 0;
  bool identity_bus_ = true, steady_ = false;
  std::atomic<hoa::Weight> weight_;
  hoa::Weight weight_used_;
  std::unique_ptr<AmbixStream> stream_;
  hoa::SphereMapper mapper_;
  TripleBuffer<Target> targets_;
  SphereVersor from_{1.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, to_{1.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  float gain_from_ = 1, gain_to_ = 1;
  std::int64_t t_from_ = 0, t_to_ = 0;
  std::vector<float> f_;               // rows × K: F
  std::vector<double> m_;              // K × K
  std::vector<float> t_prev_, t_now_;  // rows × K
  std::vector<float> input_storage_;
  std::vector<float*> in_;
};

namespace hoa {
// out_r += Σ_c m_rc in_c over n samples (m row-major rows × cols).
void apply_matrix(const float* m, int rows, int cols, const float* const* in, float* const* out, int n) noexcept;
// The same with the matrix moving linearly from a (before the first sample) to b (at the last).
void apply_ramped(const float* a, const float* b, int rows, int cols, const float* const* in, float* const* out,
                  int n) noexcept;
}  // namespace hoa

}  // namespace versor::audio
