// The virtual-clock loop.
#include <cmath>
#include <versor/audio/offline.hpp>
#include <versor/audio/sound_file.hpp>

namespace versor::audio {

OfflineRenderer::OfflineRenderer(Engine& engine, double fps) : engine_(engine), fps_(fps) {
  const int b = engine.config().block_size, n = engine.output_channels();
  storage_.assign(static_cast<std::size_t>(b * n), 0.0f);
  for (int c = 0; c < n; ++c) out_.push_back(&storage_[static_cast<std::size_t>(c * b)]);
}

std::int64_t OfflineRenderer::frame_end(std::int64_t k) const noexcept {
  // ⌊(k+1)·sr/fps⌋ in exact integer arithmetic when sr and fps are whole numbers
  const double sr = engine_.config().sample_rate;
  return static_cast<std::int64_t>(std::floor(static_cast<double>(k + 1) * sr / fps_ + 1e-9));
}

void OfflineRenderer::render(std::int64_t frames, const FrameFn& on_frame, const SinkFn& sink) {
  const int b = engine_.config().block_size;
  std::int64_t done = 0;
  while (done < frames) {
    const int n = static_cast<int>(std::min<std::int64_t>(b, frames - done));
    const std::int64_t block_end = engine_.now() + n;
    // Every frame whose start lies before this block's end is stepped and published first.
    while (on_frame && (next_frame_ == 0 || frame_end(next_frame_ - 1) < block_end)) {
      on_frame(next_frame_, frame_end(next_frame_));
      ++next_frame_;
    }
    engine_.wait_for_fields(n);  // a field read from disk is ready: offline never underruns
    engine_.process(out_.data(), n);
    if (sink) sink(out_.data(), n);
    done += n;
  }
}

void OfflineRenderer::render_to_file(const std::string& path, std::int64_t frames, const FrameFn& on_frame) {
  // Before the first block: a format that cannot hold the output is refused before anything renders.
  SoundFileWriter w(path, engine_.output_channels(), static_cast<int>(engine_.config().sample_rate),
                    engine_.config().block_size, engine_.spatialiser().channel_labels());
  render(frames, on_frame, [&](const float* const* out, int n) { w.write(out, n); });
  w.close();
}

}  // namespace versor::audio
