// The frames of an offline render: after each step of the Scene (the same steps the sound is made from),
// its picture (render/'s ScenePicture) drawn offscreen and written as DIR/frames/NNNNNN.png, frame k as
// k with six digits (frame k covers the samples [⌊k·sr/fps⌋, ⌊(k+1)·sr/fps⌋)). The PNGs are encoded on a
// thread of render/'s PngWriter while the next frame is drawn.
//
//     versor::app::FrameWriter frames(scene, 1280, 720, "out/frames");     // throws render::RenderError
//     r.on_frame = [&](const scene::Scene& s, std::int64_t k) { frames.frame(s, k); };
//     frames.finish();                                                    // every PNG on disk
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace versor::scene {
class Scene;
}

namespace versor::app {

class FrameWriter {
 public:
  FrameWriter(const scene::Scene& s, int width, int height, std::filesystem::path folder);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // The picture of the Scene as frame k leaves it (call after every step: trails need each one).
  void frame(const scene::Scene& s, std::int64_t k);
  // Waits until every frame is written; throws render::RenderError with the first failure.
  void finish();
  [[nodiscard]] std::int64_t frames() const noexcept { return frames_; }
  [[nodiscard]] long long not_drawn() const noexcept { return not_drawn_; }  // degenerate elements, summed
  [[nodiscard]] static std::string name(std::int64_t k);                     // "000042.png"

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  std::int64_t frames_ = 0;
  long long not_drawn_ = 0;
};

// Removes what an earlier render left in the folder: files named NNNNNN.png (six digits), nothing else.
void clear_frames(const std::filesystem::path& folder);

}  // namespace versor::app
