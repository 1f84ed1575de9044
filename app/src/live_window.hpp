// The window of `versor run` (without --headless): the Scene's picture (render/scene_picture.hpp) drawn in
// a GLFW window (render/window.hpp: vsync, resizable, full screen on a chosen monitor) by the render loop,
// after the steps it made; the camera starts where the patch's [render.camera] puts it and is navigated with
// the keyboard and the mouse through its Frame (with the Frame's damping). The loop times every frame:
// the interval between two frames drawn and the work of one (its steps, its drawing, the swap).
//
//     LiveWindow window({.width = 1280, .height = 720}, "versor: orbit");   // RenderError without a display
//     window.stepped(scene);                     // after every step (trails, the fields' tracers)
//     if (!window.draw(scene)) { /* closed */ }  // once a loop
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>
#include <versor/render/scene_picture.hpp>
#include <versor/render/window.hpp>

namespace versor::app {

struct LiveWindowOptions {
  int width = 1280, height = 720;
  int monitor = -1;  // full screen on this monitor; −1: a window
  bool vsync = true;
};

class LiveWindow {
 public:
  LiveWindow(const LiveWindowOptions& options, const std::string& title);
  // After each step of the Scene (a reloaded Scene is a new one: its picture is made again).
  void stepped(const scene::Scene& s);
  // The Scene as it is now, drawn and swapped; false once the window is closed (Escape, its close button).
  bool draw(const scene::Scene& s);
  // Frames drawn, and the medians and 99th percentiles of the interval between frames and of a frame's work.
  [[nodiscard]] std::string summary() const;

 private:
  using Clock = std::chrono::steady_clock;
  void follow(const scene::Scene& s);
  render::Window window_;
  std::unique_ptr<render::ScenePicture> picture_;
  const scene::Scene* scene_ = nullptr;
  render::Camera camera_;
  render::DrawList list_;
  Clock::time_point last_{}, work_start_{};
  bool working_ = false;
  std::vector<float> intervals_, work_;  // ms
};

}  // namespace versor::app
