// The live window (window.hpp): GLFW for the window, its context and its input; the GL layer draws.
#include "versor/render/window.hpp"

#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include "versor/render/gl_renderer.hpp"

namespace versor::render {
namespace {

std::mutex glfw_mutex;
int glfw_users = 0;
std::string glfw_error;

void on_error(int code, const char* what) { glfw_error = std::to_string(code) + ": " + (what ? what : "?"); }

// glfwInit for the first window, glfwTerminate after the last; false with the reason when it fails.
bool acquire(std::string& why) {
  std::lock_guard lock(glfw_mutex);
  if (glfw_users == 0) {
    glfwSetErrorCallback(on_error);
    glfw_error.clear();
    if (!glfwInit()) {
      why = glfw_error.empty() ? "GLFW could not start" : glfw_error;
      return false;
    }
  }
  ++glfw_users;
  return true;
}
void release() {
  std::lock_guard lock(glfw_mutex);
  if (--glfw_users == 0) glfwTerminate();
}

std::string no_display(const std::string& why) {
  return "render: no display for a window (" + why +
         "); run without one: `versor run --headless` for the sound alone, or `versor render` for pictures";
}

}  // namespace

void navigate(Camera& camera, const Input& in, const Navigation& n, double dt) noexcept {
  sim::Frame<double>& f = camera.frame;
  const double keep = std::pow(std::clamp(n.damping, 0.0, 1.0), dt);  // per step: damping^dt
  f.damping.move = keep;
  f.damping.spin = keep;
  // the camera looks along −forward(): "forward" for the user is −forward()
  const cga::Vec ahead = -1.0 * f.forward(), right = f.right(), up(0, 1, 0);
  if (in.forward != 0 || in.right != 0 || in.up != 0) {
    const cga::Vec v = (n.speed * in.forward) * ahead + (n.speed * in.right) * right + (n.speed * in.up) * up;
    f.rate.move = sim::move_rate(v);
  }
  if (in.yaw != 0 || in.pitch != 0)
    f.rate.spin = sim::spin_rate(up, n.turn * in.yaw) + sim::spin_rate(right, n.turn * in.pitch);
  // a drag turns and the wheel moves at once (they are displacements, not rates)
  if (in.drag_x != 0 || in.drag_y != 0) {
    f.spin(sim::spin_rate(up, -n.drag * in.drag_x));
    f.spin(sim::spin_rate(f.right(), -n.drag * in.drag_y));
  }
  if (in.wheel != 0) f.move(sim::move_rate((n.wheel * in.wheel) * ahead));
  camera.step(dt);
}

struct Window::Impl {
  GLFWwindow* window = nullptr;
  std::unique_ptr<GlRenderer> gl;
  Input input;
  double mouse_x = 0, mouse_y = 0, wheel = 0;
  bool mouse_known = false;
  std::vector<std::uint8_t> rows;
};

Window::Window(const WindowOptions& o) : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!acquire(why)) throw RenderError(no_display(why));
  Impl& s = *impl_;
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, o.resizable ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_VISIBLE, o.visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWmonitor* monitor = nullptr;
  int w = o.width, h = o.height;
  if (o.monitor >= 0) {
    int count = 0;
    GLFWmonitor** all = glfwGetMonitors(&count);
    if (o.monitor >= count) {
      release();
      throw RenderError("render: no monitor " + std::to_string(o.monitor) + " (there are " + std::to_string(count) +
                        ", numbered from 0)");
    }
    monitor = all[o.monitor];
    const GLFWvidmode* mode = glfwGetVideoMode(monitor);
    w = mode->width;
    h = mode->height;
  }
  if (w < min_side || h < min_side || w > max_side || h > max_side) {
    release();
    throw RenderError("render: the window size " + std::to_string(w) + "x" + std::to_string(h) +
                      " is out of range: each side must be in [" + std::to_string(min_side) + ", " +
                      std::to_string(max_side) + "]");
  }
  glfw_error.clear();
  s.window = glfwCreateWindow(w, h, o.title.c_str(), monitor, nullptr);
  if (!s.window) {
    const std::string e = glfw_error;
    release();
    throw RenderError("render: no OpenGL 3.3 core window (" + (e.empty() ? std::string("GLFW made none") : e) + ")");
  }
  glfwMakeContextCurrent(s.window);
  glfwSwapInterval(o.vsync ? 1 : 0);
  glfwSetWindowUserPointer(s.window, &s);
  glfwSetScrollCallback(s.window, [](GLFWwindow* win, double, double dy) {
    static_cast<Impl*>(glfwGetWindowUserPointer(win))->wheel += dy;
  });
  try {
    s.gl = std::make_unique<GlRenderer>();
  } catch (...) {
    glfwDestroyWindow(s.window);
    release();
    throw;
  }
}

Window::~Window() {
  Impl& s = *impl_;
  glfwMakeContextCurrent(s.window);
  s.gl.reset();
  glfwDestroyWindow(s.window);
  release();
}

bool Window::should_close() const noexcept { return glfwWindowShouldClose(impl_->window) != 0; }
void Window::close() noexcept { glfwSetWindowShouldClose(impl_->window, GLFW_TRUE); }
Input Window::input() const noexcept { return impl_->input; }

int Window::width() const noexcept {
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  return w;
}
int Window::height() const noexcept {
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  return h;
}

std::string Window::description() const {
  glfwMakeContextCurrent(impl_->window);
  return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", " +
         reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

void Window::frame(const DrawList& list, Camera& camera, const Rgba& background, double dt, Image* capture) {
  Impl& s = *impl_;
  glfwMakeContextCurrent(s.window);
  glfwPollEvents();
  GLFWwindow* win = s.window;
  auto held = [win](int key) { return glfwGetKey(win, key) == GLFW_PRESS ? 1 : 0; };
  Input in;
  in.forward = held(GLFW_KEY_W) - held(GLFW_KEY_S);
  in.right = held(GLFW_KEY_D) - held(GLFW_KEY_A);
  in.up = held(GLFW_KEY_E) - held(GLFW_KEY_Q);
  in.yaw = held(GLFW_KEY_LEFT) - held(GLFW_KEY_RIGHT);
  in.pitch = held(GLFW_KEY_UP) - held(GLFW_KEY_DOWN);
  double mx = 0, my = 0;
  glfwGetCursorPos(win, &mx, &my);
  if (s.mouse_known && glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
    in.drag_x = mx - s.mouse_x;
    in.drag_y = my - s.mouse_y;
  }
  s.mouse_x = mx;
  s.mouse_y = my;
  s.mouse_known = true;
  in.wheel = s.wheel;
  s.wheel = 0;
  if (held(GLFW_KEY_ESCAPE)) close();
  s.input = in;
  navigate(camera, in, navigation, dt);

  const int w = width(), h = height();
  if (w > 0 && h > 0) {  // a minimised window has no pixels
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, w, h);
    glClearColor(background.r, background.g, background.b, 1);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    s.gl->draw(list, camera, w, h);
    if (capture) {
      glReadBuffer(GL_BACK);
      glPixelStorei(GL_PACK_ALIGNMENT, 1);
      const std::size_t row = 4 * static_cast<std::size_t>(w);
      s.rows.resize(row * static_cast<std::size_t>(h));
      glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, s.rows.data());
      capture->width = w;
      capture->height = h;
      capture->rgba.resize(s.rows.size());
      for (int y = 0; y < h; ++y)  // GL's rows start at the bottom
        std::memcpy(capture->rgba.data() + row * static_cast<std::size_t>(y),
                    s.rows.data() + row * static_cast<std::size_t>(h - 1 - y), row);
    }
  }
  glfwSwapBuffers(s.window);
}

std::vector<std::string> Window::monitors() {
  std::string why;
  if (!acquire(why)) return {};
  std::vector<std::string> out;
  int count = 0;
  GLFWmonitor** all = glfwGetMonitors(&count);
  for (int k = 0; k < count; ++k) out.emplace_back(glfwGetMonitorName(all[k]) ?: "?");
  release();
  return out;
}

}  // namespace versor::render
