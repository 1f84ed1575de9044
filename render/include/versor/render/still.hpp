// A still: the Scene of a patch at time T, one PNG. The Scene is stepped from the start with the patch's
// fixed dt to frame k = round(T · fps) (trails recorded at every frame), drawn (scene_picture.hpp) and
// rendered offscreen (offscreen.hpp). The same patch and T give the same bytes on every run. Checked
// before anything is rendered: the size (each side in [min_side, max_side]), T (≥ 0, at most a day), and
// that the output's folder exists (it is made if missing) and can be written.
//
//     auto loaded = versor::scene::load_patch("patches/figures/loxodromes.toml");
//     auto done = versor::render::render_still(*loaded.patch, {.time = 2, .out = "docs/figures/loxodromes.png"});
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "versor/render/draw_list.hpp"
#include "versor/scene/patch.hpp"

namespace versor::render {

struct StillOptions {
  double time = 0;            // s
  int width = 0, height = 0;  // 0: the patch's [render] size
  std::filesystem::path out;  // a .png file
  int samples = 4;            // multisampling
  bool names = false;         // every entity labelled with its name (the text overlay)
};

struct StillResult {
  std::int64_t frame = 0;  // the frame rendered
  int width = 0, height = 0;
  Skipped skipped;                   // elements not drawn, by reason
  std::vector<std::string> reports;  // the Scene's reports (a NaN from a mapping, ...)
  std::string renderer;              // GL_RENDERER, GL_VERSION
};

// Throws RenderError (bad options, no EGL, a file that cannot be written) with what and where.
[[nodiscard]] StillResult render_still(const scene::Patch& patch, const StillOptions& options);
// The checks render_still makes before it renders: empty when the options are good, else the message.
[[nodiscard]] std::string check_still(const StillOptions& options);

}  // namespace versor::render
