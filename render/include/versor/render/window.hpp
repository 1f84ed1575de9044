// The live window (GLFW): an OpenGL 3.3 core context on a window of the display, vsync, resizable,
// full screen on a chosen monitor; each frame draws a draw list (gl_renderer.hpp) as the camera sees it
// and swaps. The camera is navigated by keyboard and mouse through its Frame's own rates and damping:
//
//     held keys   W/S forward/back, A/D left/right, Q/E down/up    rate.move = move_rate(speed · d)
//                 ←/→ turn about the world's up, ↑/↓ about the camera's right   rate.spin = spin_rate(a, turn)
//     mouse       a drag with the left button turns (radians per pixel), the wheel moves forward
//     released    the rates die away by the Frame's damping, `damping` of them left after each second
//
// Without a display (no X server or Wayland compositor, or GLFW cannot start) the constructor throws one
// RenderError saying so and pointing to `versor run --headless` or `versor render`. The show's
// `versor run` drives it:
//
//     versor::render::Window window({.width = 1280, .height = 720, .title = "versor"});
//     auto camera = versor::render::Camera::look_at(Vec(0, 2, 8), Vec(0, 0, 0));
//     while (!window.should_close()) window.frame(list, camera, {0, 0, 0, 1}, 1.0 / 60);
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "versor/render/camera.hpp"
#include "versor/render/draw_list.hpp"
#include "versor/render/offscreen.hpp"

namespace versor::render {

struct WindowOptions {
  int width = 1280, height = 720;  // the window's size in screen coordinates (windowed)
  std::string title = "versor";
  bool vsync = true;  // swap on the display's refresh
  bool resizable = true;
  int monitor = -1;     // full screen on this monitor (0: the primary); −1: a window
  bool visible = true;  // false: a hidden window (tests, offscreen use of the context)
};

// How the keys and the mouse move the camera.
struct Navigation {
  double speed = 2;       // m/s while a move key is held
  double turn = 1;        // rad/s while a turn key is held
  double drag = 0.005;    // rad per pixel of a left-button drag
  double wheel = 0.5;     // m per notch of the wheel
  double damping = 0.02;  // of a released rate, the fraction left after one second
};

// What the user is doing this frame: keys held (+1/−1/0 on each axis), the drag and the wheel since the
// last frame.
struct Input {
  int forward = 0, right = 0, up = 0;  // W/S, D/A, E/Q
  int yaw = 0, pitch = 0;              // ←/→ (left positive), ↑/↓ (up positive)
  double drag_x = 0, drag_y = 0;       // px with the left button held
  double wheel = 0;                    // notches
};

// The camera's rates for this input, then one step of its Frame by dt: a held key sets its rate, a
// drag or wheel turn moves at once; released rates are damped by navigation.damping^dt per step.
void navigate(Camera& camera, const Input& input, const Navigation& navigation, double dt) noexcept;

class Window {
 public:
  explicit Window(const WindowOptions& options = {});
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  [[nodiscard]] bool should_close() const noexcept;
  void close() noexcept;
  // Polls the events, navigates the camera (navigate() with what the keys and mouse did), clears to the
  // background, draws the list, and swaps; the picture before the swap is read into `capture` when given.
  void frame(const DrawList& list, Camera& camera, const Rgba& background, double dt, Image* capture = nullptr);
  [[nodiscard]] Input input() const noexcept;  // what the last frame's events said
  [[nodiscard]] int width() const noexcept;    // the framebuffer's pixels (they follow a resize)
  [[nodiscard]] int height() const noexcept;
  [[nodiscard]] std::string description() const;  // GL_RENDERER, GL_VERSION
  Navigation navigation;

  // The monitors' names, the primary first (empty without a display).
  [[nodiscard]] static std::vector<std::string> monitors();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace versor::render
