// The Scene's picture: every entity of a Scene (engine/scene) turned into a draw list — an element by
// the element layer (draw.hpp), a frame as its axes, a chain as its links and joints, a mesh as the
// grid of its moved vertices — in the entity's colour, alpha, line width and visibility, which are the
// Scene's parameters (<entity>.color.r/g/b, .alpha, .line_width, .visible: mappable, settable live),
// and the trail an entity with `trail = s` leaves: its last s seconds of positions, fading out.
// The camera is the patch's [render.camera]: a position and target, or riding an entity's frame.
//
//     versor::render::ScenePicture picture(scene);
//     for (int k = 0; k < 60; ++k) { scene.step(); picture.record(scene); }   // trails need every frame
//     versor::render::DrawList list;
//     picture.names = true;                  // labels: each entity's name at its anchor
//     picture.draw(list, scene);
//     auto image = screen.render(list, picture.camera(scene), picture.background());
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "versor/render/camera.hpp"
#include "versor/render/draw.hpp"
#include "versor/scene/scene.hpp"

namespace versor::render {

class ScenePicture {
 public:
  explicit ScenePicture(const scene::Scene& s);

  bool names = false;  // label every drawn entity with its name at its anchor, in its colour
  float name_pixels = 16;
  // A field (fluid, hyper_fluid) is drawn as tracer points carried by its flow and arrows of its velocity:
  // at most `field_points` tracers on an even lattice of its box (they are seeded when record() first
  // sees the field, and one that leaves the box or stops being finite goes back to its seed), and
  // `field_arrows` arrows along each axis (0: none), each the flow's displacement in `arrow_seconds`.
  int field_points = 10000;
  int field_arrows = 6;
  double arrow_seconds = 1;

  // Notes where every trailing entity is now and carries the fields' tracers one step; call after each step.
  void record(const scene::Scene& s);
  // The tracers of field entity i (world positions), empty for other entities.
  [[nodiscard]] std::vector<cga::Vec> tracers(int i) const;
  // Appends the picture of the Scene as it is now to `out`.
  void draw(DrawList& out, const scene::Scene& s) const;
  // The camera of [render.camera] (riding its entity's frame when it names one), at this moment.
  [[nodiscard]] Camera camera(const scene::Scene& s) const;
  [[nodiscard]] Rgba background() const noexcept { return background_; }
  // Where entity i is drawn from: its element's centre (a round) or its position (a chain: its end).
  [[nodiscard]] static cga::Vec anchor(const scene::Scene& s, int i) noexcept;

 private:
  struct Look {
    int color = -1, alpha = -1, line_width = -1, visible = -1;  // parameter indices
    int rows = 0, columns = 0;                                  // a mesh's
    std::size_t trail = 0;                                      // positions kept (0: no trail)
    double size = 1;  // the patch's `size`: a versor element's axes (the Scene's size of an element is its round's)
  };
  // A field's tracers (structure of arrays, as sim::HyperFluid::warp takes them) and where they start.
  struct Tracers {
    std::vector<float> x, y, z, x0, y0, z0;
    std::array<float, 3> lo{}, hi{};  // the field's box
    std::int64_t frame = -1;          // the Scene's frame they were carried to
    int asked = 0;                    // field_points when they were seeded
  };
  void carry(const scene::Scene& s, int i, Tracers& t) const;
  void draw_field(DrawList& out, const scene::Scene& s, int i, const Style& style) const;
  std::vector<Look> looks_;
  std::vector<Tracers> fields_;  // by entity (empty for the others)
  std::vector<std::deque<cga::Vec>> trails_;
  Camera fixed_;
  int ride_ = -1;  // the entity the camera rides, or −1
  Rgba background_{0, 0, 0, 1};
};

}  // namespace versor::render
