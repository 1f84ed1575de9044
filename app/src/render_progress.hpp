// The progress of an offline render on a terminal: one line redrawn in place, a bar, the percentage, the
// frame, and an estimate of the time left, t_left = t_elapsed · (1 − f) / f (f the fraction done). It is
// only shown, never written to a file, so the wall clock never reaches the render's bytes.
//
//     versor::app::Progress bar(std::cerr, isatty(STDERR_FILENO), 300);
//     bar(0.5);      // "  [##########          ]  50%  frame 150/300  about 12 s left"
//     bar.done();    // ends the line
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>

namespace versor::app {

class Progress {
 public:
  // frames: how many video frames the render has (0: none shown).
  Progress(std::ostream& err, bool shown, std::int64_t frames);
  void operator()(double fraction);
  void done();
  [[nodiscard]] bool shown() const noexcept { return shown_; }

 private:
  std::ostream& err_;
  bool shown_;
  std::int64_t frames_;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
};

}  // namespace versor::app
