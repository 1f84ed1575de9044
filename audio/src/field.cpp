// Sound fields: the AmbiX reader and the per-block transform (field.hpp).
#include <sndfile.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <versor/audio/ambisonics.hpp>
#include <versor/audio/detail/t_design.hpp>
#include <versor/audio/field.hpp>

namespace versor::audio {

namespace {
constexpr std::size_t chunk_frames = 1024;
}

AmbixStream::AmbixStream(const std::string& path, int sample_rate, bool loop, double ring_seconds)
    : path_(path), loop_(loop) {
  SF_INFO info{};
  file_ = sf_open(path.c_str(), SFM_READ, &info);
  if (!file_) throw std::runtime_error("sound field '" + path + "': cannot read it (" + sf_strerror(nullptr) + ")");
  channels_ = info.channels;
  file_frames_ = info.frames;
  for (int n = 1; n <= hoa::max_field_order; ++n)
    if (channels_ == (n + 1) * (n + 1)) order_ = n;
  const auto fail = [&](const std::string& why) {
    sf_close(file_);
    file_ = nullptr;
    throw std::runtime_error("sound field '" + path + "': " + why);
  };
  if (order_ == 0)
    fail("it has " + std::to_string(channels_) +
         " channels; an AmbiX bed of order 1, 2 or 3 has (N+1)² = 4, 9 or 16 (ACN, SN3D)");
  if (info.samplerate != sample_rate)
    fail("its sample rate is " + std::to_string(info.samplerate) + " Hz, the engine's " + std::to_string(sample_rate) +
         " Hz (resample the file)");
  if (info.frames <= 0) fail("it holds no frames");
  capacity_ = std::max<std::size_t>(4 * chunk_frames, static_cast<std::size_t>(ring_seconds * sample_rate));
  ring_.assign(capacity_ * static_cast<std::size_t>(channels_), 0.0f);
  chunk_.assign(chunk_frames * static_cast<std::size_t>(channels_), 0.0f);
  read_ahead();  // the ring starts full: playback never begins with an underrun
  reader_ = std::thread([this] {
    while (running_.load(std::memory_order_acquire)) {
      const std::size_t before = head_.load(std::memory_order_relaxed);
      read_ahead();
      if (head_.load(std::memory_order_relaxed) == before) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
}

AmbixStream::~AmbixStream() {
  running_.store(false, std::memory_order_release);
  if (reader_.joinable()) reader_.join();
  if (file_) sf_close(file_);
}

// Reader thread (and the constructor): fills the ring in chunks while there is room.
void AmbixStream::read_ahead() {
  const std::size_t k = static_cast<std::size_t>(channels_);
  while (!eof_.load(std::memory_order_relaxed)) {
    const std::size_t head = head_.load(std::memory_order_relaxed), tail = tail_.load(std::memory_order_acquire);
    const std::size_t room = capacity_ - (head - tail);
    if (room < chunk_frames) return;
    sf_count_t got = sf_readf_float(file_, chunk_.data(), static_cast<sf_count_t>(chunk_frames));
    if (got < static_cast<sf_count_t>(chunk_frames)) {
      if (loop_) {
        sf_seek(file_, 0, SEEK_SET);
        if (got == 0) continue;
      } else if (got <= 0) {
        eof_.store(true, std::memory_order_release);
        return;
      }
    }
    for (sf_count_t f = 0; f < got; ++f) {
      const std::size_t at = ((head + static_cast<std::size_t>(f)) % capacity_) * k;
      std::copy_n(&chunk_[static_cast<std::size_t>(f) * k], k, &ring_[at]);
    }
    head_.store(head + static_cast<std::size_t>(got), std::memory_order_release);
  }
}

void AmbixStream::pull(float* const* out, int frames) noexcept {
  const std::size_t tail = tail_.load(std::memory_order_relaxed), head = head_.load(std::memory_order_acquire);
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(frames), head - tail);
  const std::size_t k = static_cast<std::size_t>(channels_);
  for (std::size_t f = 0; f < n; ++f) {
    const float* frame = &ring_[((tail + f) % capacity_) * k];
    for (std::size_t c = 0; c < k; ++c) out[c][f] = frame[c];
  }
  for (std::size_t c = 0; c < k; ++c) std::fill(out[c] + n, out[c] + frames, 0.0f);
  tail_.store(tail + n, std::memory_order_release);
  if (n < static_cast<std::size_t>(frames) && !eof_.load(std::memory_order_acquire)) {
    underruns_.fetch_add(1, std::memory_order_relaxed);
    missed_.fetch_add(static_cast<std::size_t>(frames) - n, std::memory_order_relaxed);
  }
}

void AmbixStream::wait_ready(int frames) const noexcept {
  while (!eof_.load(std::memory_order_acquire) &&
         head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_relaxed) <
             static_cast<std::size_t>(frames))
    std::this_thread::sleep_for(std::chrono::microseconds(200));
}

bool AmbixStream::ended() const noexcept {
  return eof_.load(std::memory_order_acquire) &&
         head_.load(std::memory_order_acquire) == tail_.load(std::memory_order_relaxed);
}

// --- the transform ----------------------------------------------------------------------------------

SoundField::SoundField(std::unique_ptr<AmbixStream> stream, hoa::Weight weight)
    : input_(Input::file),
      order_(stream ? stream->order() : 1),
      channels_(hoa::channels(order_)),
      weight_(weight),
      weight_used_(weight),
      stream_(std::move(stream)),
      mapper_(order_),
      targets_([](Target&) {}) {
  if (!stream_) throw std::invalid_argument("sound field: no stream");
}

SoundField::SoundField(int order, hoa::Weight weight)
    : input_(Input::bus),
      order_(order),
      channels_(hoa::channels(order)),
      weight_(weight),
      weight_used_(weight),
      mapper_(order),
      targets_([](Target&) {}) {}

void SoundField::prepare(const Spatialiser& spatialiser, int block_size) {
  block_ = block_size;
  const auto* ambi = dynamic_cast<const AmbisonicEncoder*>(&spatialiser);
  const int k = channels_;
  if (ambi) {
    // The first channels of the bus are AmbiX of the spatialiser's order: the identity (truncated).
    identity_bus_ = true;
    rows_ = std::min(k, hoa::channels(ambi->order()));
    f_.assign(static_cast<std::size_t>(rows_ * k), 0.0f);
    for (int r = 0; r < rows_; ++r) f_[static_cast<std::size_t>(r * k + r)] = 1.0f;
  } else {
    if (input_ == Input::bus)
      throw std::invalid_argument(
          "sound field: the engine's bus is not Ambisonic (a bus field needs AmbiX, an "
          "Ambisonic decode or binaural)");
    // F = G D: the sampling decoder (2n+1) a_n Y_k(u_i)/P to the degree-7 design's directions, each panned.
    identity_bus_ = false;
    rows_ = spatialiser.bus_channels();
    f_.assign(static_cast<std::size_t>(rows_ * k), 0.0f);
    const auto& d = detail::t_designs().front();
    const int p = 2 * d.pairs;
    std::vector<float> g(static_cast<std::size_t>(rows_));
    double y[hoa::max_field_channels];
    for (int i = 0; i < p; ++i) {
      const double s = i < d.pairs ? 1.0 : -1.0;
      const double* q = d.points + 3 * (i % d.pairs);
      const double u[3] = {s * q[0], s * q[1], s * q[2]};
      hoa::sn3d(order_, u, y);
      int hint = 0;
      spatialiser.gains(Vec(static_cast<float>(u[0]), static_cast<float>(u[1]), static_cast<float>(u[2])), 0.0f,
                        g.data(), hint);
      for (int r = 0; r < rows_; ++r)
        for (int c = 0; c < k; ++c)
          f_[static_cast<std::size_t>(r * k + c)] +=
              static_cast<float>(g[static_cast<std::size_t>(r)] * (2 * hoa::degree_of(c) + 1) *
                                 hoa::max_re_weight(hoa::degree_of(c), order_) * y[c] / p);
    }
    // A plane wave's power Σ_r (F Y(u))_r², averaged over the design (exact: degree 2N ≤ 7 is not needed
    // exactly, the mean is a normalisation), made 1.
    double power = 0;
    for (int i = 0; i < p; ++i) {
      const double s = i < d.pairs ? 1.0 : -1.0;
      const double* q = d.points + 3 * (i % d.pairs);
      const double u[3] = {s * q[0], s * q[1], s * q[2]};
      hoa::sn3d(order_, u, y);
      for (int r = 0; r < rows_; ++r) {
        double o = 0;
        for (int c = 0; c < k; ++c) o += f_[static_cast<std::size_t>(r * k + c)] * y[c];
        power += o * o / p;
      }
    }
    const float scale = power > 0 ? static_cast<float>(1 / std::sqrt(power)) : 1.0f;
    for (float& x : f_) x *= scale;
  }
  if (input_ == Input::bus && (!ambi || ambi->order() < order_))
    throw std::invalid_argument("sound field: a bus field of order " + std::to_string(order_) +
                                " needs an Ambisonic bus of that order at least");
  m_.assign(static_cast<std::size_t>(k * k), 0.0);
  t_prev_.assign(static_cast<std::size_t>(rows_ * k), 0.0f);
  t_now_ = t_prev_;
  input_storage_.assign(static_cast<std::size_t>(k * block_size), 0.0f);
  in_.resize(static_cast<std::size_t>(k));
  for (int c = 0; c < k; ++c)
    in_[static_cast<std::size_t>(c)] = &input_storage_[static_cast<std::size_t>(c * block_size)];
  steady_ = false;
  update_matrix(0);
  t_prev_ = t_now_;
}

void SoundField::set(const SphereVersor& v, float gain, std::int64_t t) noexcept {
  Target& w = targets_.writer();
  w.v = sphere_normalised(v), w.gain = std::isfinite(gain) ? gain : 0.0f, w.time = t;
  targets_.publish();
}

// T = g F M(V) at the block's end `end`, from the path.
void SoundField::update_matrix(std::int64_t end) noexcept {
  const hoa::Weight w = weight_.load(std::memory_order_relaxed);
  const double f = end >= t_to_ || t_to_ <= t_from_ ? 1.0
                   : end <= t_from_                 ? 0.0
                                    : static_cast<double>(end - t_from_) / static_cast<double>(t_to_ - t_from_);
  if (steady_ && w == weight_used_) return;
  weight_used_ = w;
  const SphereVersor v = f >= 1 ? to_ : sphere_lerp(from_, to_, f);
  const float gain = static_cast<float>(gain_from_ + f * (gain_to_ - gain_from_));
  mapper_.matrix(lorentz_of(v), w, m_.data());
  const int k = channels_;
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < k; ++c) {
      double s = 0;
      if (identity_bus_)
        s = m_[static_cast<std::size_t>(r * k + c)];
      else
        for (int j = 0; j < k; ++j)
          s += f_[static_cast<std::size_t>(r * k + j)] * m_[static_cast<std::size_t>(j * k + c)];
      t_now_[static_cast<std::size_t>(r * k + c)] = static_cast<float>(gain * s);
    }
  steady_ = f >= 1;  // the path has landed: the matrix stays until the next state
}

void SoundField::render(float* const* bus, std::int64_t now, int frames) noexcept {
  if (frames <= 0 || frames > block_) return;
  if (targets_.update()) {
    const Target& t = targets_.reader();
    // The path from where the field is now to the new state at its time (as a source's, engine.hpp).
    const double f = now >= t_to_ || t_to_ <= t_from_ ? 1.0
                     : now <= t_from_                 ? 0.0
                                      : static_cast<double>(now - t_from_) / static_cast<double>(t_to_ - t_from_);
    from_ = f >= 1 ? to_ : sphere_lerp(from_, to_, f);
    gain_from_ = static_cast<float>(gain_from_ + f * (gain_to_ - gain_from_));
    to_ = t.v, gain_to_ = t.gain;
    t_from_ = now, t_to_ = std::max(t.time, now);
    steady_ = false;
  }
  t_prev_.swap(t_now_);
  t_now_ = t_prev_;  // same size: no allocation
  update_matrix(now + frames);
  const int k = channels_;
  if (input_ == Input::file) {
    stream_->pull(in_.data(), frames);
  } else {
    for (int c = 0; c < k; ++c) {
      std::copy_n(bus[c], frames, in_[static_cast<std::size_t>(c)]);
      std::fill(bus[c], bus[c] + frames, 0.0f);
    }
  }
  if (std::equal(t_prev_.begin(), t_prev_.end(), t_now_.begin()))
    hoa::apply_matrix(t_now_.data(), rows_, k, in_.data(), bus, frames);
  else
    hoa::apply_ramped(t_prev_.data(), t_now_.data(), rows_, k, in_.data(), bus, frames);
}

namespace hoa {

void apply_matrix(const float* m, int rows, int cols, const float* const* in, float* const* out, int n) noexcept {
  for (int r = 0; r < rows; ++r) {
    float* o = out[r];
    for (int c = 0; c < cols; ++c) {
      const float a = m[r * cols + c];
      if (a == 0.0f) continue;  // rotations are block-diagonal by degree: half the entries are zero
      const float* x = in[c];
      for (int i = 0; i < n; ++i) o[i] += a * x[i];
    }
  }
}

void apply_ramped(const float* a, const float* b, int rows, int cols, const float* const* in, float* const* out,
                  int n) noexcept {
  const float step = 1.0f / static_cast<float>(n);
  for (int r = 0; r < rows; ++r) {
    float* o = out[r];
    for (int c = 0; c < cols; ++c) {
      const float a0 = a[r * cols + c], d = (b[r * cols + c] - a0) * step;
      if (a0 == 0.0f && d == 0.0f) continue;
      const float* x = in[c];
      for (int i = 0; i < n; ++i) o[i] += (a0 + d * static_cast<float>(i + 1)) * x[i];
    }
  }
}

}  // namespace hoa
}  // namespace versor::audio
