// The GL layer (gl_renderer.hpp): three programs — triangles from vertex attributes; lines and points
// pulled from a buffer texture of the same vertices and drawn as antialiased quads.
#include "versor/render/gl_renderer.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "versor/render/offscreen.hpp"
#include "versor/render/text.hpp"

namespace versor::render {
namespace {

constexpr const char* vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
uniform mat4 view_projection;
out vec4 v_color;
void main() {
  gl_Position = view_projection * vec4(position, 1.0);
  v_color = color;
}
)";

// Segments pulled from a buffer texture (two texels a vertex: x y z r, g b a size), four corners each:
// the segment clipped at the near plane (z = −w in clip space), then widened to a quad one pixel wider
// than the line, so the fragment shader can antialias its edges by their distance from the centre line.
// (Geometry shaders run on the CPU one primitive at a time in llvmpipe: this is several times faster.)
constexpr const char* line_vertex = R"(#version 330 core
uniform samplerBuffer vertices;
uniform mat4 view_projection;
uniform vec2 viewport;
out vec4 v_color;
out float v_across;
out float v_half;
void main() {
  int s = gl_VertexID / 4, corner = gl_VertexID % 4;
  vec4 a0 = texelFetch(vertices, 4 * s), a1 = texelFetch(vertices, 4 * s + 1);
  vec4 b0 = texelFetch(vertices, 4 * s + 2), b1 = texelFetch(vertices, 4 * s + 3);
  vec4 a = view_projection * vec4(a0.xyz, 1.0), b = view_projection * vec4(b0.xyz, 1.0);
  float da = a.z + a.w, db = b.z + b.w;
  if (da < 0.0 && db < 0.0) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); v_color = vec4(0.0); v_across = 0.0; v_half = 0.0; return; }
  if (da < 0.0) a = mix(a, b, da / (da - db));
  if (db < 0.0) b = mix(b, a, db / (db - da));
  vec2 sa = a.xy / a.w * viewport * 0.5, sb = b.xy / b.w * viewport * 0.5;
  vec2 d = sb - sa;
  d = dot(d, d) > 1e-12 ? normalize(d) : vec2(1.0, 0.0);
  float half_width = 0.5 * a1.w, side = (corner % 2 == 0) ? 1.0 : -1.0;
  float reach = half_width + 0.5;  // half a pixel of antialiasing beyond each edge
  vec2 n = vec2(-d.y, d.x) * reach / (viewport * 0.5);
  vec4 p = corner < 2 ? a : b;
  gl_Position = vec4(p.xy + side * n * p.w, p.zw);
  v_color = corner < 2 ? vec4(a0.w, a1.xyz) : vec4(b0.w, b1.xyz);
  v_across = side * reach;
  v_half = half_width;
}
)";

// Points pulled the same way: a square one pixel wider than the disc, kept only in front of the camera.
constexpr const char* point_vertex = R"(#version 330 core
uniform samplerBuffer vertices;
uniform mat4 view_projection;
uniform vec2 viewport;
out vec4 v_color;
out vec2 v_offset;
out float v_radius;
void main() {
  int s = gl_VertexID / 4, corner = gl_VertexID % 4;
  vec4 c0 = texelFetch(vertices, 2 * s), c1 = texelFetch(vertices, 2 * s + 1);
  vec4 p = view_projection * vec4(c0.xyz, 1.0);
  v_color = vec4(c0.w, c1.xyz);
  v_radius = 0.5 * c1.w;
  if (p.z < -p.w || p.z > p.w) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); v_offset = vec2(0.0); return; }
  vec2 o = vec2(corner % 2 == 0 ? -1.0 : 1.0, corner < 2 ? -1.0 : 1.0) * (v_radius + 0.5);
  v_offset = o;
  gl_Position = vec4(p.xy + o / (viewport * 0.5) * p.w, p.zw);
}
)";

// coverage = clamp(half width + ½ − |distance from the centre line|, 0, 1), in pixels
constexpr const char* line_fragment = R"(#version 330 core
in vec4 v_color;
in float v_across;
in float v_half;
out vec4 color;
void main() {
  float coverage = clamp(v_half + 0.5 - abs(v_across), 0.0, 1.0);
  if (coverage <= 0.0) discard;
  color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

// coverage = clamp(radius + ½ − |offset|, 0, 1), in pixels
constexpr const char* point_fragment = R"(#version 330 core
in vec4 v_color;
in vec2 v_offset;
in float v_radius;
out vec4 color;
void main() {
  float coverage = clamp(v_radius + 0.5 - length(v_offset), 0.0, 1.0);
  if (coverage <= 0.0) discard;
  color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

// Labels: quads in pixels from the top left, the atlas's coverage as alpha.
constexpr const char* text_vertex = R"(#version 330 core
layout(location = 0) in vec2 pixel;
layout(location = 1) in vec2 texel;
layout(location = 2) in vec4 color;
uniform vec2 viewport;
out vec2 v_texel;
out vec4 v_color;
void main() {
  gl_Position = vec4(2.0 * pixel.x / viewport.x - 1.0, 1.0 - 2.0 * pixel.y / viewport.y, 0.0, 1.0);
  v_texel = texel;
  v_color = color;
}
)";

constexpr const char* text_fragment = R"(#version 330 core
uniform sampler2D atlas;
in vec2 v_texel;
in vec4 v_color;
out vec4 color;
void main() {
  float coverage = texture(atlas, v_texel).r;
  if (coverage <= 0.0) discard;
  color = vec4(v_color.rgb, v_color.a * coverage);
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
  GLuint lines = 0, points = 0, triangles = 0, text = 0;
  GLuint text_vao = 0, text_vbo = 0, atlas_texture = 0;
  std::unique_ptr<GlyphAtlas> atlas;  // made when the first label is drawn
  std::uint64_t atlas_uploaded = 0;   // the atlas version the texture holds
  std::vector<float> text_vertices;
  GLuint vao = 0, vbo = 0;                      // triangles: vertex attributes
  GLuint pulled_vao = 0, tbo = 0, texture = 0;  // lines and points: a buffer texture of vertices
  GLuint quads = 0;                             // indices 4k, 4k+1, 4k+2, 4k+2, 4k+1, 4k+3
  std::size_t quad_capacity = 0;                // quads the index buffer holds
  std::size_t max_texels = 0;                   // GL_MAX_TEXTURE_BUFFER_SIZE

  // Orphans the old storage so the driver need not wait for the previous draw, then copies.
  static void upload(GLenum target, GLuint buffer, const void* data, std::size_t bytes) {
    glBindBuffer(target, buffer);
    glBufferData(target, static_cast<GLsizeiptr>(bytes), nullptr, GL_STREAM_DRAW);
    glBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data);
  }
  static void uniforms(GLuint p, const float* vp, int width, int height) {
    glUseProgram(p);
    glUniformMatrix4fv(glGetUniformLocation(p, "view_projection"), 1, GL_FALSE, vp);
    const GLint viewport = glGetUniformLocation(p, "viewport");
    if (viewport >= 0) glUniform2f(viewport, static_cast<float>(width), static_cast<float>(height));
    const GLint vertices = glGetUniformLocation(p, "vertices");
    if (vertices >= 0) glUniform1i(vertices, 0);
  }
  void triangle_pass(const std::vector<Vertex>& v, const float* vp, int width, int height) const {
    if (v.empty()) return;
    uniforms(triangles, vp, width, height);
    glBindVertexArray(vao);
    upload(GL_ARRAY_BUFFER, vbo, v.data(), v.size() * sizeof(Vertex));
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  }
  void ensure_quads(std::size_t n) {
    if (n <= quad_capacity) return;
    quad_capacity = std::max<std::size_t>(n, 2 * quad_capacity);
    std::vector<GLuint> index(6 * quad_capacity);
    for (std::size_t k = 0; k < quad_capacity; ++k) {
      const auto q = static_cast<GLuint>(4 * k);
      const GLuint corners[6] = {q, q + 1, q + 2, q + 2, q + 1, q + 3};
      std::copy(corners, corners + 6, index.begin() + static_cast<std::ptrdiff_t>(6 * k));
    }
    glBindVertexArray(pulled_vao);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, quads);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index.size() * sizeof(GLuint)), index.data(),
                 GL_STATIC_DRAW);
  }
  // The labels over everything: each anchored at its pixel (a world point projected by the camera, or
  // pixels from the top left), its baseline starting a third of its height right of and above it.
  void text_pass(const std::vector<Label>& labels, const Camera& camera, int width, int height) {
    if (labels.empty()) return;
    if (!atlas) atlas = std::make_unique<GlyphAtlas>();
    text_vertices.clear();
    for (const Label& l : labels) {
      double x = l.at[0], y = l.at[1];
      if (!l.screen) {
        const auto p = camera.project(cga::Vec(l.at[0], l.at[1], l.at[2]), width, height);
        if (!p || (*p)[2] < camera.near) continue;
        x = (*p)[0];
        y = (*p)[1];
      }
      const float k = l.pixels / 3;
      for (const GlyphQuad& q : atlas->layout(l.text, l.pixels, static_cast<float>(x) + k, static_cast<float>(y) - k)) {
        const float corners[6][4] = {{q.x0, q.y0, q.u0, q.v0}, {q.x1, q.y0, q.u1, q.v0}, {q.x0, q.y1, q.u0, q.v1},
                                     {q.x0, q.y1, q.u0, q.v1}, {q.x1, q.y0, q.u1, q.v0}, {q.x1, q.y1, q.u1, q.v1}};
        for (const auto& c : corners)
          text_vertices.insert(text_vertices.end(),
                               {c[0], c[1], c[2], c[3], l.color.r, l.color.g, l.color.b, l.color.a});
      }
    }
    if (text_vertices.empty()) return;
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, atlas_texture);
    if (atlas_uploaded != atlas->version()) {
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas->side(), atlas->side(), 0, GL_RED, GL_UNSIGNED_BYTE,
                   atlas->image().data());
      atlas_uploaded = atlas->version();
    }
    glUseProgram(text);
    glUniform2f(glGetUniformLocation(text, "viewport"), static_cast<float>(width), static_cast<float>(height));
    glUniform1i(glGetUniformLocation(text, "atlas"), 1);
    glBindVertexArray(text_vao);
    upload(GL_ARRAY_BUFFER, text_vbo, text_vertices.data(), text_vertices.size() * sizeof(float));
    glDisable(GL_DEPTH_TEST);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(text_vertices.size() / 8));
    glEnable(GL_DEPTH_TEST);
    glActiveTexture(GL_TEXTURE0);
  }
  // n primitives of `per` vertices each (2 for a segment, 1 for a point) drawn as quads, in pieces the
  // buffer texture can hold.
  void pulled_pass(GLuint p, const std::vector<Vertex>& v, std::size_t per, const float* vp, int width, int height) {
    if (v.empty()) return;
    const std::size_t n = v.size() / per;
    uniforms(p, vp, width, height);
    ensure_quads(std::min<std::size_t>(n, max_texels / (2 * per)));
    glBindVertexArray(pulled_vao);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, texture);
    const std::size_t piece = max_texels / (2 * per);
    for (std::size_t at = 0; at < n; at += piece) {
      const std::size_t count = std::min(piece, n - at);
      upload(GL_TEXTURE_BUFFER, tbo, v.data() + at * per, count * per * sizeof(Vertex));
      glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, tbo);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(6 * count), GL_UNSIGNED_INT, nullptr);
    }
  }
};

GlRenderer::GlRenderer() : impl_(std::make_unique<Impl>()) {
  Impl& g = *impl_;
  g.lines = program(line_vertex, nullptr, line_fragment);
  g.points = program(point_vertex, nullptr, point_fragment);
  g.triangles = program(vertex_shader, nullptr, triangle_fragment);
  g.text = program(text_vertex, nullptr, text_fragment);
  glGenVertexArrays(1, &g.text_vao);
  glGenBuffers(1, &g.text_vbo);
  glGenTextures(1, &g.atlas_texture);
  glBindTexture(GL_TEXTURE_2D, g.atlas_texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // glyphs are drawn at their own size
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindVertexArray(g.text_vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.text_vbo);
  constexpr GLsizei text_stride = 8 * sizeof(float);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, text_stride, nullptr);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, text_stride, reinterpret_cast<void*>(2 * sizeof(float)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, text_stride, reinterpret_cast<void*>(4 * sizeof(float)));
  for (GLuint k = 0; k < 3; ++k) glEnableVertexAttribArray(k);
  glGenVertexArrays(1, &g.vao);
  glGenBuffers(1, &g.vbo);
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  constexpr GLsizei stride = sizeof(Vertex);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, x)));
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, r)));
  for (GLuint k = 0; k < 2; ++k) glEnableVertexAttribArray(k);
  glGenVertexArrays(1, &g.pulled_vao);
  glGenBuffers(1, &g.tbo);
  glGenBuffers(1, &g.quads);
  glGenTextures(1, &g.texture);
  GLint texels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
  g.max_texels = static_cast<std::size_t>(std::max(texels, 65536));
  glBindVertexArray(0);
}

GlRenderer::~GlRenderer() {
  Impl& g = *impl_;
  glDeleteBuffers(1, &g.vbo);
  glDeleteBuffers(1, &g.tbo);
  glDeleteBuffers(1, &g.quads);
  glDeleteTextures(1, &g.texture);
  glDeleteVertexArrays(1, &g.vao);
  glDeleteVertexArrays(1, &g.pulled_vao);
  glDeleteProgram(g.lines);
  glDeleteProgram(g.points);
  glDeleteProgram(g.triangles);
  glDeleteProgram(g.text);
  glDeleteBuffers(1, &g.text_vbo);
  glDeleteVertexArrays(1, &g.text_vao);
  glDeleteTextures(1, &g.atlas_texture);
}

void GlRenderer::draw(const DrawList& list, const Camera& camera, int width, int height) {
  Impl& g = *impl_;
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
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_BLEND);
  // colour blended by its alpha; the framebuffer's alpha stays opaque over an opaque background
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_TRUE);
  g.triangle_pass(list.triangles, vp, width, height);
  g.pulled_pass(g.lines, list.lines, 2, vp, width, height);
  g.pulled_pass(g.points, list.points, 1, vp, width, height);
  glDepthMask(GL_FALSE);
  g.triangle_pass(list.blended, vp, width, height);
  g.text_pass(list.labels, camera, width, height);
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
}

}  // namespace versor::render
