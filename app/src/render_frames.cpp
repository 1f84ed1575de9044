// The frames of an offline render (render_frames.hpp).
#include "render_frames.hpp"

#include <cctype>
#include <cstdio>
#include <versor/render/offscreen.hpp>
#include <versor/render/png.hpp>
#include <versor/render/scene_picture.hpp>
#include <versor/scene/scene.hpp>

namespace versor::app {

struct FrameWriter::Impl {
  render::Offscreen screen;
  render::ScenePicture picture;
  render::DrawList list;
  render::Image image;
  render::PngWriter png{4, 1};  // one encoder: the machine's other core draws (llvmpipe)
  std::filesystem::path folder;
  Impl(const scene::Scene& s, int w, int h, std::filesystem::path f)
      : screen(w, h, 1), picture(s), folder(std::move(f)) {}
};

FrameWriter::FrameWriter(const scene::Scene& s, int width, int height, std::filesystem::path folder)
    : impl_(std::make_unique<Impl>(s, width, height, std::move(folder))) {}

FrameWriter::~FrameWriter() = default;

std::string FrameWriter::name(std::int64_t k) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%06lld.png", static_cast<long long>(k));
  return buffer;
}

void FrameWriter::frame(const scene::Scene& s, std::int64_t k) {
  Impl& m = *impl_;
  m.picture.record(s);
  m.list.clear();
  m.picture.draw(m.list, s);
  not_drawn_ += m.list.skipped.total();
  m.screen.render(m.list, m.picture.camera(s), m.picture.background(), m.image);
  m.png.push(m.folder / name(k), m.image);
  ++frames_;
}

void FrameWriter::finish() { impl_->png.finish(); }

void clear_frames(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string n = entry.path().filename().string();
    bool frame = n.size() == 10 && n.ends_with(".png");
    for (std::size_t i = 0; frame && i < 6; ++i) frame = std::isdigit(static_cast<unsigned char>(n[i])) != 0;
    if (frame && entry.is_regular_file(ec)) std::filesystem::remove(entry.path(), ec);
  }
}

}  // namespace versor::app
