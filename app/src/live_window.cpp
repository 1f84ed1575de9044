// The window of `versor run` (live_window.hpp).
#include "live_window.hpp"

#include <algorithm>
#include <cstdio>

namespace versor::app {
namespace {

// The q-quantile of the values (nearest rank), 0 when there are none.
float quantile(std::vector<float> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

render::WindowOptions window_options(const LiveWindowOptions& o, const std::string& title) {
  render::WindowOptions w;
  w.width = o.width;
  w.height = o.height;
  w.title = title;
  w.vsync = o.vsync;
  w.monitor = o.monitor;
  return w;
}

}  // namespace

LiveWindow::LiveWindow(const LiveWindowOptions& o, const std::string& title) : window_(window_options(o, title)) {
  intervals_.reserve(1 << 16);
  work_.reserve(1 << 16);
}

void LiveWindow::follow(const scene::Scene& s) {
  if (scene_ == &s) return;
  const bool first = scene_ == nullptr;
  picture_ = std::make_unique<render::ScenePicture>(s);
  scene_ = &s;
  if (first) camera_ = picture_->camera(s);  // a reload keeps where the user has navigated to
}

void LiveWindow::stepped(const scene::Scene& s) {
  if (!working_) work_start_ = Clock::now(), working_ = true;
  follow(s);
  picture_->record(s);
}

bool LiveWindow::draw(const scene::Scene& s) {
  const auto start = working_ ? work_start_ : Clock::now();
  follow(s);
  list_.clear();
  picture_->draw(list_, s);
  const auto now = Clock::now();
  const double dt = last_ == Clock::time_point{} ? 1.0 / s.fps() : std::chrono::duration<double>(now - last_).count();
  window_.frame(list_, camera_, picture_->background(), std::min(dt, 0.1));
  const auto done = Clock::now();
  if (last_ != Clock::time_point{}) intervals_.push_back(std::chrono::duration<float, std::milli>(done - last_).count());
  work_.push_back(std::chrono::duration<float, std::milli>(done - start).count());
  last_ = done;
  working_ = false;
  return !window_.should_close();
}

std::string LiveWindow::summary() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "window: %zu frames drawn, frame interval median %.2f ms (p99 %.2f), frame work median %.2f ms (p99 "
                "%.2f)",
                work_.size(), static_cast<double>(quantile(intervals_, 0.5)),
                static_cast<double>(quantile(intervals_, 0.99)), static_cast<double>(quantile(work_, 0.5)),
                static_cast<double>(quantile(work_, 0.99)));
  return line;
}

}  // namespace versor::app
