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

  // Notes where every trailing entity is now; call after each step.
  void record(const scene::Scene& s);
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
  };
  std::vector<Look> looks_;
  std::vector<std::deque<cga::Vec>> trails_;
  Camera fixed_;
  int ride_ = -1;  // the entity the camera rides, or −1
  Rgba background_{0, 0, 0, 1};
};

}  // namespace versor::render
