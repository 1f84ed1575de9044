// The text overlay: the glyph atlas against the font's own metrics (DejaVu Sans: a cap height of
// 1493/2048 em), and labels drawn offscreen where their anchors project (an independent pinhole model).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <versor/render/offscreen.hpp>
#include <versor/render/text.hpp>

namespace {

namespace render = versor::render;
using versor::cga::Vec;

#define REQUIRE_FONT()                                                                                         \
  do {                                                                                                         \
    if (!std::filesystem::exists(render::default_font)) GTEST_SKIP() << "no font at " << render::default_font; \
  } while (0)

TEST(Text, GlyphsFollowTheFontsMetrics) {
  REQUIRE_FONT();
  render::GlyphAtlas atlas;
  const auto h = atlas.layout("H", 64, 10, 100);
  ASSERT_EQ(h.size(), 1u);
  // DejaVu Sans: the capital H stands on the baseline, 1493/2048 of the em high (±1 px of rasterising)
  EXPECT_NEAR(h[0].y1, 100, 1.0);
  EXPECT_NEAR(h[0].y1 - h[0].y0, 64.0 * 1493 / 2048, 1.5);
  // pen advances: the second glyph starts where the first's advance ends; a space draws nothing
  const auto two = atlas.layout("H H", 64, 0, 0);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(two[1].x0 - two[0].x0, atlas.width("H ", 64), 1e-4);
  EXPECT_NEAR(atlas.width("HH", 64), 2 * atlas.width("H", 64), 1e-4);
  // the atlas holds the glyph's coverage where its quad points
  const int side = atlas.side();
  double sum = 0;
  for (int y = static_cast<int>(h[0].v0 * side); y < static_cast<int>(h[0].v1 * side); ++y)
    for (int x = static_cast<int>(h[0].u0 * side); x < static_cast<int>(h[0].u1 * side); ++x)
      sum += atlas.image()[static_cast<std::size_t>(y * side + x)];
  EXPECT_GT(sum, 255.0 * 0.3 * (h[0].x1 - h[0].x0) * (h[0].y1 - h[0].y0) / 2);
  // UTF-8: λ and ρ are glyphs of their own, not the missing glyph's box twice
  const auto greek = atlas.layout("λρ", 32, 0, 0);
  ASSERT_EQ(greek.size(), 2u);
  EXPECT_NE(greek[0].u0, greek[1].u0);
}

TEST(Text, MissingFontIsNamed) {
  try {
    render::GlyphAtlas atlas("/nonexistent/font.ttf");
    FAIL() << "accepted a missing font";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos) << e.what();
  }
}

// The lit pixels' bounding box, or w = 0 when none.
struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
Box lit_box(const render::Image& im) {
  Box b;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const auto* p = im.pixel(x, y);
      if (p[0] + p[1] + p[2] > 60) {
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
      }
    }
  return b;
}

TEST(Text, LabelsAppearNearTheirAnchorsProjection) {
  REQUIRE_FONT();
  std::string why;
  if (!render::offscreen_available(&why)) GTEST_SKIP() << "no EGL device: " << why;
  constexpr int W = 320, H = 240;
  render::Offscreen screen(W, H);
  const auto camera = render::Camera::look_at(Vec(0, 0, 5), Vec(0, 0, 0));
  const Vec anchor(0.6, -0.4, 0);
  // the pinhole camera at (0, 0, 5) looking down −z, vertical field of view 60°
  const double f = 1 / std::tan(std::numbers::pi / 6);
  const double px = (f * anchor[0] / (static_cast<double>(W) / H * 5) + 1) * 0.5 * W;
  const double py = (1 - f * anchor[1] / 5) * 0.5 * H;
  render::DrawList list;
  list.labels.push_back({.at = {anchor[0], anchor[1], anchor[2]}, .text = "HH", .color = {1, 1, 1, 1}, .pixels = 24});
  const auto b = lit_box(screen.render(list, camera, {0, 0, 0, 1}));
  ASSERT_GE(b.x1, 0) << "nothing drawn";
  // the baseline starts 8 px (a third of 24) right of and above the anchor: two H's of the font's cap
  // height (24 · 1493/2048 ≈ 17.5 px) stand on it
  render::GlyphAtlas atlas;
  const double width = atlas.width("HH", 24), base = py - 8;
  EXPECT_NEAR(b.y1 + 1, base, 1.5);
  EXPECT_NEAR(b.y1 + 1 - b.y0, 24.0 * 1493 / 2048, 2);
  EXPECT_GE(b.x0, px + 8 - 1);
  EXPECT_LE(b.x1 + 1, px + 8 + width + 1);
  EXPECT_GT(b.x1 - b.x0, width / 2);
  // behind the camera: not drawn
  render::DrawList behind;
  behind.labels.push_back({.at = {0, 0, 8}, .text = "HH", .color = {1, 1, 1, 1}, .pixels = 24});
  EXPECT_LT(lit_box(screen.render(behind, camera, {0, 0, 0, 1})).x1, 0);
  // a screen label: at its pixels, whatever the camera
  render::DrawList fixed;
  fixed.labels.push_back({.at = {40, 200, 0}, .text = "H", .color = {1, 1, 1, 1}, .pixels = 24, .screen = true});
  const auto s = lit_box(screen.render(fixed, camera, {0, 0, 0, 1}));
  EXPECT_NEAR(s.y1 + 1, 200 - 8, 1.5);
  EXPECT_GE(s.x0, 40 + 8 - 1);
  EXPECT_LE(s.x1, 40 + 8 + atlas.width("H", 24) + 1);
}

}  // namespace
