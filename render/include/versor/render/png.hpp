// PNG files of pictures: 8-bit RGB (the pictures are opaque), rows unfiltered, compressed by libdeflate
// at level 2, no time stamp or text chunk — the same picture gives the same bytes on every run (read
// back with libpng).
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

// How a picture becomes the bytes of its file (encode_png; a benchmark may compare another).
using PngEncoder = std::vector<unsigned char> (*)(const Image&);

class PngWriter {
 public:
  explicit PngWriter(int depth = 4, int threads = 1, PngEncoder encode = encode_png);
  ~PngWriter();  // finishes what is queued (errors then are dropped: call finish() to see them)
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;

  void push(const std::filesystem::path& file, const Image& picture);
  // The same without the copy: the picture's storage is queued and `picture` gets a free buffer back
  // (of the last size written, so a render into it allocates nothing once the queue is warm).
  void exchange(const std::filesystem::path& file, Image& picture);
  // Waits until everything pushed is written; throws RenderError with the first failure.
  void finish();
  [[nodiscard]] long long written() const noexcept;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace versor::render
