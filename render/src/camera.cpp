// The camera (camera.hpp): a sim::Frame and a perspective.
#include "versor/render/camera.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <numbers>

namespace versor::render {
namespace {

using cga::Vec;

std::array<float, 16> to_array(const glm::mat4& m) noexcept {
  std::array<float, 16> a{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a[static_cast<std::size_t>(4 * c + r)] = m[c][r];
  return a;
}

}  // namespace

Camera Camera::look_at(const Vec& position, const Vec& target, const Vec& up, double fov) {
  Camera c;
  c.fov = fov;
  Vec back = position - target;
  if (!(ga::norm(back) > 0)) back = Vec(0, 0, 1);
  back = ga::unit(back);
  Vec right = ga::cross(up, back);
  if (!(ga::norm(right) > 1e-9)) right = ga::perpendicular(back);  // looking along `up`: any right will do
  right = ga::unit(right);
  // R takes e3 to back (the rotor of the two vectors), then turns about back to take R e1 to right
  const cga::Rot r1 = cga::Gen::ratio(Vec(0, 0, 1), back);
  const Vec x = Vec(1, 0, 0).spin(r1);
  const double cosine = ga::dot(x, right);
  const cga::Rot r2 = cosine < -1 + 1e-12 ? cga::Gen::rot(back, std::numbers::pi) : cga::Gen::ratio(x, right);
  c.frame = sim::Frame<double>(position, cga::Rot(r2 * r1));
  return c;
}

std::array<float, 16> Camera::view() const noexcept {
  // the inverse of the frame's image [R | p]: [Rᵀ | −Rᵀ p]
  const Vec x = frame.right(), y = frame.up(), z = frame.forward(), p = frame.pos();
  glm::mat4 m(1.0f);
  const Vec axes[3] = {x, y, z};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) m[col][row] = static_cast<float>(axes[row][col]);
    m[3][row] = static_cast<float>(-ga::dot(axes[row], p));
  }
  return to_array(m);
}

std::array<float, 16> Camera::projection(double aspect) const noexcept {
  return to_array(glm::perspective(static_cast<float>(fov * std::numbers::pi / 180), static_cast<float>(aspect),
                                   static_cast<float>(near), static_cast<float>(far)));
}

std::optional<std::array<double, 3>> Camera::project(const Vec& p, int width, int height) const noexcept {
  const Vec d = p - frame.pos();
  const double x = ga::dot(d, frame.right()), y = ga::dot(d, frame.up()), z = ga::dot(d, frame.forward());
  if (!(-z > near)) return std::nullopt;
  const double f = 1 / std::tan(0.5 * fov * std::numbers::pi / 180);
  const double aspect = static_cast<double>(width) / height;
  const double nx = f * x / (aspect * -z), ny = f * y / -z;
  return std::array<double, 3>{(nx + 1) * 0.5 * width, (1 - ny) * 0.5 * height, -z};
}

Camera interpolate(const Camera& a, const Camera& b, double t) noexcept {
  Camera c;
  c.frame = sim::twist(a.frame, b.frame, t);
  c.fov = a.fov + t * (b.fov - a.fov);
  c.near = a.near + t * (b.near - a.near);
  c.far = a.far + t * (b.far - a.far);
  return c;
}

}  // namespace versor::render

namespace versor::render {

Detail Camera::detail(int height, double pixels) const noexcept {
  const cga::Vec p = frame.pos();
  return Detail{{p[0], p[1], p[2]}, 0.5 * height / std::tan(0.5 * fov * std::numbers::pi / 180), pixels};
}

}  // namespace versor::render
