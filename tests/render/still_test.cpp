// Stills of patches (render_still), the Scene's picture (colours, trails) and the patch's families,
// against what the patch says.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <versor/render/offscreen.hpp>
#include <versor/render/png.hpp>
#include <versor/render/scene_picture.hpp>
#include <versor/render/still.hpp>
#include <versor/render/text.hpp>
#include <versor/scene/patch.hpp>

namespace {

namespace fs = std::filesystem;
namespace render = versor::render;
namespace scene = versor::scene;

scene::Patch parse(const std::string& text) {
  auto loaded = scene::parse_patch(text, "test.toml", fs::temp_directory_path());
  std::string all;
  for (const auto& d : loaded.errors) all += d.to_string() + "\n";
  if (!loaded) throw std::runtime_error("the test's patch did not load:\n" + all);
  return std::move(*loaded.patch);
}

std::vector<unsigned char> bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

const char* ring = R"~(
[render]
background = [0, 0, 0]
[render.camera]
position = [0, 0, 5]
[[entity]]
name = "ring"
element = "Round::circle(point(1, 0, 0), point(0, 1, 0), point(-1, 0, 0))"
color = [1, 0, 0]
line_width = 3
)~";

TEST(Family, MembersTakeTheirValueOfLambda) {
  const auto p = parse(R"~(
[[entity]]
name = "c"
members = 3
family = [0.5, 1.5]
element = "dls(lambda, 0, 0, 0.25 * lambda)"
)~");
  ASSERT_EQ(p.entities.size(), 3u);
  EXPECT_EQ(p.entities[0].name, "c_0");
  EXPECT_EQ(p.entities[2].name, "c_2");
  auto built = scene::Scene::build(p);
  ASSERT_TRUE(built);
  for (int k = 0; k < 3; ++k) {
    const int i = *built.scene->find_entity("c_" + std::to_string(k));
    const auto s = built.scene->shape(i)->to<versor::ga::cga_sets::Pnt>();
    const double lambda = 0.5 + 0.5 * k;
    EXPECT_NEAR(versor::cga::Round::center(s)[0], lambda, 1e-12);
    EXPECT_NEAR(versor::cga::Round::radius(s), 0.25 * lambda, 1e-12);
  }
  // lambda outside a family is an unknown name
  auto lone = scene::parse_patch("[[entity]]\nname = \"c\"\nelement = \"dls(lambda, 0, 0, 1)\"\n", "t.toml", ".");
  ASSERT_TRUE(lone);
  EXPECT_FALSE(scene::Scene::build(*lone.patch));
}

TEST(ScenePicture, TrailsFollowTheEntity) {
  const auto p = parse(R"~(
[[entity]]
name = "mover"
move = [1, 0, 0]
trail = 0.5
)~");
  auto built = scene::Scene::build(p);
  ASSERT_TRUE(built);
  auto& s = *built.scene;
  render::ScenePicture picture(s);
  for (int k = 0; k < 60; ++k) {
    s.step();
    picture.record(s);
  }
  render::DrawList list;
  picture.draw(list, s);
  // the frame's three arrows (5 segments each), then the trail: the last 0.5 s (31 positions, 30 pieces)
  ASSERT_EQ(list.segment_count(), 15u + 30u);
  const auto &first = list.lines[30], &last = list.lines.back();
  EXPECT_NEAR(last.x, 1.0, 1e-6);  // moved 1 m in 1 s
  EXPECT_NEAR(first.x, 0.5, 1e-6);
  EXPECT_LT(first.a, last.a);  // fading towards the past
}

TEST(Still, RendersThePatchInItsColours) {
  std::string why;
  if (!render::offscreen_available(&why)) GTEST_SKIP() << "no EGL device: " << why;
  const auto folder = fs::temp_directory_path() / "versor_still_test";
  fs::remove_all(folder);
  const auto p = parse(ring);
  const auto r = render::render_still(p, {.time = 0.5, .width = 160, .height = 120, .out = folder / "a.png"});
  EXPECT_EQ(r.frame, 30);
  const auto im = render::read_png(folder / "a.png");
  ASSERT_EQ(im.width, 160);
  // the circle's rightmost point (1, 0, 0) seen from z = 5 with a 60° field: x = 80 + 80·(√3/5)/(4/3) px
  const double x = 80 + 80 * (std::sqrt(3.0) / 5) / (160.0 / 120);
  const auto* px = im.pixel(static_cast<int>(x), 60);
  EXPECT_GT(px[0], 100);  // red
  EXPECT_LT(px[1], 40);
  EXPECT_EQ(im.pixel(80, 60)[0], 0);  // the background inside
  // the same patch, the same bytes, across a wall-clock second
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  (void)render::render_still(p, {.time = 0.5, .width = 160, .height = 120, .out = folder / "b.png"});
  EXPECT_EQ(bytes(folder / "a.png"), bytes(folder / "b.png"));
  fs::remove_all(folder);
}

// With names, the entity's name appears by its anchor (the ring's centre: the picture's middle), in its
// colour, and nowhere else: the pixels that differ from the still without names lie in the label's box.
TEST(Still, NamesLabelEntitiesAtTheirAnchors) {
  std::string why;
  if (!render::offscreen_available(&why)) GTEST_SKIP() << "no EGL device: " << why;
  if (!fs::exists(render::default_font)) GTEST_SKIP() << "no font at " << render::default_font;
  const auto p = parse(ring);
  const auto folder = fs::temp_directory_path() / "versor_still_names";
  fs::create_directories(folder);
  (void)render::render_still(p, {.width = 320, .height = 240, .out = folder / "plain.png"});
  (void)render::render_still(p, {.width = 320, .height = 240, .out = folder / "named.png", .names = true});
  const auto a = render::read_png(folder / "plain.png"), b = render::read_png(folder / "named.png");
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x)
      if (std::memcmp(a.pixel(x, y), b.pixel(x, y), 3) != 0) {
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
        EXPECT_GE(b.pixel(x, y)[0], b.pixel(x, y)[1]) << "the label is in the ring's red";
      }
  ASSERT_GE(x1, 0) << "no label drawn";
  render::GlyphAtlas atlas;
  const double k = 16.0 / 3, width = atlas.width("ring", 16);
  EXPECT_GE(x0, 160 + k - 1);
  EXPECT_LE(x1 + 1, 160 + k + width + 1);
  EXPECT_GE(y0, 120 - k - 16);            // no taller than the font's height above the baseline
  EXPECT_LE(y1 + 1, 120 - k + 16.0 / 3);  // the g's descender below it
  fs::remove_all(folder);
}

TEST(Still, BadOptionsAreRefusedBeforeRendering) {
  const auto file = fs::temp_directory_path() / "versor_still_file";
  std::ofstream(file) << "x";
  const auto p = parse(ring);
  const auto refused = [&](const render::StillOptions& o, const std::string& says) {
    try {
      (void)render::render_still(p, o);
      ADD_FAILURE() << "accepted";
    } catch (const render::RenderError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused({.out = file / "sub" / "a.png"}, "cannot be made");
  refused({.width = 10, .height = 100, .out = "a.png"}, "[16, 8192]");
  refused({.time = -1, .out = "a.png"}, "time");
  refused({.out = "a.jpg"}, ".png");
  EXPECT_FALSE(fs::exists(file / "sub"));
  fs::remove(file);
}

// Every figure of patches/figures renders (the figures of docs/render.md).
TEST(Still, EveryFigureRenders) {
  std::string why;
  if (!render::offscreen_available(&why)) GTEST_SKIP() << "no EGL device: " << why;
  const auto folder = fs::temp_directory_path() / "versor_figures_test";
  int n = 0;
  for (const auto& f : fs::directory_iterator(fs::path(VERSOR_SOURCE_DIR) / "patches/figures")) {
    if (f.path().extension() != ".toml") continue;
    auto loaded = scene::load_patch(f.path());
    ASSERT_TRUE(loaded) << f.path();
    const auto r = render::render_still(
        *loaded.patch, {.time = 0, .width = 320, .height = 180, .out = folder / (f.path().stem().string() + ".png")});
    EXPECT_EQ(r.skipped.total(), 0) << f.path();
    ++n;
  }
  EXPECT_GE(n, 6);
  fs::remove_all(folder);
}

}  // namespace
