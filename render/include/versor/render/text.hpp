// Text for the overlay: a glyph atlas made with FreeType from a TrueType font (DejaVu Sans by default,
// Debian's fonts-dejavu-core), and the layout of a label into quads of pixels and atlas coordinates.
// Nothing here knows GL: the GL layer (gl_renderer.hpp) uploads the atlas as a texture and draws the
// quads over the picture. Glyphs are rasterised when first met (UTF-8, any code point the font has) and
// packed into rows of one 8-bit coverage image.
//
//     pen at (x, y): a glyph of bitmap w × h, bearing (bx, by), advance a, is the quad
//         [x + bx, x + bx + w] × [y − by, y − by + h]    (pixels from the top left; y the baseline)
//     then x += a.
//
//     versor::render::GlyphAtlas atlas;                      // throws RenderError without the font
//     auto quads = atlas.layout("λ = 0.5", 16, 100, 200);    // baseline from (100, 200), 16 px high
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

namespace versor::render {

// The font used when none is given.
inline constexpr const char* default_font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// One glyph's quad: pixels (x0, y0)–(x1, y1) from the top left, atlas texels (u0, v0)–(u1, v1) in [0, 1].
struct GlyphQuad {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;
};

class GlyphAtlas {
 public:
  // Throws RenderError when the font cannot be read (its path, and the Debian package that has it).
  explicit GlyphAtlas(const std::filesystem::path& font = default_font, int side = 1024);
  ~GlyphAtlas();
  GlyphAtlas(const GlyphAtlas&) = delete;
  GlyphAtlas& operator=(const GlyphAtlas&) = delete;

  // The quads of `text` (UTF-8) at `pixels` high, its baseline starting at (x, y). Code points the font
  // lacks are its missing glyph; glyphs that no longer fit are left out (the atlas is full).
  [[nodiscard]] std::vector<GlyphQuad> layout(std::string_view text, float pixels, float x, float y);
  // The width of `text` in pixels (the sum of its advances).
  [[nodiscard]] float width(std::string_view text, float pixels);

  // The coverage image, side × side, rows from the top; `version` grows whenever a glyph is added.
  [[nodiscard]] const std::vector<std::uint8_t>& image() const noexcept;
  [[nodiscard]] int side() const noexcept;
  [[nodiscard]] std::uint64_t version() const noexcept;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace versor::render
