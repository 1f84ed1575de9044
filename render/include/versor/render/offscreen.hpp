// Offscreen pictures without a window or an X server: an EGL context on Mesa's surfaceless platform
// (EGL_MESA_platform_surfaceless, else the first device of EGL_EXT_platform_device), OpenGL 3.3 core,
// drawing into a framebuffer of one sample a pixel (lines and points antialiased analytically: the
// fast path) or a multisampled one that is resolved, read back as RGBA rows, top row first.
// With the same draw list and camera the bytes are the same on every run: llvmpipe rasterises in fixed
// tiles and its threads only split the tiles, and LP_NUM_THREADS is pinned (when unset) so the build of
// its shaders and its scheduling never depend on the machine's load.
//
//     versor::render::Offscreen screen(1280, 720);             // throws RenderError without EGL / GL 3.3
//     versor::render::Image picture = screen.render(list, camera, {0, 0, 0, 1});
//     versor::render::write_png("out.png", picture);           // png.hpp
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "versor/render/camera.hpp"
#include "versor/render/draw_list.hpp"

namespace versor::render {

// No EGL, no GL 3.3, a framebuffer GL would not make, a size out of range: what was asked and found.
struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An RGBA picture, 8 bits a channel, rows from the top.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  [[nodiscard]] const std::uint8_t* pixel(int x, int y) const noexcept {
    return rgba.data() +
           4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
  }
};

// The sizes the renderer accepts, both sides (and at most the device's GL_MAX_RENDERBUFFER_SIZE).
inline constexpr int min_side = 16, max_side = 8192;

class Offscreen {
 public:
  // An EGL context of its own (current on the calling thread, which must do all of this object's work),
  // a width × height framebuffer with `samples` samples a pixel (1: no multisampling; 4 smooths the
  // edges of triangles too, at about four times the fill and a resolve).
  Offscreen(int width, int height, int samples = 1);
  ~Offscreen();
  Offscreen(const Offscreen&) = delete;
  Offscreen& operator=(const Offscreen&) = delete;

  // Clears to the background, draws the list as the camera sees it, resolves and reads back.
  [[nodiscard]] Image render(const DrawList& list, const Camera& camera, const Rgba& background);
  // The same into an image whose storage is reused (no allocation once it has the size).
  void render(const DrawList& list, const Camera& camera, const Rgba& background, Image& into);
  // Pipelined: reads back the frame the last call drew into `previous` (false, and `previous` untouched,
  // on the first call), then draws this list and flushes without waiting, so the rasteriser works on it
  // while the caller makes the next list (or steps the Scene). finish() reads the last one back (false
  // when none is pending); render() refuses while one is.
  bool render_next(const DrawList& list, const Camera& camera, const Rgba& background, Image& previous);
  bool finish(Image& last);

  [[nodiscard]] int width() const noexcept;
  [[nodiscard]] int height() const noexcept;
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  [[nodiscard]] std::string description() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// Whether an EGL display with OpenGL 3.3 core can be made here; when not, `why` says what was found.
[[nodiscard]] bool offscreen_available(std::string* why = nullptr);

}  // namespace versor::render
