// The element layer against the garden and plain vector geometry, without GL: what each element turns
// into lies where the element is.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <versor/render/camera.hpp>
#include <versor/render/draw.hpp>

namespace {

using namespace versor::cga;
namespace render = versor::render;
constexpr double pi = std::numbers::pi;

Vec at(const render::Vertex& v) { return Vec(v.x, v.y, v.z); }
double distance(const Vec& a, const Vec& b) { return versor::ga::norm(a - b); }

// The circumcentre of a, b, c by plain vector geometry (no CGA): c0 = a + (|u|²(v·v − u·v) v' ...) —
// solved as the point of the plane equidistant from the three.
Vec circumcentre(const Vec& a, const Vec& b, const Vec& c) {
  const Vec u = b - a, v = c - a, n = versor::ga::cross(u, v);
  const double nn = versor::ga::dot(n, n);
  const Vec w = (versor::ga::dot(u, u) * versor::ga::cross(v, n) + versor::ga::dot(v, v) * versor::ga::cross(n, u));
  return a + (0.5 / nn) * w;
}

TEST(Draw, CircleListLiesOnTheCircle) {
  const Vec a(1.3, -0.2, 0.5), b(-0.4, 0.9, 0.1), c(0.2, 0.3, -1.1);
  const Vec centre = circumcentre(a, b, c);
  const double r = distance(centre, a);
  const Vec n = versor::ga::unit(versor::ga::cross(b - a, c - a));
  render::DrawList list;
  render::Style style;
  style.segments = 64;
  render::draw(list, Cir(point(a) ^ point(b) ^ point(c)), style);
  ASSERT_EQ(list.skipped.total(), 0);
  ASSERT_GE(list.lines.size(), 2u * 64);
  for (std::size_t k = 0; k < 2 * 64; ++k) {  // the ring: every vertex at r from the centre
    EXPECT_NEAR(distance(at(list.lines[k]), centre), r, 2e-6 * (1 + r)) << k;
  }
  for (const auto& v : list.lines)  // ring and arrowhead: all in the carrier plane
    EXPECT_NEAR(versor::ga::dot(at(v) - centre, n), 0, 2e-6) << "off the plane";
  // closed: the last segment ends where the first starts
  EXPECT_NEAR(distance(at(list.lines[2 * 64 - 1]), at(list.lines[0])), 0, 1e-6);
}

TEST(Draw, CircleIsOrientedByItsArrowhead) {
  // counter-clockwise about +z: at θ = 0 (+x) it turns towards +y, so the head's barbs trail below (−y)
  render::DrawList list;
  render::draw(list, Cir(point(1, 0, 0) ^ point(0, 1, 0) ^ point(-1, 0, 0)), {.segments = 32});
  ASSERT_EQ(list.lines.size(), 2u * 32 + 4);
  for (std::size_t k = 2 * 32; k < list.lines.size(); k += 2) {
    EXPECT_NEAR(list.lines[k].x, 1, 1e-6);  // the tip at (1, 0, 0)
    EXPECT_LT(list.lines[k + 1].y, 0);      // the barbs behind it
  }
  // the reverse circle's barbs lie above
  render::DrawList back;
  render::draw(back, Cir(point(-1, 0, 0) ^ point(0, 1, 0) ^ point(1, 0, 0)), {.segments = 32});
  for (std::size_t k = 2 * 32; k < back.lines.size(); k += 2) EXPECT_GT(back.lines[k + 1].y, 0);
}

TEST(Draw, ImaginaryCircleIsDashedAtItsRealRadius) {
  // the dual circle of two dual spheres apart meets in an imaginary circle; built directly here: the
  // circle of radius 0.5 about the origin in the xy plane, made imaginary by the sign of its size
  const Pnt s = Round::dls_imaginary(Vec(0, 0, 0), 0.5);
  const Cir k = Cir(versor::ga::undual(s ^ Dlp(0, 0, 1, 0)));  // the sphere's imaginary section z = 0
  ASSERT_LT(Round::size(k), 0);
  render::DrawList list;
  render::Style style;
  style.dashes = 24;
  render::draw(list, k, style);
  ASSERT_EQ(list.skipped.total(), 0);
  const std::size_t ring = 2 * 24;  // 2·dashes pieces of which every other is drawn
  ASSERT_EQ(list.lines.size(), 2 * ring / 2 + 4);
  for (std::size_t v = 0; v < ring; ++v) {
    EXPECT_NEAR(distance(at(list.lines[v]), Vec(0, 0, 0)), 0.5, 1e-6);
    EXPECT_NEAR(list.lines[v].z, 0, 1e-6);
  }
  // gaps: consecutive dashes do not touch
  EXPECT_GT(distance(at(list.lines[1]), at(list.lines[2])), 0.01);
}

TEST(Draw, PairIsItsTwoPointsAndTheSegment) {
  const Vec p(0.5, -1, 2), q(-1, 0.25, 0.75);
  render::DrawList list;
  render::draw(list, Par(point(p) ^ point(q)));
  ASSERT_EQ(list.points.size(), 2u);
  ASSERT_EQ(list.lines.size(), 2u);
  const Vec a = at(list.points[0]), b = at(list.points[1]);
  EXPECT_NEAR(std::min(distance(a, p), distance(a, q)), 0, 1e-6);
  EXPECT_NEAR(std::min(distance(b, p), distance(b, q)), 0, 1e-6);
  EXPECT_NEAR(distance(a, b), distance(p, q), 1e-6);
}

TEST(Draw, ImaginaryPairIsDashed) {
  // the section of an imaginary sphere of radius 0.5 by the planes z = 0 and y = 0: an imaginary pair on
  // the x axis whose real counterpart is (±0.5, 0, 0)
  const Pnt s = Round::dls_imaginary(Vec(0, 0, 0), 0.5);
  const Par x = Par(versor::ga::undual((s ^ Dlp(0, 0, 1, 0)) ^ Dlp(0, 1, 0, 0)));
  ASSERT_LT(Round::size(x), 0);
  render::DrawList list;
  render::Style style;
  style.dashes = 48;
  render::draw(list, x, style);
  EXPECT_EQ(list.skipped.total(), 0);
  EXPECT_EQ(list.lines.size(), 2u * (48 / 6));  // dashes, not one segment
  ASSERT_EQ(list.points.size(), 2u);
  for (const auto& p : list.points) {
    EXPECT_NEAR(std::abs(p.x), 0.5, 1e-6);
    EXPECT_LT(p.a, 1);  // dimmed
  }
}

TEST(Draw, SpheresAtTheirRadius) {
  const Vec c(0.3, -0.7, 1.9);
  for (const bool solid : {false, true})
    for (const Pnt& s : {Round::dls(c, 0.8), Round::dls_imaginary(c, 0.8)}) {
      render::DrawList list;
      render::draw(list, s, {.solid = solid});
      const auto& v = solid ? (Round::size(s) < 0 ? list.blended : list.triangles) : list.lines;
      ASSERT_FALSE(v.empty());
      for (const auto& x : v) EXPECT_NEAR(distance(at(x), c), 0.8, 2e-6);
      // an imaginary sphere is translucent
      EXPECT_EQ(v[0].a < 1, Round::size(s) < 0);
    }
  // the direct sphere through four points
  const Sph direct = Round::sphere(point(1, 0, 0), point(0, 1, 0), point(-1, 0, 0), point(0, 0, 1));
  render::DrawList list;
  render::draw(list, direct);
  for (const auto& x : list.lines) EXPECT_NEAR(distance(at(x), Vec(0, 0, 0)), 1, 2e-6);
}

TEST(Draw, LinesAndTheirDualsAreTheSameSegment) {
  const Vec p(1, 2, 3), d(0.5, -1, 0.25);
  const Lin l = Flat::line(point(p), d);
  render::DrawList a, b;
  render::draw(a, l, {.extent = 3});
  render::draw(b, Dll(versor::ga::dual(l)), {.extent = 3});
  ASSERT_EQ(a.lines.size(), 2u);
  ASSERT_EQ(b.lines.size(), 2u);
  const Vec u = versor::ga::unit(d);
  for (const auto* list : {&a, &b})
    for (const auto& v : list->lines) {
      const Vec w = at(v) - p;  // on the line: no part across it
      EXPECT_NEAR(versor::ga::norm(w - versor::ga::dot(w, u) * u), 0, 1e-5);
    }
  EXPECT_NEAR(distance(at(a.lines[0]), at(a.lines[1])), 6, 1e-5);
  // the same ends (up to the order a dual's orientation gives)
  const double same = distance(at(a.lines[0]), at(b.lines[0])) + distance(at(a.lines[1]), at(b.lines[1]));
  const double swapped = distance(at(a.lines[0]), at(b.lines[1])) + distance(at(a.lines[1]), at(b.lines[0]));
  EXPECT_NEAR(std::min(same, swapped), 0, 1e-5);
}

TEST(Draw, PlanesLieInThePlane) {
  const Vec n = versor::ga::unit(Vec(1, 1, 0.5));
  const double d = 1.5;  // x·n = d
  for (int form = 0; form < 2; ++form) {
    render::DrawList list;
    if (form == 0)
      render::draw(list, Flat::plane(n, d));
    else
      render::draw(list, Pln(versor::ga::undual(Flat::plane(n, d))));
    ASSERT_GT(list.lines.size(), 8u);
    const std::size_t grid = list.lines.size() - 10;  // the last 5 segments are the normal's arrow
    for (std::size_t k = 0; k < grid; ++k) EXPECT_NEAR(versor::ga::dot(at(list.lines[k]), n), d, 1e-5) << form;
  }
}

TEST(Draw, PointsFlatPointsAndArrows) {
  render::DrawList list;
  render::draw(list, point(1, 2, 3));
  render::draw(list, Flat::flat_point(point(-1, 0, 4)));
  ASSERT_EQ(list.points.size(), 2u);
  EXPECT_NEAR(distance(at(list.points[0]), Vec(1, 2, 3)), 0, 1e-6);
  EXPECT_NEAR(distance(at(list.points[1]), Vec(-1, 0, 4)), 0, 1e-6);
  // a direction from the origin, a tangent at its location: the shaft ends at location + vector
  render::DrawList arrows;
  render::draw(arrows, Drv(0, 2, 0));
  EXPECT_NEAR(distance(at(arrows.lines[1]), Vec(0, 2, 0)), 0, 1e-6);
  render::DrawList tangent;
  render::draw(tangent, Tangent::vector(point(1, 1, 0), Vec(0, 0, 0.5)));
  ASSERT_FALSE(tangent.lines.empty());
  EXPECT_NEAR(distance(at(tangent.lines[0]), Vec(1, 1, 0)), 0, 1e-6);
  EXPECT_NEAR(versor::ga::dot(at(tangent.lines[1]) - Vec(1, 1, 0), Vec(0, 0, 1)) > 0, 1, 0);
}

TEST(Draw, FrameAxes) {
  const Mot m = Mot(Gen::trs(Vec(1, 0, 0)) * Gen::rot(Vec(0, 0, 1), pi / 2));
  render::DrawList list;
  render::draw(list, m, 2.0);
  ASSERT_EQ(list.lines.size(), 3u * 10);                              // three arrows of five segments
  EXPECT_NEAR(distance(at(list.lines[1]), Vec(1, 2, 0)), 0, 1e-6);    // x turned to +y
  EXPECT_NEAR(distance(at(list.lines[11]), Vec(-1, 0, 0)), 0, 1e-6);  // y turned to −x
}

TEST(Draw, DegenerateElementsAreSkippedAndCounted) {
  render::DrawList list;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  render::draw(list, Pnt(nan, 0, 0, 1, 0));
  EXPECT_EQ(list.skipped.non_finite, 1);
  render::draw(list, Cir(point(0, 0, 0) ^ point(0, 0, 0) ^ point(1, 0, 0)));  // zero
  render::draw(list, Sph{});                                                  // zero
  render::draw(list, Dlp(0, 0, 0, 1));                                        // the plane at infinity
  render::draw(list, Lin{});
  EXPECT_EQ(list.skipped.total(), 5);
  EXPECT_TRUE(list.lines.empty());
  EXPECT_TRUE(list.points.empty());
  EXPECT_TRUE(list.triangles.empty());
  // a circle of zero radius: a tangent bivector
  render::DrawList tangent;
  render::draw(tangent, Cir(Tangent::at(Round::sphere(point(1, 0, 0), point(0, 1, 0), point(-1, 0, 0), point(0, 0, 1)),
                                        point(1, 0, 0))));
  EXPECT_EQ(tangent.skipped.zero_size, 1);
  EXPECT_TRUE(tangent.lines.empty());
}

TEST(Draw, ValuesByTheirType) {
  using versor::runtime::Value;
  render::DrawList a, b;
  EXPECT_TRUE(render::draw(a, Value::from(Cir(point(1, 0, 0) ^ point(0, 1, 0) ^ point(-1, 0, 0)))));
  render::draw(b, Cir(point(1, 0, 0) ^ point(0, 1, 0) ^ point(-1, 0, 0)));
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t k = 0; k < a.lines.size(); ++k) EXPECT_EQ(a.lines[k].x, b.lines[k].x);
  render::DrawList c;
  EXPECT_FALSE(render::draw(c, Value::scalar(2)));
  EXPECT_EQ(c.skipped.undrawable, 1);
  EXPECT_TRUE(render::draw(c, Value::from(Gen::rot(Vec(0, 0, 1), 0.3))));  // a rotor: its frame
  EXPECT_EQ(c.lines.size(), 30u);
  // a product of motors keeps only the motor blades it reaches (no e123ni here): still its frame, at the
  // translator's place, axes frame_size long
  const auto m = versor::runtime::Value::from(Gen::trs(Vec(1, 2, 3)) * Gen::rot(Vec(0, 0, 1), 0.3));
  render::DrawList d;
  EXPECT_TRUE(render::draw(d, m, {.frame_size = 0.5}));
  ASSERT_EQ(d.lines.size(), 30u);
  EXPECT_NEAR(d.lines[0].x, 1, 1e-6);
  EXPECT_NEAR(d.lines[0].y, 2, 1e-6);
  EXPECT_NEAR(d.lines[0].z, 3, 1e-6);
  const double dx = d.lines[1].x - 1, dy = d.lines[1].y - 2, dz = d.lines[1].z - 3;
  EXPECT_NEAR(std::sqrt(dx * dx + dy * dy + dz * dz), 0.5, 1e-6);  // the x axis's shaft
}

// Rounds cut by projected size: about one segment per 4 px of the projected circumference, 8 at least,
// Style::segments at most — a circle of radius r at distance d from a camera of focal f pixels.
TEST(Draw, DetailCutsRoundsByProjectedSize) {
  const auto camera = render::Camera::look_at(Vec(0, 0, 10), Vec(0, 0, 0));
  const render::Detail detail = camera.detail(720);
  EXPECT_NEAR(detail.focal, 360 / std::tan(pi / 6), 1e-9);  // (h/2)/tan(fov/2), fov 60°
  const render::Style s{.segments = 96, .detail = detail};
  const double f = detail.focal;
  // radius 0.5 at 10 m: 2π f 0.5 / (4 · 9.5) ≈ 51.6 → 52 segments
  EXPECT_EQ(render::segments_for(s, Vec(0, 0, 0), 0.5), static_cast<int>(std::ceil(2 * pi * f * 0.5 / (4 * 9.5))));
  EXPECT_EQ(render::segments_for(s, Vec(0, 0, -200), 0.1), 8);                            // far and small: the least
  EXPECT_EQ(render::segments_for(s, Vec(0, 0, 8), 1), 96);                                // near and large: the most
  EXPECT_EQ(render::segments_for(s, Vec(0, 0, 10), 1), 96);                               // the eye inside it
  EXPECT_EQ(render::segments_for(render::Style{.segments = 96}, Vec(0, 0, 0), 0.5), 96);  // no detail
  render::DrawList list;
  render::draw(list, Cir(point(0.5, 0, 0) ^ point(0, 0.5, 0) ^ point(-0.5, 0, 0)), s);
  EXPECT_EQ(list.segment_count(), 52u + 2u);  // the ring and its arrowhead's two strokes
}

}  // namespace
