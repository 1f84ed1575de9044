// The camera is a Frame (engine/sim, thesis §6.5.2): a unit motor M = T R placing it, looking along its
// −z axis (−forward()) with up() up, and a perspective of vertical field of view `fov`. Navigation is the
// Frame's own: set its rates (move, spin, twist) and damping, and step it. Between two cameras the
// picture moves along the twist exp(t log(M_b M̃_a)) M_a (sim::twist), the field of view linearly.
//
//     view        = M⁻¹ as a matrix: x ↦ R̃ (x − p) R                 (world → camera axes)
//     projection  = the OpenGL perspective: f = 1/tan(fov/2),  x_ndc = f x / (aspect · −z),  y_ndc = f y / −z
//     pixel       = ((x_ndc + 1) w/2, (1 − y_ndc) h/2)               (from the top left)
//
//     auto cam = versor::render::Camera::look_at(Vec(0, 0, 5), Vec(0, 0, 0));
//     auto px = cam.project(Vec(1, 0, 0), 1280, 720);    // where (1, 0, 0) lands, in pixels
//     cam.frame.rate.move = versor::sim::move_rate(Vec(0.5, 0, 0));   // drift right, 0.5 m/s
//     cam.frame.damping.move = 0.9;  cam.step(1.0 / 60);
#pragma once

#include <array>
#include <optional>

#include "versor/cga.hpp"
#include "versor/render/draw.hpp"
#include "versor/sim/frame.hpp"

namespace versor::render {

class Camera {
 public:
  sim::Frame<double> frame;  // where it is; it looks along −frame.forward()
  double fov = 60;           // vertical field of view, degrees
  double near = 0.05, far = 500;

  // The camera at `position` looking at `target`, `up` as near its up() as the view allows.
  [[nodiscard]] static Camera look_at(const cga::Vec& position, const cga::Vec& target,
                                      const cga::Vec& up = cga::Vec(0, 1, 0), double fov = 60);

  // Column-major 4×4 matrices (OpenGL's layout).
  [[nodiscard]] std::array<float, 16> view() const noexcept;
  [[nodiscard]] std::array<float, 16> projection(double aspect) const noexcept;
  // A world point in pixels from the top left of a width × height picture, and its depth in the view
  // (metres in front of the camera); nullopt when it is not in front of the camera.
  [[nodiscard]] std::optional<std::array<double, 3>> project(const cga::Vec& p, int width, int height) const noexcept;

  // The element layer's detail for a picture `height` pixels high: the eye here, f = (h/2)/tan(fov/2).
  [[nodiscard]] Detail detail(int height, double pixels = 4) const noexcept;

  // One step of the frame's motion (its rates and damping).
  void step(double dt) noexcept { frame.step(dt); }
};

// Along the twist from a to b by t ∈ [0, 1] (sim::twist), the field of view and the clip planes linearly.
[[nodiscard]] Camera interpolate(const Camera& a, const Camera& b, double t) noexcept;

}  // namespace versor::render
