// The element layer: every geometric named type of the conformal model turned into a draw list
// (draw_list.hpp). Position, orientation and size come from the garden (docs/geometry.md) — the
// centre ⟨X ni X⟩₁, the carrier X∧ni, the direction −(ni⌋X)∧ni, the signed squared radius
// ρ² = ⟨X X̂⟩₀ / ⟨(ni⌋X)²⟩₀, the points of a circle up(c + r(cos θ u + sin θ v)), the split of a pair
// p, q ∝ (T ∓ √(T²))(ni⌋T), the location of a flat (p⌋F)F⁻¹ — and only the drawing (polylines,
// grids, arrowheads) is computed here. Dual forms are read through their duals, as the garden reads them:
//
//     Pnt  a dual sphere up(c) − ½ρ²ni: a point when ρ² = 0, a sphere otherwise (translucent if ρ² < 0);
//          of zero weight (no part 0) it is the dual plane n + d ni
//     Par  its two points and the segment between (dashed when imaginary, ρ² < 0), an arrow when tangent
//     Cir  a polyline through Round::point(k, θ) with an arrowhead at θ = 0 in its turning sense (dashed
//          when imaginary); of zero weight it is a line
//     Sph  a wire (parallels and meridians) or shaded triangles; translucent and dashed when imaginary
//     Lin, Dll    a segment of half-length `extent` through the point nearest the origin
//     Pln, Dlp    a square grid of half-side `extent` about the point nearest the origin, and its normal
//     Flp  a point at its location     Drv  an arrow from the origin     Tnv  an arrow at its location
//     Vec  an arrow from the origin    Mot  a frame: its axes, red x, green y, blue z
//
// A degenerate element (a NaN, a centre at infinity, a circle or sphere of zero radius) is skipped and
// counted in DrawList::skipped, never drawn.
//
//     using namespace versor::cga;
//     versor::render::DrawList list;
//     versor::render::draw(list, point(1, 0, 0) ^ point(0, 1, 0) ^ point(-1, 0, 0));   // the unit circle
//     versor::render::draw(list, versor::runtime::Value::from(Round::dls(Vec(0, 0, 0), 0.5)), {.solid = true});
#pragma once

#include <array>
#include <optional>

#include "versor/cga.hpp"
#include "versor/render/draw_list.hpp"
#include "versor/runtime/value.hpp"

namespace versor::render {

// How finely rounds are cut for a view: a circle or a sphere's circles get about one segment per `pixels`
// of their projected circumference, n = clamp(⌈2π f r / (pixels · (d − r))⌉, 8, Style::segments), for a
// camera at `eye` with focal length f pixels (f = (h/2)/tan(fov/2); Camera::detail gives it) and d the
// distance to the centre. f = 0: always Style::segments.
struct Detail {
  std::array<double, 3> eye{0, 0, 0};
  double focal = 0;  // px
  double pixels = 4;
};

struct Style {
  Rgba color{1, 1, 1, 1};
  float line_width = 1;   // px
  float point_size = 8;   // px
  int segments = 96;      // of a circle (a sphere's circles, too)
  double extent = 4;      // m: half the length of a line, half the side of a plane
  bool solid = false;     // spheres and planes filled with triangles
  float dim = 0.35f;      // the alpha factor of imaginary rounds
  int dashes = 48;        // a dashed circle's dashes (a dashed segment has a sixth of them)
  double frame_size = 1;  // m: the axes' length of a motor value (a Mot, Rot or Trs) drawn as a frame
  Detail detail = {};     // segments by projected size (off by default)
};

// The segments of a round of centre c and radius r under the style's detail.
[[nodiscard]] int segments_for(const Style& style, const cga::Vec& c, double r) noexcept;

void draw(DrawList& out, const cga::Pnt& x, const Style& style = {});
void draw(DrawList& out, const cga::Par& x, const Style& style = {});
void draw(DrawList& out, const cga::Cir& x, const Style& style = {});
void draw(DrawList& out, const cga::Sph& x, const Style& style = {});
void draw(DrawList& out, const cga::Lin& x, const Style& style = {});
void draw(DrawList& out, const cga::Dll& x, const Style& style = {});
void draw(DrawList& out, const cga::Pln& x, const Style& style = {});
void draw(DrawList& out, const cga::Dlp& x, const Style& style = {});
void draw(DrawList& out, const cga::Flp& x, const Style& style = {});
void draw(DrawList& out, const cga::Drv& x, const Style& style = {});
void draw(DrawList& out, const cga::Tnv& x, const Style& style = {});
void draw(DrawList& out, const cga::Vec& x, const Style& style = {});
// The frame of the unit motor m (x ↦ m x m̃ of the axes e1, e2, e3 at the origin), axes of length `size`.
void draw(DrawList& out, const cga::Mot& m, double size, const Style& style = {});
// A run-time value, by its named type (the algebra's CGA types above; a Rot or Trs as the Mot it is).
// False when the type has no picture (counted as undrawable).
bool draw(DrawList& out, const runtime::Value& x, const Style& style = {});
// The motor a run-time value is, when it is one: a Mot, Rot or Trs, or a product of motors that kept only
// motor blades with its scalar part and another (trs(…) * rot(…)); nothing otherwise.
[[nodiscard]] std::optional<cga::Mot> as_motor(const runtime::Value& x) noexcept;

// The drawing primitives the element routines share, in world coordinates.
void arrow(DrawList& out, const cga::Vec& from, const cga::Vec& to, const Style& style);
void segment(DrawList& out, const cga::Vec& a, const cga::Vec& b, const Style& style, bool dashed = false);
// A polyline through the points in order (closed: the last joined to the first).
void polyline(DrawList& out, const std::vector<cga::Vec>& points, const Style& style, bool closed = false,
              bool dashed = false);

}  // namespace versor::render
