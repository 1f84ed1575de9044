// A patch rendered offline: the Scene stepped on the audio engine's virtual clock (frame k covers the
// samples [⌊k·sr/fps⌋, ⌊(k+1)·sr/fps⌋)), each frame's snapshot stamped with the sample its frame ends
// at, the sound written to a file (WAV, or FLAC by extension). The same patch gives the same bytes on
// every run. A stop request (an atomic flag, e.g. set by SIGINT) ends the render at the next block and
// still leaves a valid file of what was rendered. `on_frame` sees the Scene after each step (what
// `versor render` draws its pictures from, so they are the steps the sound is made of).
//
//     versor::scene::AudioRender r;
//     r.seconds = 10, r.file = "out/audio.wav";
//     auto result = versor::scene::render_audio(patch, r);     // throws std::runtime_error
//     // result.frames == 480000 at 48 kHz
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "versor/scene/patch.hpp"
#include "versor/scene/scene.hpp"

namespace versor::scene {

struct AudioRender {
  double seconds = 10;
  std::filesystem::path file;                     // .wav or .flac
  std::function<void(double fraction)> progress;  // called every video frame, 0 … 1
  const std::atomic<bool>* stop = nullptr;        // set: stop at the next block
  // After each step and its snapshot: the Scene as frame k leaves it (the picture of that frame).
  std::function<void(const Scene& scene, std::int64_t frame)> on_frame;
};

struct AudioRendered {
  std::int64_t frames = 0;  // audio frames written
  bool stopped = false;     // ended early by the stop flag
  Health health;
  std::vector<std::string> reports;  // what the Scene reported once (a mapping's NaN, ...)
  std::uint64_t dropped_commands = 0;
};

// Builds the Scene and its engine from the patch and renders. Throws std::runtime_error for a patch the
// Scene refuses (its diagnostics in the message) or an output that cannot be made.
[[nodiscard]] AudioRendered render_audio(const Patch& patch, const AudioRender& options);

}  // namespace versor::scene
