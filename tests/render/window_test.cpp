// The live window: navigation against the Frame's own motion worked out by hand (no display needed), the
// message without a display, and — where a display is (ctest runs these under xvfb-run) — a window that
// opens, draws a frame, reads it back where an independent pinhole projection puts it, and closes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>
#include <versor/render/draw.hpp>
#include <versor/render/window.hpp>

namespace {

namespace render = versor::render;
using namespace versor::cga;

Vec look(const render::Camera& c) { return -1.0 * c.frame.forward(); }

TEST(Navigate, HeldKeyMovesAtItsSpeedThenDiesAway) {
  auto camera = render::Camera::look_at(Vec(0, 0, 5), Vec(0, 0, 0));
  const render::Navigation n{.speed = 2, .damping = 0.1};
  const double dt = 1.0 / 60;
  render::Input forward;
  forward.forward = 1;
  for (int k = 0; k < 60; ++k) render::navigate(camera, forward, n, dt);
  // 1 s at 2 m/s along the view (−z): from z = 5 to z = 3
  EXPECT_NEAR(camera.frame.pos()[0], 0, 1e-9);
  EXPECT_NEAR(camera.frame.pos()[2], 3, 1e-9);
  // released: the rate is multiplied by keep = 0.1^dt after every step (the first of them already inside
  // the held second), so N more steps go 2 dt Σ_{k=1..N} keep^k further
  const double keep = std::pow(0.1, dt);
  double further = 0;
  for (int k = 1; k <= 120; ++k) further += 2 * dt * std::pow(keep, k);
  for (int k = 0; k < 120; ++k) render::navigate(camera, {}, n, dt);
  EXPECT_NEAR(camera.frame.pos()[2], 3 - further, 1e-9);
}

TEST(Navigate, TurnKeysAndDragTurnTheView) {
  auto camera = render::Camera::look_at(Vec(1, 0, 5), Vec(1, 0, 0));
  const render::Navigation n{.turn = 0.5, .drag = 0.005, .damping = 0};
  render::Input left;
  left.yaw = 1;
  // damping 0: the rate lasts one step; 10 steps held of 0.1 s at 0.5 rad/s turn 0.5 rad about up
  for (int k = 0; k < 10; ++k) render::navigate(camera, left, n, 0.1);
  const Vec a = look(camera);
  EXPECT_NEAR(std::acos(std::clamp(-a[2], -1.0, 1.0)), 0.5, 1e-9);
  EXPECT_NEAR(a[0], -std::sin(0.5), 1e-9);      // turned left (a positive turn about +y)
  EXPECT_NEAR(camera.frame.pos()[0], 1, 1e-9);  // turned in place
  // a drag of 100 px right turns right by 100 · 0.005 = 0.5 rad at once: back to looking down −z
  render::Input drag;
  drag.drag_x = 100;
  render::navigate(camera, drag, n, 0.1);
  EXPECT_NEAR(look(camera)[2], -1, 1e-9);
  // the wheel: 2 notches of 0.5 m toward the view
  render::Input wheel;
  wheel.wheel = 2;
  render::navigate(camera, wheel, n, 0.1);
  EXPECT_NEAR(camera.frame.pos()[2], 4, 1e-9);
}

// An environment variable unset for a scope and put back.
struct Unset {
  std::string name;
  std::optional<std::string> saved;
  explicit Unset(std::string n) : name(std::move(n)) {
    if (const char* v = std::getenv(name.c_str())) saved = v;
    unsetenv(name.c_str());
  }
  ~Unset() {
    if (saved) setenv(name.c_str(), saved->c_str(), 1);
  }
};

TEST(Window, WithoutADisplayOneMessagePointsElsewhere) {
  const Unset x("DISPLAY"), w("WAYLAND_DISPLAY");
  try {
    render::Window window;
    FAIL() << "opened a window without a display";
  } catch (const render::RenderError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no display"), std::string::npos) << m;
    EXPECT_NE(m.find("--headless"), std::string::npos) << m;
    EXPECT_NE(m.find("versor render"), std::string::npos) << m;
  }
}

TEST(Window, OpensDrawsReadsBackAndCloses) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) GTEST_SKIP() << "no display";
  std::optional<render::Window> window;
  try {
    window.emplace(render::WindowOptions{.width = 320, .height = 240, .vsync = false, .resizable = false});
  } catch (const render::RenderError& e) {
    GTEST_SKIP() << e.what();
  }
  EXPECT_FALSE(window->should_close());
  ASSERT_EQ(window->width(), 320);
  ASSERT_EQ(window->height(), 240);
  render::DrawList list;
  list.point({0.5, 0.25, 0}, {1, 1, 1, 1}, 9);
  auto camera = render::Camera::look_at(Vec(0, 0, 5), Vec(0, 0, 0));
  render::Image shot;
  window->frame(list, camera, {0, 0, 0, 1}, 1.0 / 60, &shot);
  ASSERT_EQ(shot.width, 320);
  ASSERT_EQ(shot.height, 240);
  // the pinhole camera at (0, 0, 5), fov 60°: where (0.5, 0.25, 0) lands; the dot's centre is lit and
  // a pixel 10 px away is not
  const double f = 1 / std::tan(std::numbers::pi / 6);
  const int px = static_cast<int>((f * 0.5 / (320.0 / 240 * 5) + 1) * 160),
            py = static_cast<int>((1 - f * 0.25 / 5) * 120);
  EXPECT_GT(shot.pixel(px, py)[0], 200) << window->description();
  EXPECT_EQ(shot.pixel(px + 10, py)[0], 0);
  EXPECT_EQ(shot.pixel(5, 5)[0], 0);
  window->close();
  EXPECT_TRUE(window->should_close());
  window.reset();
}

}  // namespace
