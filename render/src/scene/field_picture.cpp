// The fields of the Scene's picture (scene_picture.hpp): tracers carried by a field's flow, and arrows of
// its velocity. A fluid's flow moves a point by dt·u(x) (u trilinear between cells, sim::Field::sample);
// a hyper fluid's by its interpolated boost x ← K x K̃, K = 1 + dt τ(x) (sim::HyperFluid::warp), whose
// velocity at x is what that boost does to x in a step, divided by the step.
#include <algorithm>
#include <cmath>

#include "versor/render/scene_picture.hpp"
#include "versor/sim/hyper_fluid.hpp"

namespace versor::render {
namespace {

using cga::Vec;

// The box, cell sizes and spacing of a field entity's grid, whichever kind it is.
struct Grid {
  int n[3] = {1, 1, 1};
  float h = 1;
  cgaf::Vec origin{0, 0, 0};
  bool known = false;
};
Grid grid_of(const scene::Scene& s, int i) {
  Grid g;
  auto take = [&](const auto& f) {
    g.n[0] = f.nx(), g.n[1] = f.ny(), g.n[2] = f.nz();
    g.h = f.spacing();
    g.origin = f.origin();
    g.known = true;
  };
  if (const auto* f = s.fluid(i)) take(f->velocity());
  if (const auto* f = s.hyper_fluid(i)) take(f->velocity());
  return g;
}

// m points along each axis that has more than one cell, m^d ≤ most (d those axes), and no more than its
// cells: the lattice the tracers start on.
std::array<int, 3> lattice(const Grid& g, int most) {
  const int d = (g.n[0] > 1) + (g.n[1] > 1) + (g.n[2] > 1);
  int m = 1;
  if (d > 0 && most > 0) {
    m = static_cast<int>(std::floor(std::pow(static_cast<double>(most), 1.0 / d)));
    while (std::pow(m + 1.0, d) <= most) ++m;  // the root's rounding
    while (m > 1 && std::pow(static_cast<double>(m), d) > most) --m;
  }
  return {std::min(g.n[0], m), std::min(g.n[1], m), std::min(g.n[2], m)};
}

// Point k of m spread over the box's side [lo, hi]: the middles of m equal parts (the side's middle for m = 1).
float spread(float lo, float hi, int k, int m) {
  return lo + (hi - lo) * (static_cast<float>(k) + 0.5f) / static_cast<float>(m);
}

}  // namespace

void ScenePicture::carry(const scene::Scene& s, int i, Tracers& t) const {
  const Grid g = grid_of(s, i);
  if (!g.known) return;
  if (t.asked != field_points || t.x0.empty()) {  // (re)seed on the lattice
    t = Tracers{};
    t.asked = field_points;
    for (int a = 0; a < 3; ++a) {
      t.lo[static_cast<std::size_t>(a)] = g.origin[a];
      t.hi[static_cast<std::size_t>(a)] = g.origin[a] + g.h * static_cast<float>(g.n[a] - 1);
    }
    const auto m = lattice(g, field_points);
    if (field_points > 0)
      for (int c = 0; c < m[2]; ++c)
        for (int b = 0; b < m[1]; ++b)
          for (int a = 0; a < m[0]; ++a) {
            t.x0.push_back(spread(t.lo[0], t.hi[0], a, m[0]));
            t.y0.push_back(spread(t.lo[1], t.hi[1], b, m[1]));
            t.z0.push_back(spread(t.lo[2], t.hi[2], c, m[2]));
          }
    t.x = t.x0, t.y = t.y0, t.z = t.z0;
    t.frame = s.frame();
    return;
  }
  if (s.frame() == t.frame) return;  // carried to this frame already
  const float dt = static_cast<float>(s.frame() - t.frame) / static_cast<float>(s.fps());
  t.frame = s.frame();
  const std::size_t n = t.x.size();
  if (const auto* f = s.hyper_fluid(i)) {
    f->warp(t.x.data(), t.y.data(), t.z.data(), n, dt);
  } else if (const auto* f = s.fluid(i)) {
    for (std::size_t k = 0; k < n; ++k) {
      const cgaf::Vec u = f->velocity().sample(cgaf::Vec(t.x[k], t.y[k], t.z[k]));
      t.x[k] += dt * u[0], t.y[k] += dt * u[1], t.z[k] += dt * u[2];
    }
  }
  // out of the box by more than a cell, or not finite: back to the seed (so the picture stays full)
  const float margin = g.h;
  for (std::size_t k = 0; k < n; ++k) {
    const float p[3] = {t.x[k], t.y[k], t.z[k]};
    bool inside = true;
    for (std::size_t a = 0; a < 3; ++a)
      inside = inside && std::isfinite(p[a]) && p[a] >= t.lo[a] - margin && p[a] <= t.hi[a] + margin;
    if (!inside) t.x[k] = t.x0[k], t.y[k] = t.y0[k], t.z[k] = t.z0[k];
  }
}

std::vector<Vec> ScenePicture::tracers(int i) const {
  std::vector<Vec> out;
  if (i < 0 || static_cast<std::size_t>(i) >= fields_.size()) return out;
  const Tracers& t = fields_[static_cast<std::size_t>(i)];
  for (std::size_t k = 0; k < t.x.size(); ++k) out.emplace_back(t.x[k], t.y[k], t.z[k]);
  return out;
}

void ScenePicture::draw_field(DrawList& out, const scene::Scene& s, int i, const Style& style) const {
  if (static_cast<std::size_t>(i) < fields_.size()) {
    const Tracers& t = fields_[static_cast<std::size_t>(i)];
    const float size = std::max(2.0f, 3 * style.line_width);
    for (std::size_t k = 0; k < t.x.size(); ++k) out.point({t.x[k], t.y[k], t.z[k]}, style.color, size);
  }
  if (field_arrows <= 0) return;
  const Grid g = grid_of(s, i);
  if (!g.known) return;
  Style faint = style;
  faint.color.a *= 0.6f;
  const auto m = lattice(g, field_arrows * field_arrows * field_arrows);
  const float dt = 1.0f / static_cast<float>(s.fps());
  for (int c = 0; c < m[2]; ++c)
    for (int b = 0; b < m[1]; ++b)
      for (int a = 0; a < m[0]; ++a) {
        float x = spread(g.origin[0], g.origin[0] + g.h * static_cast<float>(g.n[0] - 1), a, m[0]);
        float y = spread(g.origin[1], g.origin[1] + g.h * static_cast<float>(g.n[1] - 1), b, m[1]);
        float z = spread(g.origin[2], g.origin[2] + g.h * static_cast<float>(g.n[2] - 1), c, m[2]);
        const Vec from(x, y, z);
        Vec u(0, 0, 0);
        if (const auto* f = s.hyper_fluid(i)) {  // the boost's displacement over one step, per second
          f->warp(&x, &y, &z, 1, dt);
          u = (1.0 / dt) * (Vec(x, y, z) - from);
        } else if (const auto* f = s.fluid(i)) {
          const cgaf::Vec v = f->velocity().sample(cgaf::Vec(x, y, z));
          u = Vec(v[0], v[1], v[2]);
        }
        if (std::isfinite(u[0]) && std::isfinite(u[1]) && std::isfinite(u[2]))
          arrow(out, from, from + arrow_seconds * u, faint);  // a still field has no arrows (length 0)
      }
}

}  // namespace versor::render
