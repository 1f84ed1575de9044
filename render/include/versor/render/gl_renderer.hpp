// The GL layer: draws a draw list (draw_list.hpp) with OpenGL 3.3 core into whatever framebuffer is
// bound — the offscreen one (offscreen.hpp) or a window's. It knows nothing of the algebra.
//
// Lines are quads a line's width wide in pixels, each segment clipped at the near plane and widened in
// the vertex shader from a buffer texture of the list's vertices (four corners a segment, no geometry
// shader: llvmpipe runs those one primitive at a time on the calling thread), so wide lines do not depend
// on glLineWidth (core profiles limit it to 1 px); points are discs of their diameter in pixels. Both are
// antialiased analytically, the quad half a pixel wider than the shape on each side:
//     coverage = clamp(w/2 + ½ − |distance from the centre line|, 0, 1)    (a disc: r + ½ − |offset|)
// multiplies the alpha, so one sample a pixel gives smooth edges. The order: opaque triangles, lines,
// points (all depth-tested and writing depth), then translucent triangles depth-tested without writing depth.
//
//     versor::render::GlRenderer gl;            // needs a current OpenGL 3.3 core context
//     gl.draw(list, camera, 1280, 720);         // into the bound framebuffer's viewport
#pragma once

#include <memory>

#include "versor/render/camera.hpp"
#include "versor/render/draw_list.hpp"

namespace versor::render {

class GlRenderer {
 public:
  GlRenderer();  // compiles its shaders; throws RenderError when they do not build
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // Draws the list over what the framebuffer holds (clear it first), as `camera` sees it at this size.
  void draw(const DrawList& list, const Camera& camera, int width, int height);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace versor::render
