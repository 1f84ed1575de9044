// Stills (still.hpp).
#include "versor/render/still.hpp"

#include <unistd.h>

#include <cmath>
#include <sstream>

#include "versor/render/offscreen.hpp"
#include "versor/render/png.hpp"
#include "versor/render/scene_picture.hpp"

namespace versor::render {

std::string check_still(const StillOptions& o) {
  std::ostringstream why;
  if ((o.width != 0 || o.height != 0) &&
      (o.width < min_side || o.width > max_side || o.height < min_side || o.height > max_side)) {
    why << "the size " << o.width << "x" << o.height << " is out of range: each side in [" << min_side << ", "
        << max_side << "]";
    return why.str();
  }
  if (!(o.time >= 0) || o.time > 86400) {
    why << "the time must be in [0, 86400] s, got " << o.time;
    return why.str();
  }
  if (o.out.empty()) return "no output file";
  if (o.out.extension() != ".png") return "the output " + o.out.string() + " is not a .png file";
  std::error_code ec;
  if (std::filesystem::is_directory(o.out, ec)) return "the output " + o.out.string() + " is a folder";
  const std::filesystem::path folder = o.out.has_parent_path() ? o.out.parent_path() : ".";
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder, ec))
    return "the folder " + folder.string() + " does not exist and cannot be made" +
           (ec ? ": " + ec.message() : std::string());
  if (access(folder.c_str(), W_OK) != 0) return "the folder " + folder.string() + " cannot be written";
  return {};
}

StillResult render_still(const scene::Patch& patch, const StillOptions& options) {
  StillOptions o = options;
  if (o.width == 0 && o.height == 0) {
    o.width = patch.render.size[0];
    o.height = patch.render.size[1];
  }
  if (std::string bad = check_still(o); !bad.empty()) throw RenderError(bad.insert(0, "render: "));
  auto built = scene::Scene::build(patch);
  if (!built) {
    std::string all = "render: the patch's Scene was not built:";
    for (const auto& d : built.errors) all.append("\n").append(d.to_string());
    throw RenderError(all);
  }
  scene::Scene& s = *built.scene;
  StillResult result;
  result.frame = std::llround(o.time * s.fps());
  ScenePicture picture(s);
  picture.names = o.names;
  for (std::int64_t k = 0; k < result.frame; ++k) {
    s.step();
    picture.record(s);
  }
  DrawList list;
  picture.draw(list, s);
  Offscreen screen(o.width, o.height, o.samples);
  const Image image = screen.render(list, picture.camera(s), picture.background());
  write_png(o.out, image);
  result.width = o.width;
  result.height = o.height;
  result.skipped = list.skipped;
  result.reports = s.take_reports();
  result.renderer = screen.description();
  return result;
}

}  // namespace versor::render
