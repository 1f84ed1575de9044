// The Scene's picture (scene_picture.hpp).
#include "versor/render/scene_picture.hpp"

#include <cmath>

#include "versor/runtime/evaluator.hpp"

namespace versor::render {
namespace {

using cga::Vec;

// A patch number: its literal value, or its expression evaluated once (the loader checked it parses).
double number(const scene::Given<double>& g, double fallback) {
  if (g.expr.empty()) return g.given ? g.value : fallback;
  runtime::Session session;
  const auto v = session.run(g.expr.text);
  return v && v->is_scalar() ? v->get(0) : fallback;
}
Vec triple(const scene::Triple& t, const Vec& fallback) {
  return Vec(number(t[0], fallback[0]), number(t[1], fallback[1]), number(t[2], fallback[2]));
}

const scene::EntitySpec* spec_of(const scene::Patch& p, const std::string& name) {
  for (const auto& e : p.entities)
    if (e.name == name) return &e;
  return nullptr;
}

}  // namespace

ScenePicture::ScenePicture(const scene::Scene& s) {
  const int n = s.entity_count();
  looks_.resize(static_cast<std::size_t>(n));
  trails_.resize(static_cast<std::size_t>(n));
  fields_.resize(static_cast<std::size_t>(n));
  const auto& params = s.params();
  for (int i = 1; i < n; ++i) {
    const std::string& name = s.entity(i).name;
    Look& l = looks_[static_cast<std::size_t>(i)];
    l.color = params.find(name + ".color.r").value_or(-1);
    l.alpha = params.find(name + ".alpha").value_or(-1);
    l.line_width = params.find(name + ".line_width").value_or(-1);
    l.visible = params.find(name + ".visible").value_or(-1);
    if (const auto* spec = spec_of(s.patch(), name)) {
      l.rows = spec->resolution[0];
      l.columns = spec->resolution[1];
      l.size = number(spec->size, 1);
      const double seconds = number(spec->trail, 0);
      if (seconds > 0) l.trail = static_cast<std::size_t>(std::ceil(seconds * s.fps())) + 1;
    }
  }
  const auto& r = s.patch().render;
  background_ = Rgba{static_cast<float>(number(r.background[0], 0)), static_cast<float>(number(r.background[1], 0)),
                     static_cast<float>(number(r.background[2], 0)), 1};
  const auto& c = r.camera;
  fixed_ = Camera::look_at(triple(c.position, Vec(0, 0, 5)), triple(c.target, Vec(0, 0, 0)), Vec(0, 1, 0),
                           number(c.fov, 60));
  if (!c.entity.empty()) ride_ = s.find_entity(c.entity).value_or(-1);
  record(s);
}

Vec ScenePicture::anchor(const scene::Scene& s, int i) noexcept {
  const auto& e = s.entity(i);
  if (e.kind == scene::EntityKind::chain) {
    const auto j = s.joints(i);
    if (!j.empty()) return j.back();
  }
  if (e.kind == scene::EntityKind::element) {
    if (const runtime::Value* x = s.shape(i)) {
      namespace sets = ga::cga_sets;
      std::optional<cga::Pnt> c;
      if (x->set == sets::Cir) c = cga::Round::center_checked(x->to<sets::Cir>());
      if (x->set == sets::Sph) c = cga::Round::center_checked(x->to<sets::Sph>());
      if (x->set == sets::Par) c = cga::Round::center_checked(x->to<sets::Par>());
      if (x->set == sets::Pnt) c = cga::Round::center_checked(x->to<sets::Pnt>());
      if (c) return Vec((*c)[0], (*c)[1], (*c)[2]);
    }
  }
  return e.placement.position;
}

void ScenePicture::record(const scene::Scene& s) {
  for (int i = 1; i < s.entity_count() && static_cast<std::size_t>(i) < fields_.size(); ++i) {
    const auto kind = s.entity(i).kind;
    if (kind == scene::EntityKind::fluid || kind == scene::EntityKind::hyper_fluid)
      carry(s, i, fields_[static_cast<std::size_t>(i)]);
  }
  for (int i = 1; i < s.entity_count(); ++i) {
    const Look& l = looks_[static_cast<std::size_t>(i)];
    if (l.trail == 0) continue;
    auto& t = trails_[static_cast<std::size_t>(i)];
    const Vec p = anchor(s, i);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
    t.push_back(p);
    while (t.size() > l.trail) t.pop_front();
  }
}

void ScenePicture::draw(DrawList& out, const scene::Scene& s) const {
  const auto& params = s.params();
  auto get = [&](int k, double fallback) { return k >= 0 ? params.get(k) : fallback; };
  for (int i = 1; i < s.entity_count(); ++i) {
    const Look& l = looks_[static_cast<std::size_t>(i)];
    if (get(l.visible, 1) < 0.5) continue;
    Style style;
    style.color = Rgba{static_cast<float>(get(l.color, 1)), static_cast<float>(get(l.color + 1, 1)),
                       static_cast<float>(get(l.color + 2, 1)), static_cast<float>(get(l.alpha, 1))};
    style.line_width = static_cast<float>(get(l.line_width, 1));
    style.point_size = std::max(6.0f, 4 * style.line_width);
    const auto& e = s.entity(i);
    style.frame_size = e.size * e.placement.scale;
    if (names) {
      const Vec a = anchor(s, i);
      out.labels.push_back({.at = {a[0], a[1], a[2]}, .text = e.name, .color = style.color, .pixels = name_pixels});
    }
    switch (e.kind) {
      case scene::EntityKind::element:
        if (const runtime::Value* x = s.shape(i)) {
          // a versor element X is the frame V X its entity's versor V places (the Scene holds V X Ṽ, so
          // V X = (V X Ṽ) V), with axes of the entity's size; any other element is drawn by its type
          if (const auto m = as_motor(*x)) {
            const cga::Mot v(cga::Gen::trs(e.placement.position) * e.placement.rotation);
            render::draw(out, cga::Mot(*m * v), l.size * e.placement.scale, style);
          } else {
            render::draw(out, *x, style);
          }
        }
        break;
      case scene::EntityKind::frame:
        render::draw(out, cga::Mot(cga::Gen::trs(e.placement.position) * e.placement.rotation),
                     e.size * e.placement.scale, style);
        break;
      case scene::EntityKind::chain: {
        const auto j = s.joints(i);
        polyline(out, std::vector<Vec>(j.begin(), j.end()), style);
        for (const Vec& p : j) out.point({p[0], p[1], p[2]}, style.color, style.point_size);
        break;
      }
      case scene::EntityKind::mesh: {
        const auto v = s.vertices(i);
        const int rows = l.rows, columns = l.columns;
        if (static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns) != v.size()) break;
        auto at = [&](int r, int c) { return v[static_cast<std::size_t>(r * columns + c)]; };
        for (int r = 0; r < rows; ++r)
          for (int c = 0; c < columns; ++c) {
            if (c + 1 < columns) segment(out, at(r, c), at(r, c + 1), style);
            if (r + 1 < rows) segment(out, at(r, c), at(r + 1, c), style);
          }
        break;
      }
      case scene::EntityKind::fluid:
      case scene::EntityKind::hyper_fluid:
        draw_field(out, s, i, style);
        break;
      default:  // a sound field has no picture of its own
        break;
    }
    const auto& t = trails_[static_cast<std::size_t>(i)];
    for (std::size_t k = 1; k < t.size(); ++k) {  // older parts fainter
      Rgba c = style.color;
      c.a *= static_cast<float>(k) / static_cast<float>(t.size());
      out.line({t[k - 1][0], t[k - 1][1], t[k - 1][2]}, {t[k][0], t[k][1], t[k][2]}, c, style.line_width);
    }
  }
}

Camera ScenePicture::camera(const scene::Scene& s) const {
  if (ride_ < 0) return fixed_;
  Camera c = fixed_;
  const auto& p = s.entity(ride_).placement;
  c.frame = sim::Frame<double>(p.position, p.rotation);
  return c;
}

}  // namespace versor::render
