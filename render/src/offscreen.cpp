// Offscreen rendering (offscreen.hpp): EGL without a window system, a multisampled framebuffer, readback.
#include "versor/render/offscreen.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>

#include "versor/render/gl_renderer.hpp"

namespace versor::render {
namespace {

std::string hex(EGLint e) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%04X", static_cast<unsigned>(e));
  return b;
}

// The process's EGL display, made once (EGL displays are per process: terminating one would end every
// context on it), or why there is none.
struct Display {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform, error;
};

const Display& display() {
  static const Display d = [] {
    Display out;
    // llvmpipe's thread count, pinned when the user has not chosen one: its tiles are rasterised the
    // same by any number of threads, but a fixed count keeps its scheduling (and our timings) independent
    // of how many cores the machine happens to show.
    setenv("LP_NUM_THREADS", "2", 0);
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const std::string ext = client ? client : "";
    if (ext.empty()) {
      out.error = "no EGL client extensions (is libEGL from libglvnd or Mesa installed? libegl1, libegl-mesa0)";
      return out;
    }
    auto has = [&](const char* name) {
      std::istringstream words(ext);
      for (std::string w; words >> w;)
        if (w == name) return true;
      return false;
    };
    if (!has("EGL_EXT_platform_base")) {
      out.error = "EGL lacks EGL_EXT_platform_base; client extensions: " + ext;
      return out;
    }
    if (has("EGL_MESA_platform_surfaceless")) {
      out.display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      out.platform = "EGL_MESA_platform_surfaceless";
    }
    if (out.display == EGL_NO_DISPLAY && has("EGL_EXT_platform_device") && has("EGL_EXT_device_enumeration")) {
      EGLDeviceEXT devices[8];
      EGLint n = 0;
      if (eglQueryDevicesEXT(8, devices, &n) && n > 0) {
        out.display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
        out.platform = "EGL_EXT_platform_device";
      }
    }
    if (out.display == EGL_NO_DISPLAY) {
      out.error =
          "no EGL display: neither EGL_MESA_platform_surfaceless nor an EGL_EXT_platform_device device "
          "(client extensions: " +
          ext + ")";
      return out;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(out.display, &major, &minor)) {
      out.error = "eglInitialize failed on " + out.platform + " (error " + hex(eglGetError()) +
                  "); is Mesa's driver installed? (libgl1-mesa-dri)";
      out.display = EGL_NO_DISPLAY;
    }
    return out;
  }();
  return d;
}

// A context of OpenGL 3.3 core on the display, made current on this thread.
EGLContext make_context(const Display& d, std::string& why) {
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why = "EGL on " + d.platform +
          " offers no desktop OpenGL (client APIs: " + (eglQueryString(d.display, EGL_CLIENT_APIS) ?: "?") + ")";
    return EGL_NO_CONTEXT;
  }
  const EGLint attributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!epoxy_has_egl_extension(d.display, "EGL_KHR_no_config_context")) {
    const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(d.display, wanted, &config, 1, &n) || n < 1) {
      why = "EGL on " + d.platform + ": no config with desktop OpenGL";
      return EGL_NO_CONTEXT;
    }
  }
  const EGLContext c = eglCreateContext(d.display, config, EGL_NO_CONTEXT, attributes);
  if (c == EGL_NO_CONTEXT) {
    why = "EGL on " + d.platform + " (" + (eglQueryString(d.display, EGL_VENDOR) ?: "?") + " " +
          (eglQueryString(d.display, EGL_VERSION) ?: "?") + ") made no OpenGL 3.3 core context (error " +
          hex(eglGetError()) + ")";
    return EGL_NO_CONTEXT;
  }
  if (!eglMakeCurrent(d.display, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
    why = "EGL on " + d.platform + " could not make a context current without a surface (error " + hex(eglGetError()) +
          "; EGL_KHR_surfaceless_context is needed)";
    eglDestroyContext(d.display, c);
    return EGL_NO_CONTEXT;
  }
  if (epoxy_gl_version() < 33) {
    why = std::string("OpenGL 3.3 is needed; the context is ") +
          reinterpret_cast<const char*>(glGetString(GL_VERSION)) + " on " +
          reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    eglMakeCurrent(d.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(d.display, c);
    return EGL_NO_CONTEXT;
  }
  return c;
}

}  // namespace

struct Offscreen::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  int width = 0, height = 0, samples = 1;
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0, resolve_fbo = 0, resolve_color = 0;
  std::unique_ptr<GlRenderer> gl;
  std::vector<std::uint8_t> rows;  // read back bottom-up, flipped into the image
  bool pending = false;            // a frame drawn by render_next, not yet read back

  void draw(const DrawList& list, const Camera& camera, const Rgba& background);
  void read(Image& into);

  void current() const {
    if (eglGetCurrentContext() != context) eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context);
  }
  // Also what a constructor that throws half-way leaves behind.
  ~Impl() {
    if (context == EGL_NO_CONTEXT) return;
    current();
    gl.reset();
    glDeleteFramebuffers(1, &msaa_fbo);
    glDeleteFramebuffers(1, &resolve_fbo);
    const GLuint buffers[] = {msaa_color, msaa_depth, resolve_color};
    glDeleteRenderbuffers(3, buffers);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
  }
};

Offscreen::Offscreen(int width, int height, int samples) : impl_(std::make_unique<Impl>()) {
  if (width < min_side || width > max_side || height < min_side || height > max_side)
    throw RenderError("render: the size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is out of range: each side must be in [" + std::to_string(min_side) + ", " +
                      std::to_string(max_side) + "]");
  const Display& d = display();
  if (d.display == EGL_NO_DISPLAY) throw RenderError("render: " + d.error);
  Impl& s = *impl_;
  std::string why;
  s.display = d.display;
  s.context = make_context(d, why);
  if (s.context == EGL_NO_CONTEXT) throw RenderError("render: " + why);
  s.width = width;
  s.height = height;
  GLint max_size = 0, max_samples = 1;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (width > max_size || height > max_size) {
    throw RenderError("render: the size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is beyond this device's largest framebuffer side " + std::to_string(max_size));
  }
  s.samples = std::max(1, std::min(samples, static_cast<int>(max_samples)));
  glGenFramebuffers(1, &s.msaa_fbo);
  glGenRenderbuffers(1, &s.msaa_color);
  glGenRenderbuffers(1, &s.msaa_depth);
  // with one sample, plain renderbuffers (a multisampled one of 1 sample may still be resolved)
  const GLsizei drawn = s.samples > 1 ? s.samples : 0;
  glBindRenderbuffer(GL_RENDERBUFFER, s.msaa_color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, drawn, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, s.msaa_depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, drawn, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, s.msaa_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.msaa_color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, s.msaa_depth);
  const GLenum a = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glGenFramebuffers(1, &s.resolve_fbo);
  glGenRenderbuffers(1, &s.resolve_color);
  glBindRenderbuffer(GL_RENDERBUFFER, s.resolve_color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, s.resolve_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.resolve_color);
  const GLenum b = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (a != GL_FRAMEBUFFER_COMPLETE || b != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError("render: the framebuffer is incomplete (status " + hex(static_cast<EGLint>(a)) + ", " +
                      hex(static_cast<EGLint>(b)) + ")");
  }
  s.gl = std::make_unique<GlRenderer>();
}

Offscreen::~Offscreen() = default;

Image Offscreen::render(const DrawList& list, const Camera& camera, const Rgba& background) {
  Image out;
  render(list, camera, background, out);
  return out;
}

void Offscreen::Impl::draw(const DrawList& list, const Camera& camera, const Rgba& background) {
  current();
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  glViewport(0, 0, width, height);
  glClearColor(background.r, background.g, background.b, 1);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl->draw(list, camera, width, height);
  if (samples > 1) {  // resolve; with one sample the picture is read where it was drawn
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
}

void Offscreen::Impl::read(Image& into) {
  current();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, samples > 1 ? resolve_fbo : msaa_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const std::size_t row = 4 * static_cast<std::size_t>(width), size = row * static_cast<std::size_t>(height);
  rows.resize(size);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  into.width = width;
  into.height = height;
  into.rgba.resize(size);
  for (int y = 0; y < height; ++y)  // GL's rows start at the bottom
    std::memcpy(into.rgba.data() + row * static_cast<std::size_t>(y),
                rows.data() + row * static_cast<std::size_t>(height - 1 - y), row);
}

void Offscreen::render(const DrawList& list, const Camera& camera, const Rgba& background, Image& into) {
  Impl& s = *impl_;
  if (s.pending) throw RenderError("render: a frame of render_next is not read yet: call finish() first");
  s.draw(list, camera, background);
  s.read(into);
}

bool Offscreen::render_next(const DrawList& list, const Camera& camera, const Rgba& background, Image& previous) {
  Impl& s = *impl_;
  const bool had = s.pending;
  if (had) s.read(previous);  // waits for what the rasteriser has left of it
  s.draw(list, camera, background);
  glFlush();  // llvmpipe's threads rasterise it from now on, while the caller makes the next list
  s.pending = true;
  return had;
}

bool Offscreen::finish(Image& last) {
  Impl& s = *impl_;
  if (!s.pending) return false;
  s.read(last);
  s.pending = false;
  return true;
}

int Offscreen::width() const noexcept { return impl_->width; }
int Offscreen::height() const noexcept { return impl_->height; }

std::string Offscreen::description() const {
  impl_->current();
  return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", " +
         reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

bool offscreen_available(std::string* why) {
  try {
    Offscreen probe(min_side, min_side, 1);
    return true;
  } catch (const RenderError& e) {
    if (why) *why = e.what();
    return false;
  }
}

}  // namespace versor::render
