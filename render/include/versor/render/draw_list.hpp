// A draw list: what the picture holds, as plain vertices with colours — line segments (pairs),
// triangles (triples), round points and text labels — in world coordinates. The element layer
// (draw.hpp) fills it from the algebra; the GL layer (gl_renderer.hpp) draws it. Nothing here knows GL,
// so what an element turns into is testable without a GPU.
//
//     versor::render::DrawList list;
//     list.line({0, 0, 0}, {1, 0, 0}, {1, 1, 1, 1}, 2.0f);      // a white segment, 2 px wide
//     list.point({0, 1, 0}, {1, 0, 0, 1}, 8.0f);                // a red dot, 8 px across
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace versor::render {

struct Rgba {
  float r = 1, g = 1, b = 1, a = 1;
};

// One vertex: position, colour and a size in pixels (a line's width, a point's diameter).
struct Vertex {
  float x = 0, y = 0, z = 0;
  float r = 1, g = 1, b = 1, a = 1;
  float size = 1;
};
static_assert(sizeof(Vertex) == 8 * sizeof(float), "the GL layer reads vertices as 8 packed floats");

using Position = std::array<double, 3>;

// A text label: a string anchored at a world position (or, when `screen` is set, at pixel coordinates
// from the top left), drawn over the picture by the GL layer's text pass (text.hpp: a FreeType glyph
// atlas) with its baseline starting pixels/3 right of and above the anchor's pixel.
struct Label {
  Position at{0, 0, 0};
  std::string text;
  Rgba color;
  float pixels = 16;  // the font's height
  bool screen = false;
};

// Why elements were not drawn, counted (a degenerate element is skipped, never drawn as garbage).
struct Skipped {
  int non_finite = 0;   // a coefficient is NaN or infinite
  int at_infinity = 0;  // zero weight: its centre or location is at infinity
  int zero_size = 0;    // a circle or sphere of zero radius, a line or plane of zero direction
  int undrawable = 0;   // a value of a type with no picture (a rotor, a scalar, an unnamed set)
  [[nodiscard]] int total() const noexcept { return non_finite + at_infinity + zero_size + undrawable; }
};

struct DrawList {
  std::vector<Vertex> lines;      // segments: vertices 2k, 2k + 1
  std::vector<Vertex> triangles;  // opaque: vertices 3k … 3k + 2
  std::vector<Vertex> blended;    // translucent triangles (alpha < 1), drawn after everything opaque
  std::vector<Vertex> points;
  std::vector<Label> labels;
  Skipped skipped;

  void clear() noexcept {
    lines.clear();
    triangles.clear();
    blended.clear();
    points.clear();
    labels.clear();
    skipped = {};
  }
  void line(const Position& a, const Position& b, const Rgba& c, float width) {
    lines.push_back(vertex(a, c, width));
    lines.push_back(vertex(b, c, width));
  }
  void triangle(const Position& a, const Position& b, const Position& p, const Rgba& c) {
    auto& to = c.a < 1 ? blended : triangles;
    to.push_back(vertex(a, c, 1));
    to.push_back(vertex(b, c, 1));
    to.push_back(vertex(p, c, 1));
  }
  void point(const Position& p, const Rgba& c, float diameter) { points.push_back(vertex(p, c, diameter)); }
  [[nodiscard]] std::size_t segment_count() const noexcept { return lines.size() / 2; }

  [[nodiscard]] static Vertex vertex(const Position& p, const Rgba& c, float size) noexcept {
    return Vertex{
        static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]), c.r, c.g, c.b, c.a, size};
  }
};

}  // namespace versor::render
