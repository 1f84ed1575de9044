// `versor check [PATCH]`: validate a patch whole and print a summary (entities, voices, mappings, output);
// `versor render [PATCH] --seconds S --out DIR`: the piece offline — DIR/audio.wav, DIR/frames/NNNNNN.png
// and DIR/video.mp4 (when ffmpeg is installed) from the same Scene steps (render_command.cpp,
// docs/show.md); `--audio-only` only the sound (to DIR/audio.wav, or to --out FILE.wav / FILE.flac),
// `--no-video` no MP4; with --score F the score's OSC messages applied at their samples (docs/osc.md,
// Scores), every one checked before the first block. Without PATCH: the default piece (default_piece.hpp).
// A progress bar with the time left on a terminal. Exit codes: 0 ok, 1 the patch, the options or the
// output were refused (each problem on `err`, file:line:column first), 130 stopped by SIGINT/SIGTERM (the
// files written so far are valid).
//
//     int code = versor::app::run_check({.patch = "patches/orbit.toml"}, std::cout, std::cerr);
#pragma once

#include <ostream>
#include <string>

namespace versor::app {

struct CheckOptions {
  std::string patch;  // empty: the default piece
};
[[nodiscard]] int run_check(const CheckOptions& options, std::ostream& out, std::ostream& err);

struct RenderOptions {
  std::string patch;  // empty: the default piece
  double seconds = 10;
  std::string out = "out";
  bool audio_only = false;
  bool no_video = false;    // frames and sound, no MP4
  bool quiet = false;       // no progress bar even on a terminal
  std::string score;        // a text or NRT score (docs/osc.md, Scores): its messages at their samples
  double fps = 0;           // frames per second (0: the patch's [render] fps); the Scene steps at it
  std::string size;         // "WxH" (empty: the patch's [render] size)
  std::string spatialiser;  // stereo, vbap, ambisonics or binaural (empty: the patch's)
};
[[nodiscard]] int run_render(const RenderOptions& options, std::ostream& out, std::ostream& err);

}  // namespace versor::app
