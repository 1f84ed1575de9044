// The render's progress line (render_progress.hpp).
#include "render_progress.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace versor::app {

Progress::Progress(std::ostream& err, bool shown, std::int64_t frames)
    : err_(err), shown_(shown), frames_(frames), start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::operator()(double fraction) {
  if (!shown_) return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const auto now = std::chrono::steady_clock::now();
  const int percent = static_cast<int>(fraction * 100);
  // redrawn at each new percent, or every half second (the estimate moves)
  if (percent == last_percent_ && now - last_ < std::chrono::milliseconds(500)) return;
  last_percent_ = percent;
  last_ = now;
  const int filled = percent / 5;
  std::string line = "\r  [" + std::string(static_cast<std::size_t>(filled), '#') +
                     std::string(static_cast<std::size_t>(20 - filled), ' ') + "] ";
  line += (percent < 10 ? "  " : percent < 100 ? " " : "") + std::to_string(percent) + "%";
  if (frames_ > 0) {
    const auto k = std::min<std::int64_t>(frames_, std::llround(fraction * static_cast<double>(frames_)));
    line += "  frame " + std::to_string(k) + "/" + std::to_string(frames_);
  }
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (fraction > 0.01 && elapsed > 0.5) {
    const long left = std::lround(elapsed * (1 - fraction) / fraction);
    line += left >= 60 ? "  about " + std::to_string(left / 60) + " min " + std::to_string(left % 60) + " s left"
                       : "  about " + std::to_string(left) + " s left";
  }
  line += "   ";  // covers the end of a longer line before it
  err_ << line << std::flush;
  drawn_ = true;
}

void Progress::done() {
  if (shown_ && drawn_) err_ << "\n" << std::flush;
  drawn_ = false;
}

}  // namespace versor::app
