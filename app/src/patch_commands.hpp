// `versor check PATCH`: validate a patch whole and print a summary (entities, voices, mappings,
// output); `versor render PATCH --seconds S --out DIR --audio-only`: its sound offline, to DIR/audio.wav
// (or to --out FILE.wav / FILE.flac), with a progress bar on a terminal; with --score F the score's OSC
// messages applied at their samples (docs/osc.md, Scores), every one checked before the first block. Exit codes: 0 ok,
// 1 the patch or the output was refused (each problem on `err`, file:line:column first), 130 stopped by SIGINT/SIGTERM
// (the file written so far is valid).
//
//     int code = versor::app::run_check({.patch = "patches/orbit.toml"}, std::cout, std::cerr);
#pragma once

#include <ostream>
#include <string>

namespace versor::app {

struct CheckOptions {
  std::string patch;
};
[[nodiscard]] int run_check(const CheckOptions& options, std::ostream& out, std::ostream& err);

struct RenderOptions {
  std::string patch;
  double seconds = 10;
  std::string out = "out";
  bool audio_only = false;
  bool quiet = false;  // no progress bar even on a terminal
  std::string score;   // a text or NRT score (docs/osc.md, Scores): its messages at their samples
};
[[nodiscard]] int run_render(const RenderOptions& options, std::ostream& out, std::ostream& err);

}  // namespace versor::app
