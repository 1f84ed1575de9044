// PNG files of pictures (libpng): 8-bit RGB (the pictures are opaque), zlib level 1, the Up row filter,
// no time stamp or text chunk — the same picture gives the same bytes on every run.
// PngWriter encodes on threads of its own, so the render loop only hands frames over: push() copies
// the picture into one of `depth` buffers and waits only when all of them are still being written;
// `threads` encoders take the queued frames in turn (each frame is its own file, so order is free).
//
//     versor::render::write_png("still.png", picture);               // throws RenderError on failure
//     versor::render::PngWriter writer(4, 2);
//     writer.push("frames/000001.png", picture);      // from one thread; returns once the picture is queued
//     writer.finish();                                               // all written; throws the first error
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "versor/render/offscreen.hpp"

namespace versor::render {

void write_png(const std::filesystem::path& file, const Image& picture);
// The PNG bytes of a picture (what write_png writes).
[[nodiscard]] std::vector<unsigned char> encode_png(const Image& picture);
// A PNG file read back as RGBA (for tests and comparisons); throws RenderError when it is not one.
[[nodiscard]] Image read_png(const std::filesystem::path& file);

class PngWriter {
 public:
  explicit PngWriter(int depth = 4, int threads = 1);
  ~PngWriter();  // finishes what is queued (errors then are dropped: call finish() to see them)
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;

  void push(const std::filesystem::path& file, const Image& picture);
  // Waits until everything pushed is written; throws RenderError with the first failure.
  void finish();
  [[nodiscard]] long long written() const noexcept;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace versor::render
