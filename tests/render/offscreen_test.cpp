// Offscreen pictures (EGL, llvmpipe here): the pixels each element covers against the camera's
// projection computed independently (the pinhole model, written out here), dashes, the camera's motion,
// and byte-identical frames across a wall-clock second. Skipped only when no EGL device exists.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <thread>
#include <versor/render/draw.hpp>
#include <versor/render/offscreen.hpp>
#include <versor/render/png.hpp>

namespace {

using namespace versor::cga;
namespace render = versor::render;
constexpr double pi = std::numbers::pi;
constexpr int W = 320, H = 240;
const render::Rgba black{0, 0, 0, 1};

#define REQUIRE_EGL()                                                                 \
  do {                                                                                \
    std::string why;                                                                  \
    if (!render::offscreen_available(&why)) GTEST_SKIP() << "no EGL device: " << why; \
  } while (0)

// The pinhole camera at (0, 0, dist) looking down −z with vertical field of view fov: the pixel of p.
struct Pinhole {
  double dist = 5, fov = 60;
  double cx = 0, cy = 0;  // the camera's x, y
  [[nodiscard]] std::array<double, 2> pixel(const Vec& p) const {
    const double f = 1 / std::tan(0.5 * fov * pi / 180), depth = dist - p[2];
    const double nx = f * (p[0] - cx) / (static_cast<double>(W) / H * depth), ny = f * (p[1] - cy) / depth;
    return {(nx + 1) * 0.5 * W, (1 - ny) * 0.5 * H};
  }
};

bool lit_pixel(const render::Image& im, int x, int y) {
  if (x < 0 || y < 0 || x >= im.width || y >= im.height) return false;
  const auto* p = im.pixel(x, y);
  return p[0] + p[1] + p[2] > 60;
}
// Any pixel within r of (x, y) lit (pixel centres at +½).
bool lit_near(const render::Image& im, std::array<double, 2> at, int r = 1) {
  const int x = static_cast<int>(std::floor(at[0])), y = static_cast<int>(std::floor(at[1]));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (lit_pixel(im, x + dx, y + dy)) return true;
  return false;
}
int lit_count(const render::Image& im) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += lit_pixel(im, x, y);
  return n;
}
std::array<double, 2> centroid(const render::Image& im) {
  double sx = 0, sy = 0, sw = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const auto* p = im.pixel(x, y);
      const double w = p[0] + p[1] + p[2];
      sx += w * (x + 0.5);
      sy += w * (y + 0.5);
      sw += w;
    }
  return {sx / sw, sy / sw};
}

render::Image picture(const render::DrawList& list, const render::Camera& camera) {
  render::Offscreen screen(W, H);
  return screen.render(list, camera, black);
}

TEST(Offscreen, CircleCoversTheProjectedPixels) {
  REQUIRE_EGL();
  const Vec c(0.4, -0.3, 0);
  const double r = 1.2;
  render::DrawList list;
  render::draw(list, Cir(point(c + Vec(r, 0, 0)) ^ point(c + Vec(0, r, 0)) ^ point(c + Vec(-r, 0, 0))),
               {.line_width = 2, .segments = 256});
  const auto camera = render::Camera::look_at(Vec(0, 0, 5), Vec(0, 0, 0));
  const auto im = picture(list, camera);
  const Pinhole pin;
  int on = 0;
  for (int k = 0; k < 72; ++k) {  // on the circle: lit
    const double t = 2 * pi * k / 72;
    on += lit_near(im, pin.pixel(c + r * Vec(std::cos(t), std::sin(t), 0)));
  }
  EXPECT_EQ(on, 72);
  int inside = 0, outside = 0;  // at 0.8 r and 1.2 r: dark (the arrowhead at θ = 0 aside)
  for (int k = 4; k < 68; ++k) {
    const double t = 2 * pi * k / 72;
    inside += lit_near(im, pin.pixel(c + 0.8 * r * Vec(std::cos(t), std::sin(t), 0)), 0);
    outside += lit_near(im, pin.pixel(c + 1.2 * r * Vec(std::cos(t), std::sin(t), 0)), 0);
  }
  EXPECT_EQ(inside, 0);
  EXPECT_EQ(outside, 0);
  EXPECT_FALSE(lit_near(im, pin.pixel(c), 3));
}

TEST(Offscreen, DashedImaginaryCircleDiffersFromTheRealOne) {
  REQUIRE_EGL();
  const auto camera = render::Camera::look_at(Vec(0, 0, 5), Vec(0, 0, 0));
  const Cir real = Cir(versor::ga::undual(Round::dls(Vec(0, 0, 0), 1) ^ Dlp(0, 0, 1, 0)));
  const Cir imaginary = Cir(versor::ga::undual(Round::dls_imaginary(Vec(0, 0, 0), 1) ^ Dlp(0, 0, 1, 0)));
  ASSERT_GT(Round::size(real), 0);
  ASSERT_LT(Round::size(imaginary), 0);
  render::DrawList a, b;
  render::draw(a, real, {.line_width = 2, .dashes = 12});
  render::draw(b, imaginary, {.line_width = 2, .dashes = 12});
  const auto ia = picture(a, camera), ib = picture(b, camera);
  EXPECT_NE(ia.rgba, ib.rgba);
  const int na = lit_count(ia), nb = lit_count(ib);
  // half the ring is drawn: between a third and two thirds of the pixels
  EXPECT_GT(nb, na / 3);
  EXPECT_LT(nb, 2 * na / 3);
  // 24 pieces of the ring (in its own turning sense), every other one drawn: dash, gap, dash, ...
  const Pinhole pin;
  for (int j = 1; j < 24; ++j) {  // (piece 0 holds the arrowhead)
    const Pnt p = Round::point(imaginary, 2 * pi * (j + 0.5) / 24);
    EXPECT_EQ(lit_near(ib, pin.pixel(Vec(p[0], p[1], p[2])), 0), j % 2 == 0) << "piece " << j;
    const Pnt q = Round::point(real, 2 * pi * (j + 0.5) / 24);
    EXPECT_TRUE(lit_near(ia, pin.pixel(Vec(q[0], q[1], q[2])), 1)) << "piece " << j;
  }
}

TEST(Offscreen, EveryElementTypeDrawsWhereItIs) {
  REQUIRE_EGL();
  const auto camera = render::Camera::look_at(Vec(0, 0, 5), Vec(0, 0, 0));
  const Pinhole pin;
  struct Case {
    const char* name;
    std::function<void(render::DrawList&)> draw;
    Vec on;  // a point of the element that must be lit
  };
  const render::Style s{.line_width = 2, .point_size = 8, .extent = 1.5};
  const std::vector<Case> cases{
      {"Pnt", [&](auto& l) { render::draw(l, point(0.5, 0.5, 0), s); }, Vec(0.5, 0.5, 0)},
      {"Dls", [&](auto& l) { render::draw(l, Round::dls(Vec(-0.5, 0, 0), 0.6), s); }, Vec(-0.5, 0.6, 0)},
      {"Par", [&](auto& l) { render::draw(l, Par(point(-1, -1, 0) ^ point(1, -1, 0)), s); }, Vec(0, -1, 0)},
      {"Cir", [&](auto& l) { render::draw(l, Cir(point(1, 0, 0) ^ point(0, 1, 0) ^ point(-1, 0, 0)), s); },
       Vec(0, -1, 0)},
      {"Sph",
       [&](auto& l) {
         render::draw(l, Round::sphere(point(1, 0, 0), point(0, 1, 0), point(-1, 0, 0), point(0, 0, 1)), s);
       },
       Vec(1, 0, 0)},
      {"Lin", [&](auto& l) { render::draw(l, Flat::line(point(0, 0.3, 0), Vec(1, 0, 0)), s); }, Vec(1, 0.3, 0)},
      {"Dll", [&](auto& l) { render::draw(l, Dll(versor::ga::dual(Flat::line(point(0.3, 0, 0), Vec(0, 1, 0)))), s); },
       Vec(0.3, -1, 0)},
      {"Dlp", [&](auto& l) { render::draw(l, Flat::plane(Vec(0, 0, 1), 0.0), s); }, Vec(1.5, 0.75, 0)},
      {"Pln", [&](auto& l) { render::draw(l, Pln(versor::ga::undual(Flat::plane(Vec(0, 0, 1), 0.0))), s); },
       Vec(-1.5, 0, 0)},
      {"Flp", [&](auto& l) { render::draw(l, Flat::flat_point(point(-1, 1, 0)), s); }, Vec(-1, 1, 0)},
      {"Drv", [&](auto& l) { render::draw(l, Drv(1, 0, 0), s); }, Vec(0.5, 0, 0)},
      {"Tnv", [&](auto& l) { render::draw(l, Tnv(0, -1, 0), s); }, Vec(0, 0.5, 0)},
      {"Frame", [&](auto& l) { render::draw(l, Mot(Gen::trs(Vec(0.5, -0.5, 0))), 1.0, s); }, Vec(1, -0.5, 0)},
  };
  for (const auto& c : cases) {
    render::DrawList list;
    c.draw(list);
    ASSERT_EQ(list.skipped.total(), 0) << c.name;
    const auto im = picture(list, camera);
    EXPECT_TRUE(lit_near(im, pin.pixel(c.on), 2)) << c.name;
    EXPECT_GT(lit_count(im), 10) << c.name;
  }
}

TEST(Offscreen, MovingTheCameraFrameShiftsThePicture) {
  REQUIRE_EGL();
  render::DrawList list;
  list.point({0.2, 0.1, 0}, {1, 1, 1, 1}, 6);
  auto camera = render::Camera::look_at(Vec(0, 0, 5), Vec(0, 0, 0));
  const auto before = centroid(picture(list, camera));
  // the Frame moved by its own motion: 0.5 m to the right in one second
  camera.frame.rate.move = versor::sim::move_rate(Vec(0.5, 0, 0));
  for (int k = 0; k < 10; ++k) camera.step(0.1);
  EXPECT_NEAR(camera.frame.pos()[0], 0.5, 1e-9);
  const auto after = centroid(picture(list, camera));
  Pinhole a, b;
  b.cx = 0.5;
  const auto pa = a.pixel(Vec(0.2, 0.1, 0)), pb = b.pixel(Vec(0.2, 0.1, 0));
  EXPECT_NEAR(before[0], pa[0], 0.25);
  EXPECT_NEAR(before[1], pa[1], 0.25);
  EXPECT_NEAR(after[0] - before[0], pb[0] - pa[0], 0.25);  // left by f·0.5/(aspect·5) · W/2 px
  EXPECT_NEAR(after[1] - before[1], 0, 0.25);
}

TEST(Offscreen, SameFrameSameBytesAcrossASecond) {
  REQUIRE_EGL();
  render::DrawList list;
  render::draw(list, Round::dls(Vec(0, 0, 0), 1), {.color = {0.2f, 0.6f, 1, 1}, .solid = true});
  render::draw(list, Cir(point(1.5, 0, 0) ^ point(0, 1.5, 0) ^ point(-1.5, 0, 0)), {.line_width = 3});
  render::draw(list, Round::dls_imaginary(Vec(1, 1, 0), 0.5), {.solid = true});
  const auto camera = render::Camera::look_at(Vec(1, 2, 5), Vec(0, 0, 0));
  const auto first = render::encode_png(picture(list, camera));
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  const auto second = render::encode_png(picture(list, camera));
  EXPECT_EQ(first, second);
}

TEST(Offscreen, PngRoundTripAndWriterThread) {
  REQUIRE_EGL();
  render::DrawList list;
  render::draw(list, Cir(point(1, 0, 0) ^ point(0, 1, 0) ^ point(-1, 0, 0)), {.color = {1, 0.5f, 0, 1}});
  const auto im = picture(list, render::Camera::look_at(Vec(0, 0, 4), Vec(0, 0, 0)));
  const auto folder = std::filesystem::temp_directory_path() / "versor_render_test";
  std::filesystem::create_directories(folder);
  {
    render::PngWriter writer(2);
    for (int k = 0; k < 5; ++k) writer.push(folder / ("f" + std::to_string(k) + ".png"), im);
    writer.finish();
    EXPECT_EQ(writer.written(), 5);
  }
  const auto back = render::read_png(folder / "f4.png");
  ASSERT_EQ(back.width, W);
  ASSERT_EQ(back.height, H);
  for (std::size_t k = 0; k < im.rgba.size(); k += 4)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(back.rgba[k + c], im.rgba[k + c]);
  // a folder that is a file: the writer reports it
  render::PngWriter bad(1);
  bad.push(folder / "f0.png" / "x.png", im);
  EXPECT_THROW(bad.finish(), render::RenderError);
  std::filesystem::remove_all(folder);
}

// Pipelined frames are the frames: each render_next hands back the one before, finish the last, and
// each equals render() of its list byte for byte (a circle moved along x: every frame differs).
TEST(Offscreen, PipelinedFramesComeBackInOrderAndEqual) {
  REQUIRE_EGL();
  const auto camera = render::Camera::look_at(Vec(0, 0, 5), Vec(0, 0, 0));
  std::vector<render::DrawList> lists(4);
  for (int k = 0; k < 4; ++k)
    render::draw(lists[static_cast<std::size_t>(k)],
                 Cir(point(1 + 0.3 * k, 0, 0) ^ point(0.3 * k, 1, 0) ^ point(-1 + 0.3 * k, 0, 0)), {.line_width = 2});
  render::Offscreen screen(W, H);
  std::vector<render::Image> got;
  render::Image previous;
  for (const auto& l : lists)
    if (screen.render_next(l, camera, black, previous)) got.push_back(previous);
  EXPECT_THROW((void)screen.render(lists[0], camera, black), render::RenderError);  // one is still pending
  ASSERT_TRUE(screen.finish(previous));
  got.push_back(previous);
  EXPECT_FALSE(screen.finish(previous));
  ASSERT_EQ(got.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(got[k].rgba, screen.render(lists[k], camera, black).rgba) << "frame " << k;
    if (k > 0) {
      EXPECT_NE(got[k].rgba, got[k - 1].rgba);
    }
  }
}

TEST(Offscreen, SizeOutOfRangeIsRefusedWithTheRange) {
  REQUIRE_EGL();
  try {
    render::Offscreen screen(8, 100);
    FAIL() << "accepted 8x100";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("[16, 8192]"), std::string::npos) << e.what();
  }
}

}  // namespace
