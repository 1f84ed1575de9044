// The Scene's picture beyond elements: a versor element drawn as the frame it places, and the fields
// (fluid, hyper fluid) drawn as tracers carried by their flow — checked against the patch's numbers and,
// offscreen, against an independent pinhole projection of where the tracers are.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <versor/render/draw.hpp>
#include <versor/render/offscreen.hpp>
#include <versor/render/scene_picture.hpp>
#include <versor/scene/patch.hpp>

namespace {

namespace fs = std::filesystem;
namespace render = versor::render;
namespace scene = versor::scene;
using versor::cga::Vec;

std::unique_ptr<scene::Scene> build(const std::string& text) {
  auto loaded = scene::parse_patch(text, "test.toml", fs::temp_directory_path());
  std::string all;
  for (const auto& d : loaded.errors) all += d.to_string() + "\n";
  if (!loaded) throw std::runtime_error("the test's patch did not load:\n" + all);
  auto built = scene::Scene::build(*loaded.patch);
  for (const auto& d : built.errors) all += d.to_string() + "\n";
  if (!built) throw std::runtime_error("the test's Scene was not built:\n" + all);
  return std::move(built.scene);
}

// An element that is a plain versor X is the frame V X its entity's versor V places: the axes of the
// entity's size from V X's origin (here the translation by (0.5, 0, 0) after the entity's (0, 1, 0)).
TEST(ScenePicture, AVersorElementIsTheFrameItPlaces) {
  auto s = build(R"~(
[[entity]]
name = "v"
element = "trs(0.5, 0, 0)"
position = [0, 1, 0]
)~");
  render::ScenePicture picture(*s);
  render::DrawList list;
  picture.draw(list, *s);
  EXPECT_EQ(list.skipped.total(), 0);
  ASSERT_EQ(list.segment_count(), 15u);  // three arrows of five segments
  const auto &from = list.lines[0], &to = list.lines[1];
  EXPECT_NEAR(from.x, 0.5, 1e-9);
  EXPECT_NEAR(from.y, 1, 1e-9);
  EXPECT_NEAR(to.x - from.x, 1, 1e-9);  // the default size: axes 1 m long, red x first
  EXPECT_GT(from.r, 0.9f);
  // a frame of size 0 (the patch refuses one; a mapping may still shrink it) has no axes: counted, not drawn
  render::DrawList empty;
  render::draw(empty, versor::cga::Mot(versor::cga::Gen::trs(Vec(0.5, 0, 0))), 0.0);
  EXPECT_EQ(empty.segment_count(), 0u);
  EXPECT_EQ(empty.skipped.zero_size, 1);
}

const char* still_field = R"~(
[render]
background = [0, 0, 0]
[render.camera]
position = [0, 0, 6]
[[entity]]
name = "flow"
kind = "hyper_fluid"
cells = [4, 4, 4]
spacing = 1
origin = [-1.5, -1.5, -1.5]
color = [0, 1, 0]
)~";

// A still field: its tracers stay on the lattice of its box (the middles of 4 equal parts of [−1.5, 1.5]
// on each axis), drawn where a pinhole at z = 6 with a 60° field puts them, and nothing else is drawn.
TEST(FieldPicture, TracersOfAStillFieldAreDrawnOnTheLattice) {
  auto s = build(still_field);
  const int flow = *s->find_entity("flow");
  render::ScenePicture picture(*s);
  for (int k = 0; k < 10; ++k) {
    s->step();
    picture.record(*s);
  }
  const auto t = picture.tracers(flow);
  ASSERT_EQ(t.size(), 64u);
  const double middles[4] = {-1.125, -0.375, 0.375, 1.125};
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(t[k][0], middles[k % 4], 1e-6);
    EXPECT_NEAR(t[k][1], middles[(k / 4) % 4], 1e-6);
    EXPECT_NEAR(t[k][2], middles[k / 16], 1e-6);
  }
  render::DrawList list;
  picture.draw(list, *s);
  EXPECT_EQ(list.points.size(), 64u);
  EXPECT_EQ(list.segment_count(), 0u);  // no flow, no arrows
  std::string why;
  if (!render::offscreen_available(&why)) GTEST_SKIP() << "no EGL device: " << why;
  const int side = 240;
  render::Offscreen screen(side, side);
  const auto im = screen.render(list, picture.camera(*s), picture.background());
  const double f = 1 / std::tan(M_PI / 6);  // 60° vertical field, a square picture
  int lit = 0;
  for (const Vec& p : t) {
    const double x = side / 2.0 * (1 + f * p[0] / (6 - p[2])), y = side / 2.0 * (1 - f * p[1] / (6 - p[2]));
    const auto* px = im.pixel(static_cast<int>(x), static_cast<int>(y));
    EXPECT_GT(px[1], 100) << "no tracer at " << x << ", " << y;
    EXPECT_LT(px[0], 40);
    lit += px[1] > 100;
  }
  EXPECT_EQ(lit, 64);
  EXPECT_EQ(im.pixel(side / 2, side / 2)[1], 0);  // between the tracers: the background
}

// A fluid pushed along +x at its middle: the tracers that start near the push move along +x (the closed
// box's flow returns elsewhere), the arrows show the flow, and the picture follows the tracers.
TEST(FieldPicture, TracersRideTheFlow) {
  auto s = build(R"~(
[render.camera]
position = [0, 0, 6]
[[entity]]
name = "flow"
kind = "fluid"
cells = [12, 12, 12]
spacing = 0.25
origin = [-1.375, -1.375, -1.375]
viscosity = 0.001
color = [0, 1, 0]
[[entity.force]]
position = [0, 0, 0]
vector = [4, 0, 0]
radius = 0.6
)~");
  const int flow = *s->find_entity("flow");
  render::ScenePicture picture(*s);
  const auto start = picture.tracers(flow);
  ASSERT_EQ(start.size(), 12u * 12u * 12u);
  for (int k = 0; k < 30; ++k) {
    s->step();
    picture.record(*s);
  }
  const auto now = picture.tracers(flow);
  double dx = 0;
  int near = 0;
  for (std::size_t k = 0; k < now.size(); ++k) {
    const Vec& p = start[k];
    if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] > 0.3 * 0.3) continue;
    dx += now[k][0] - p[0];
    ++near;
    EXPECT_LT(std::abs(now[k][1] - p[1]), std::abs(now[k][0] - p[0]) + 0.05);
  }
  ASSERT_GT(near, 0);
  EXPECT_GT(dx / near, 0.05) << "the tracers by the push moved along it";
  render::DrawList list;
  picture.draw(list, *s);
  EXPECT_EQ(list.points.size(), now.size());
  EXPECT_GT(list.segment_count(), 0u);  // arrows where it flows
  std::string why;
  if (!render::offscreen_available(&why)) GTEST_SKIP() << "no EGL device: " << why;
  picture.field_arrows = 0;
  list.clear();
  picture.draw(list, *s);
  const int side = 240;
  render::Offscreen screen(side, side);
  const auto im = screen.render(list, picture.camera(*s), picture.background());
  const double f = 1 / std::tan(M_PI / 6);
  for (const Vec& p : now) {
    const double x = side / 2.0 * (1 + f * p[0] / (6 - p[2])), y = side / 2.0 * (1 - f * p[1] / (6 - p[2]));
    EXPECT_GT(im.pixel(static_cast<int>(x), static_cast<int>(y))[1], 60) << "no tracer at " << x << ", " << y;
  }
}

}  // namespace
