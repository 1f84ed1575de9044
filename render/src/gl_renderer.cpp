// The GL layer (gl_renderer.hpp): three programs (lines, points, triangles) over one vertex layout.
#include "versor/render/gl_renderer.hpp"

#include <epoxy/gl.h>

#include <cstddef>
#include <string>

#include "versor/render/offscreen.hpp"

namespace versor::render {
namespace {

constexpr const char* vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
layout(location = 2) in float size;
uniform mat4 view_projection;
out vec4 v_color;
out float v_size;
void main() {
  gl_Position = view_projection * vec4(position, 1.0);
  v_color = color;
  v_size = size;
}
)";

// A segment clipped at the near plane (z = −w in clip space), then widened to a quad `size` px across.
constexpr const char* line_geometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewport;
in vec4 v_color[];
in float v_size[];
out vec4 g_color;
void main() {
  vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
  float da = a.z + a.w, db = b.z + b.w;
  if (da < 0.0 && db < 0.0) return;
  if (da < 0.0) a = mix(a, b, da / (da - db));
  if (db < 0.0) b = mix(b, a, db / (db - da));
  vec2 sa = a.xy / a.w * viewport * 0.5, sb = b.xy / b.w * viewport * 0.5;
  vec2 d = sb - sa;
  d = dot(d, d) > 1e-12 ? normalize(d) : vec2(1.0, 0.0);
  vec2 n = vec2(-d.y, d.x) * (0.5 * v_size[0]) / (viewport * 0.5);
  g_color = v_color[0]; gl_Position = vec4(a.xy + n * a.w, a.zw); EmitVertex();
  g_color = v_color[0]; gl_Position = vec4(a.xy - n * a.w, a.zw); EmitVertex();
  g_color = v_color[1]; gl_Position = vec4(b.xy + n * b.w, b.zw); EmitVertex();
  g_color = v_color[1]; gl_Position = vec4(b.xy - n * b.w, b.zw); EmitVertex();
  EndPrimitive();
}
)";

// A point as a square `size` px across (the fragment shader keeps the disc).
constexpr const char* point_geometry = R"(#version 330 core
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewport;
in vec4 v_color[];
in float v_size[];
out vec4 g_color;
out vec2 g_offset;
void main() {
  vec4 p = gl_in[0].gl_Position;
  if (p.z < -p.w || p.z > p.w) return;
  vec2 r = vec2(0.5 * v_size[0]) / (viewport * 0.5) * p.w;
  for (int k = 0; k < 4; ++k) {
    vec2 o = vec2(k % 2 == 0 ? -1.0 : 1.0, k < 2 ? -1.0 : 1.0);
    g_color = v_color[0];
    g_offset = o;
    gl_Position = vec4(p.xy + o * r, p.zw);
    EmitVertex();
  }
  EndPrimitive();
}
)";

constexpr const char* line_fragment = R"(#version 330 core
in vec4 g_color;
out vec4 color;
void main() { color = g_color; }
)";

constexpr const char* point_fragment = R"(#version 330 core
in vec4 g_color;
in vec2 g_offset;
out vec4 color;
void main() {
  if (dot(g_offset, g_offset) > 1.0) discard;
  color = g_color;
}
)";

constexpr const char* triangle_fragment = R"(#version 330 core
in vec4 v_color;
out vec4 color;
void main() { color = v_color; }
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw RenderError(std::string("render: a shader did not compile: ") + log);
  }
  return s;
}

GLuint program(const char* vs, const char* gs, const char* fs) {
  const GLuint p = glCreateProgram();
  const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
  const GLuint g = gs ? compile(GL_GEOMETRY_SHADER, gs) : 0;
  glAttachShader(p, v);
  glAttachShader(p, f);
  if (g) glAttachShader(p, g);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  if (g) glDeleteShader(g);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    throw RenderError(std::string("render: a shader program did not link: ") + log);
  }
  return p;
}

}  // namespace

struct GlRenderer::Impl {
  GLuint lines = 0, points = 0, triangles = 0;
  GLuint vao = 0, vbo = 0;

  void upload(const std::vector<Vertex>& v) const {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    // orphan the old storage so the driver need not wait for the previous draw
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), nullptr, GL_STREAM_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data());
  }
  static void uniforms(GLuint p, const float* vp, int width, int height) {
    glUseProgram(p);
    glUniformMatrix4fv(glGetUniformLocation(p, "view_projection"), 1, GL_FALSE, vp);
    const GLint viewport = glGetUniformLocation(p, "viewport");
    if (viewport >= 0) glUniform2f(viewport, static_cast<float>(width), static_cast<float>(height));
  }
  void pass(GLuint p, GLenum mode, const std::vector<Vertex>& v, const float* vp, int width, int height) const {
    if (v.empty()) return;
    uniforms(p, vp, width, height);
    upload(v);
    glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
  }
};

GlRenderer::GlRenderer() : impl_(std::make_unique<Impl>()) {
  Impl& g = *impl_;
  g.lines = program(vertex_shader, line_geometry, line_fragment);
  g.points = program(vertex_shader, point_geometry, point_fragment);
  g.triangles = program(vertex_shader, nullptr, triangle_fragment);
  glGenVertexArrays(1, &g.vao);
  glGenBuffers(1, &g.vbo);
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  constexpr GLsizei stride = sizeof(Vertex);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, x)));
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, r)));
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, size)));
  for (GLuint k = 0; k < 3; ++k) glEnableVertexAttribArray(k);
}

GlRenderer::~GlRenderer() {
  Impl& g = *impl_;
  glDeleteBuffers(1, &g.vbo);
  glDeleteVertexArrays(1, &g.vao);
  glDeleteProgram(g.lines);
  glDeleteProgram(g.points);
  glDeleteProgram(g.triangles);
}

void GlRenderer::draw(const DrawList& list, const Camera& camera, int width, int height) {
  const Impl& g = *impl_;
  // projection · view, both column-major
  const auto v = camera.view(), p = camera.projection(static_cast<double>(width) / height);
  float vp[16];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += p[static_cast<std::size_t>(4 * k + r)] * v[static_cast<std::size_t>(4 * c + k)];
      vp[4 * c + r] = s;
    }
  glViewport(0, 0, width, height);
  glBindVertexArray(g.vao);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_BLEND);
  // colour blended by its alpha; the framebuffer's alpha stays opaque over an opaque background
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_TRUE);
  g.pass(g.triangles, GL_TRIANGLES, list.triangles, vp, width, height);
  g.pass(g.lines, GL_LINES, list.lines, vp, width, height);
  g.pass(g.points, GL_POINTS, list.points, vp, width, height);
  glDepthMask(GL_FALSE);
  g.pass(g.triangles, GL_TRIANGLES, list.blended, vp, width, height);
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
}

}  // namespace versor::render
