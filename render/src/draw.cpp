// The element layer (draw.hpp): each named type read through the garden, then drawn.
#include "versor/render/draw.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "versor/ga/tolerance.hpp"
#include "versor/sim/frame.hpp"

namespace versor::render {
namespace {

using namespace versor::cga;
namespace blades = versor::ga::cga_blades;
constexpr double pi = std::numbers::pi;

Position at(const Vec& v) noexcept { return {v[0], v[1], v[2]}; }
Vec location_of(const Pnt& p) noexcept { return Vec(p[0], p[1], p[2]); }

template <class X>
bool finite(const X& x) noexcept {
  for (const double c : x)
    if (!std::isfinite(c)) return false;
  return true;
}

// ρ² this close to 0 (relative to the centre's squared distance) is a zero radius: a point or a tangent.
bool negligible_size(double rho2, const Vec& c) noexcept {
  return std::abs(rho2) <= ga::tolerance::coarse<double> * (1 + ga::dot(c, c));
}

Rgba dimmed(const Style& s) noexcept { return Rgba{s.color.r, s.color.g, s.color.b, s.color.a * s.dim}; }

// The Euclidean vector of a direction d∧ni (its e_i∧ni coefficients).
template <class X>
Vec direction_vector(const X& d) noexcept {
  return Vec(d.template get<blades::e1ni>(), d.template get<blades::e2ni>(), d.template get<blades::e3ni>());
}
// The unit normal of a direction bivector B∧ni: n = −B I₃ / |B| (as the garden's circle frame).
template <class X>
Vec normal_of(const X& b) noexcept {
  const Vec n(b.template get<blades::e23ni>(), -b.template get<blades::e13ni>(), b.template get<blades::e12ni>());
  const double len = ga::norm(n);
  return len > 0 ? Vec(n[0] / len, n[1] / len, n[2] / len) : Vec(0, 0, 0);
}
// Two unit vectors spanning the plane normal to the unit n.
std::pair<Vec, Vec> plane_axes(const Vec& n) noexcept {
  const Vec u = ga::unit(ga::perpendicular(n));
  return {u, ga::cross(n, u)};
}

// A sphere of centre c and radius r: parallels and meridians, or shaded triangles.
void sphere(DrawList& out, const Vec& c, double r, const Style& style_in, bool imaginary) {
  Style style = style_in;
  style.segments = segments_for(style_in, c, r);
  const int n = std::max(8, style.segments / 2);
  Style s = style;
  if (imaginary) s.color = dimmed(style);
  if (style.solid) {
    // Lambert shading from a fixed light above, in front and to the right, plus an ambient part.
    const Vec light = ga::unit(Vec(0.4, 0.8, 0.6));
    auto vertex = [&](int i, int j) {
      const double lat = pi * (static_cast<double>(i) / n - 0.5), lon = 2 * pi * static_cast<double>(j) / n;
      return Vec(std::cos(lat) * std::cos(lon), std::sin(lat), std::cos(lat) * std::sin(lon));
    };
    auto shade = [&](const Vec& normal) {
      const float k = static_cast<float>(0.35 + 0.65 * std::max(0.0, ga::dot(normal, light)));
      return Rgba{s.color.r * k, s.color.g * k, s.color.b * k, s.color.a};
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Vec a = vertex(i, j), b = vertex(i + 1, j), d = vertex(i, j + 1), e = vertex(i + 1, j + 1);
        const Rgba k = shade(ga::unit(a + b + d + e));
        out.triangle(at(c + r * a), at(c + r * b), at(c + r * e), k);
        out.triangle(at(c + r * a), at(c + r * e), at(c + r * d), k);
      }
    return;
  }
  std::vector<Vec> ring(static_cast<std::size_t>(style.segments));
  for (int k = 1; k < 6; ++k) {  // parallels at latitudes ±60°, ±30°, 0
    const double lat = pi * (k / 6.0 - 0.5);
    for (int j = 0; j < style.segments; ++j) {
      const double lon = 2 * pi * j / style.segments;
      ring[static_cast<std::size_t>(j)] =
          c + r * Vec(std::cos(lat) * std::cos(lon), std::sin(lat), std::cos(lat) * std::sin(lon));
    }
    polyline(out, ring, s, true, imaginary);
  }
  for (int k = 0; k < 6; ++k) {  // meridians every 30°
    const double lon = pi * k / 6.0;
    for (int j = 0; j < style.segments; ++j) {
      const double lat = 2 * pi * j / style.segments;
      ring[static_cast<std::size_t>(j)] =
          c + r * Vec(std::cos(lat) * std::cos(lon), std::sin(lat), std::cos(lat) * std::sin(lon));
    }
    polyline(out, ring, s, true, imaginary);
  }
}

// A flat through p0 with unit normal n: a grid of half-side e, and the normal as an arrow.
void plane(DrawList& out, const Vec& p0, const Vec& n, const Style& style) {
  const auto [u, v] = plane_axes(n);
  const double e = style.extent;
  constexpr int lines = 8;
  for (int k = 0; k <= lines; ++k) {
    const double s = e * (2.0 * k / lines - 1);
    segment(out, p0 + s * u - e * v, p0 + s * u + e * v, style);
    segment(out, p0 - e * u + s * v, p0 + e * u + s * v, style);
  }
  if (style.solid) {
    const Rgba fill{style.color.r, style.color.g, style.color.b, style.color.a * 0.25f};
    const Vec a = p0 - e * u - e * v, b = p0 + e * u - e * v, c = p0 + e * u + e * v, d = p0 - e * u + e * v;
    out.triangle(at(a), at(b), at(c), fill);
    out.triangle(at(a), at(c), at(d), fill);
  }
  arrow(out, p0, p0 + 0.25 * e * n, style);
}

void line_through(DrawList& out, const Vec& p0, const Vec& d, const Style& style) {
  const Vec u = ga::unit(d);
  segment(out, p0 - style.extent * u, p0 + style.extent * u, style);
}

}  // namespace

// --- primitives ---------------------------------------------------------------------------------------

void segment(DrawList& out, const Vec& a, const Vec& b, const Style& style, bool dashed) {
  if (!dashed) {
    out.line(at(a), at(b), style.color, style.line_width);
    return;
  }
  const int n = std::max(2, style.dashes / 6);
  for (int k = 0; k < n; ++k) {  // n dashes, each followed by a gap of its length
    const double s = static_cast<double>(2 * k) / (2 * n - 1), e = static_cast<double>(2 * k + 1) / (2 * n - 1);
    out.line(at(a + s * (b - a)), at(a + e * (b - a)), style.color, style.line_width);
  }
}

int segments_for(const Style& style, const Vec& c, double r) noexcept {
  const int most = std::max(8, style.segments);
  const Detail& d = style.detail;
  if (!(d.focal > 0) || !(d.pixels > 0)) return most;
  const double distance = ga::norm(c - Vec(d.eye[0], d.eye[1], d.eye[2])) - r;
  if (!(distance > 1e-9)) return most;  // the camera inside it: as fine as allowed
  const double n = std::ceil(2 * pi * d.focal * r / (d.pixels * distance));
  return n >= most ? most : std::max(8, static_cast<int>(n));
}

void polyline(DrawList& out, const std::vector<Vec>& p, const Style& style, bool closed, bool dashed) {
  const std::size_t n = p.size();
  if (n < 2) return;
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    if (dashed && k % 2 == 1) continue;  // every other segment: a dash and a gap
    out.line(at(p[k]), at(p[(k + 1) % n]), style.color, style.line_width);
  }
}

void arrow(DrawList& out, const Vec& from, const Vec& to, const Style& style) {
  const Vec d = to - from;
  const double len = ga::norm(d);
  if (!(len > 0)) return;
  out.line(at(from), at(to), style.color, style.line_width);
  // a head an eighth of its length (at least a little), in the two planes through the shaft
  const Vec u = (1 / len) * d;
  const Vec side = ga::unit(ga::perpendicular(u)), other = ga::cross(u, side);
  const double h = std::min(0.125 * len + 0.02, 0.5 * len);
  for (const Vec& w : {side, other}) {
    out.line(at(to), at(to - h * u + 0.4 * h * w), style.color, style.line_width);
    out.line(at(to), at(to - h * u - 0.4 * h * w), style.color, style.line_width);
  }
}

// --- elements -------------------------------------------------------------------------------------------

void draw(DrawList& out, const Pnt& x, const Style& style) {
  if (!finite(x)) return void(++out.skipped.non_finite);
  // of zero weight (−ni·S = 0): a dual plane n + d ni
  if (!(std::abs(Round::weight(x)) > ga::tolerance::negligible<double> * ga::norm(Vec(x[0], x[1], x[2]))))
    return draw(out, Dlp(x[0], x[1], x[2], x[4]), style);
  const auto c = Round::center_checked(x);
  if (!c) return void(++out.skipped.at_infinity);
  const Vec centre = location_of(*c);
  const double rho2 = Round::size(x);
  if (negligible_size(rho2, centre)) return out.point(at(centre), style.color, style.point_size);
  sphere(out, centre, std::sqrt(std::abs(rho2)), style, rho2 < 0);
}

void draw(DrawList& out, const Par& x, const Style& style) {
  if (!finite(x)) return void(++out.skipped.non_finite);
  if (!(Round::weight(x) > ga::tolerance::negligible<double> * (1 + ga::norm(Vec(x[6], x[7], x[8]))))) {
    // no direction of its own: a flat point w (p∧ni), or a direction d∧ni
    const Flp f(x[6], x[7], x[8], x[9]);
    if (std::abs(x[9]) > 0) return draw(out, f, style);
    return draw(out, Drv(x[6], x[7], x[8]), style);
  }
  const auto c = Round::center_checked(x);
  if (!c) return void(++out.skipped.at_infinity);
  const Vec centre = location_of(*c);
  const double rho2 = Round::size(x);
  if (negligible_size(rho2, centre)) {  // a tangent vector at its location
    arrow(out, location_of(Tangent::location(x)),
          location_of(Tangent::location(x)) + direction_vector(Tangent::direction(x)), style);
    return out.point(at(centre), style.color, style.point_size);
  }
  if (rho2 > 0) {
    if (const auto pq = Round::split_checked(x)) {
      const Vec p = location_of(pq->first), q = location_of(pq->second);
      segment(out, p, q, style);
      out.point(at(p), style.color, style.point_size);
      out.point(at(q), style.color, style.point_size);
      return;
    }
  }
  // imaginary (or too close to split): its real counterpart c ± r d̂, dashed and dimmed
  const Vec d = ga::unit(direction_vector(Round::direction(x)));
  const double r = std::sqrt(std::abs(rho2));
  Style s = style;
  s.color = dimmed(style);
  segment(out, centre - r * d, centre + r * d, style, true);
  out.point(at(centre - r * d), s.color, style.point_size);
  out.point(at(centre + r * d), s.color, style.point_size);
}

void draw(DrawList& out, const Cir& x, const Style& style) {
  if (!finite(x)) return void(++out.skipped.non_finite);
  if (!(Round::weight(x) > 0)) {  // through collinear points: a line
    const Lin l(x.get<blades::e12ni>(), x.get<blades::e13ni>(), x.get<blades::e23ni>(), x.get<blades::e1noni>(),
                x.get<blades::e2noni>(), x.get<blades::e3noni>());
    return draw(out, l, style);
  }
  const auto c = Round::center_checked(x);
  if (!c) return void(++out.skipped.at_infinity);
  const Vec centre = location_of(*c);
  const double rho2 = Round::size(x);
  if (negligible_size(rho2, centre) || !std::isfinite(rho2)) return void(++out.skipped.zero_size);
  const bool imaginary = rho2 < 0;
  const int n =
      imaginary ? std::max(4, style.dashes) * 2 : std::max(8, segments_for(style, centre, std::sqrt(std::abs(rho2))));
  std::vector<Vec> ring(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const auto p = Round::point_checked(x, 2 * pi * k / n);
    if (!p) return void(++out.skipped.at_infinity);
    ring[static_cast<std::size_t>(k)] = location_of(*p);
  }
  polyline(out, ring, style, true, imaginary);
  // its orientation: an arrowhead at θ = 0 pointing along the turning sense, in the circle's plane
  const double r = std::sqrt(std::abs(rho2));
  const Vec p0 = ring[0];
  const Vec tangent = ga::unit(location_of(Round::point(x, 1e-3)) - p0), inward = ga::unit(centre - p0);
  const double h = 0.12 * r;
  out.line(at(p0), at(p0 - h * tangent + 0.5 * h * inward), style.color, style.line_width);
  out.line(at(p0), at(p0 - h * tangent - 0.5 * h * inward), style.color, style.line_width);
}

void draw(DrawList& out, const Sph& x, const Style& style) {
  if (!finite(x)) return void(++out.skipped.non_finite);
  if (!(Round::weight(x) > 0)) {  // through coplanar points: a plane
    return draw(
        out, Pln(x.get<blades::e123ni>(), x.get<blades::e12noni>(), x.get<blades::e13noni>(), x.get<blades::e23noni>()),
        style);
  }
  const auto c = Round::center_checked(x);
  if (!c) return void(++out.skipped.at_infinity);
  const Vec centre = location_of(*c);
  const double rho2 = Round::size(x);
  if (negligible_size(rho2, centre) || !std::isfinite(rho2)) return void(++out.skipped.zero_size);
  sphere(out, centre, std::sqrt(std::abs(rho2)), style, rho2 < 0);
}

namespace {
// A line, direct (Lin) or dual (Dll: the garden's Flat::direction and location read it through its dual).
template <class L>
void line_of(DrawList& out, const L& x, const Style& style) {
  if (!finite(x)) return void(++out.skipped.non_finite);
  const Vec d = direction_vector(Flat::direction(x));
  if (!(ga::norm(d) > 0)) return void(++out.skipped.zero_size);
  const auto p0 = Flat::location_checked(x, point(0, 0, 0));
  if (!p0) return void(++out.skipped.at_infinity);
  line_through(out, location_of(*p0), d, style);
}

// A plane, direct (Pln) or dual (Dlp), read the same way.
template <class P>
void plane_of(DrawList& out, const P& x, const Style& style) {
  if (!finite(x)) return void(++out.skipped.non_finite);
  const Vec n = normal_of(Flat::direction(x));
  if (!(ga::norm(n) > 0)) return void(++out.skipped.zero_size);
  const auto p0 = Flat::location_checked(x, point(0, 0, 0));
  if (!p0) return void(++out.skipped.at_infinity);
  plane(out, location_of(*p0), n, style);
}
}  // namespace

void draw(DrawList& out, const Lin& x, const Style& style) { line_of(out, x, style); }
void draw(DrawList& out, const Dll& x, const Style& style) { line_of(out, x, style); }
void draw(DrawList& out, const Pln& x, const Style& style) { plane_of(out, x, style); }
void draw(DrawList& out, const Dlp& x, const Style& style) { plane_of(out, x, style); }

void draw(DrawList& out, const Flp& x, const Style& style) {
  if (!finite(x)) return void(++out.skipped.non_finite);
  const auto p = Flat::location_checked(x, point(0, 0, 0));
  if (!p) return void(++out.skipped.at_infinity);
  out.point(at(location_of(*p)), style.color, style.point_size);
}

void draw(DrawList& out, const Drv& x, const Style& style) {
  if (!finite(x)) return void(++out.skipped.non_finite);
  const Vec d = direction_vector(x);
  if (!(ga::norm(d) > 0)) return void(++out.skipped.zero_size);
  arrow(out, Vec(0, 0, 0), d, style);
}

void draw(DrawList& out, const Tnv& x, const Style& style) {
  if (!finite(x)) return void(++out.skipped.non_finite);
  const Vec d = direction_vector(Tangent::direction(x));
  if (!(ga::norm(d) > 0)) return void(++out.skipped.zero_size);
  const auto p = Round::center_checked(x);
  const Vec from = p ? location_of(*p) : Vec(0, 0, 0);
  arrow(out, from, from + d, style);
  out.point(at(from), style.color, style.point_size);
}

void draw(DrawList& out, const Vec& x, const Style& style) {
  if (!finite(x)) return void(++out.skipped.non_finite);
  if (!(ga::norm(x) > 0)) return void(++out.skipped.zero_size);
  arrow(out, Vec(0, 0, 0), x, style);
}

void draw(DrawList& out, const Mot& m, double size, const Style& style) {
  if (!finite(m) || !std::isfinite(size)) return void(++out.skipped.non_finite);
  if (!(size > 0)) return void(++out.skipped.zero_size);  // axes of no length: nothing to see
  const sim::Frame<double> f(m);
  const Vec p = f.pos();
  const Rgba axes[3] = {
      {1, 0.25f, 0.25f, style.color.a}, {0.3f, 1, 0.3f, style.color.a}, {0.35f, 0.5f, 1, style.color.a}};
  const Vec dirs[3] = {f.right(), f.up(), f.forward()};
  for (int k = 0; k < 3; ++k) {
    Style s = style;
    s.color = axes[k];
    arrow(out, p, p + size * dirs[k], s);
  }
}

std::optional<Mot> as_motor(const runtime::Value& v) noexcept {
  namespace sets = ga::cga_sets;
  if (v.algebra != runtime::AlgebraId::cga) return std::nullopt;
  const auto s = v.set;
  if (s == sets::Mot || s == sets::Rot || s == sets::Trs) return v.to<sets::Mot>();
  // a product of motors (trs(…) * mot(…)) keeps only the motor blades it reaches: with its scalar part
  // (bit 0, the blade of mask 0) and a blade beyond it, it is still a versor, drawn as the frame it places
  if ((s & ~sets::Mot) == 0 && (s & 1) != 0 && (s & ~ga::BladeSet{1}) != 0) return v.to<sets::Mot>();
  return std::nullopt;
}

bool draw(DrawList& out, const runtime::Value& v, const Style& style) {
  namespace sets = ga::cga_sets;
  if (v.algebra != runtime::AlgebraId::cga) return ++out.skipped.undrawable, false;
  if (const auto m = as_motor(v)) return draw(out, *m, style.frame_size, style), true;
  const auto s = v.set;
  if (s == sets::Pnt) return draw(out, v.to<sets::Pnt>(), style), true;
  if (s == sets::Par) return draw(out, v.to<sets::Par>(), style), true;
  if (s == sets::Cir) return draw(out, v.to<sets::Cir>(), style), true;
  if (s == sets::Sph) return draw(out, v.to<sets::Sph>(), style), true;
  if (s == sets::Lin) return draw(out, v.to<sets::Lin>(), style), true;
  if (s == sets::Dll) return draw(out, v.to<sets::Dll>(), style), true;
  if (s == sets::Pln) return draw(out, v.to<sets::Pln>(), style), true;
  if (s == sets::Dlp) return draw(out, v.to<sets::Dlp>(), style), true;
  if (s == sets::Flp) return draw(out, v.to<sets::Flp>(), style), true;
  if (s == sets::Drv) return draw(out, v.to<sets::Drv>(), style), true;
  if (s == sets::Tnv) return draw(out, v.to<sets::Tnv>(), style), true;
  if (s == sets::Vec) return draw(out, v.to<sets::Vec>(), style), true;
  // a subset of a named type's blades (a point whose no part vanished, a bivector): read as the smallest
  // type that holds it, grade by grade
  const auto within = [s](ga::BladeSet t) { return (s & ~t) == 0; };
  if (within(sets::Dlp) && !within(sets::Vec)) return draw(out, v.to<sets::Dlp>(), style), true;
  if (within(sets::Pnt)) return draw(out, v.to<sets::Pnt>(), style), true;
  if (within(sets::Drv)) return draw(out, v.to<sets::Drv>(), style), true;
  if (within(sets::Tnv)) return draw(out, v.to<sets::Tnv>(), style), true;
  if (within(sets::Flp)) return draw(out, v.to<sets::Flp>(), style), true;
  if (within(sets::Dll)) return draw(out, v.to<sets::Dll>(), style), true;
  if (within(sets::Par)) return draw(out, v.to<sets::Par>(), style), true;
  if (within(sets::Lin)) return draw(out, v.to<sets::Lin>(), style), true;
  if (within(sets::Cir)) return draw(out, v.to<sets::Cir>(), style), true;
  if (within(sets::Pln)) return draw(out, v.to<sets::Pln>(), style), true;
  if (within(sets::Sph)) return draw(out, v.to<sets::Sph>(), style), true;
  ++out.skipped.undrawable;
  return false;
}

}  // namespace versor::render
