// The glyph atlas (text.hpp): FreeType glyphs packed in rows (a shelf packer) of one coverage image.
#include "versor/render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <cstring>
#include <map>

#include "versor/render/offscreen.hpp"

namespace versor::render {
namespace {

// The next code point of UTF-8 text (a malformed byte is taken as U+FFFD and skipped).
char32_t next_code_point(std::string_view s, std::size_t& i) {
  const auto b = static_cast<unsigned char>(s[i++]);
  if (b < 0x80) return b;
  int more = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : -1;
  if (more < 0) return 0xFFFD;
  char32_t c = b & (0x3F >> more);
  for (; more > 0; --more) {
    if (i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) return 0xFFFD;
    c = (c << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  }
  return c;
}

struct Glyph {
  int x = 0, y = 0, w = 0, h = 0;  // in the atlas
  float bx = 0, by = 0, advance = 0;
  bool placed = false;
};

}  // namespace

struct GlyphAtlas::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int side = 0;
  std::vector<std::uint8_t> image;
  std::uint64_t version = 0;
  int shelf_x = 1, shelf_y = 1, shelf_h = 0;  // the packer's row: where the next glyph goes
  std::map<std::pair<int, char32_t>, Glyph> glyphs;

  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }

  const Glyph& glyph(int pixels, char32_t c) {
    auto [it, fresh] = glyphs.try_emplace({pixels, c});
    Glyph& g = it->second;
    if (!fresh) return g;
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixels));
    if (FT_Load_Char(face, c, FT_LOAD_RENDER) != 0) return g;
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.w = static_cast<int>(bm.width);
    g.h = static_cast<int>(bm.rows);
    g.bx = static_cast<float>(slot->bitmap_left);
    g.by = static_cast<float>(slot->bitmap_top);
    g.advance = static_cast<float>(slot->advance.x) / 64.0f;
    if (g.w == 0 || g.h == 0) return g;  // a space: an advance only
    if (shelf_x + g.w + 1 > side) {      // the next row
      shelf_x = 1;
      shelf_y += shelf_h + 1;
      shelf_h = 0;
    }
    if (g.w + 2 > side || shelf_y + g.h + 1 > side) return g;  // full: left out
    g.x = shelf_x;
    g.y = shelf_y;
    for (int r = 0; r < g.h; ++r)
      std::memcpy(
          &image[static_cast<std::size_t>(g.y + r) * static_cast<std::size_t>(side) + static_cast<std::size_t>(g.x)],
          bm.buffer + static_cast<std::ptrdiff_t>(r) * bm.pitch, static_cast<std::size_t>(g.w));
    shelf_x += g.w + 1;
    shelf_h = std::max(shelf_h, g.h);
    g.placed = true;
    ++version;
    return g;
  }
};

GlyphAtlas::GlyphAtlas(const std::filesystem::path& font, int side) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  if (FT_Init_FreeType(&s.library) != 0) throw RenderError("render: FreeType could not start");
  if (FT_New_Face(s.library, font.c_str(), 0, &s.face) != 0)
    throw RenderError("render: cannot read the font " + font.string() +
                      " for the text overlay (Debian's fonts-dejavu-core has the default one)");
  s.side = side;
  s.image.assign(static_cast<std::size_t>(side) * static_cast<std::size_t>(side), 0);
}

GlyphAtlas::~GlyphAtlas() = default;

std::vector<GlyphQuad> GlyphAtlas::layout(std::string_view text, float pixels, float x, float y) {
  Impl& s = *impl_;
  const int px = std::max(1, static_cast<int>(std::lround(pixels)));
  const float inv = 1.0f / static_cast<float>(s.side);
  std::vector<GlyphQuad> out;
  for (std::size_t i = 0; i < text.size();) {
    const Glyph& g = s.glyph(px, next_code_point(text, i));
    if (g.placed) {
      const float x0 = x + g.bx, y0 = y - g.by;
      out.push_back({x0, y0, x0 + static_cast<float>(g.w), y0 + static_cast<float>(g.h), static_cast<float>(g.x) * inv,
                     static_cast<float>(g.y) * inv, static_cast<float>(g.x + g.w) * inv,
                     static_cast<float>(g.y + g.h) * inv});
    }
    x += g.advance;
  }
  return out;
}

float GlyphAtlas::width(std::string_view text, float pixels) {
  const int px = std::max(1, static_cast<int>(std::lround(pixels)));
  float w = 0;
  for (std::size_t i = 0; i < text.size();) w += impl_->glyph(px, next_code_point(text, i)).advance;
  return w;
}

const std::vector<std::uint8_t>& GlyphAtlas::image() const noexcept { return impl_->image; }
int GlyphAtlas::side() const noexcept { return impl_->side; }
std::uint64_t GlyphAtlas::version() const noexcept { return impl_->version; }

}  // namespace versor::render
