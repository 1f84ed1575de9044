// `versor render` (patch_commands.hpp): the options checked, the piece loaded, the output folder made and
// tried, then the sound and — unless --audio-only — the frames from the same Scene steps, and the video.
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <versor/scene/offline.hpp>
#include <versor/scene/patch.hpp>
#include <versor/scene/scene.hpp>
#include <versor/scene/sound.hpp>

#include "default_piece.hpp"
#include "patch_commands.hpp"
#include "render_progress.hpp"
#include "size_option.hpp"
#include "spatialiser_option.hpp"
#ifdef VERSOR_HAVE_OSC
#include <versor/osc/score.hpp>
#endif
#ifdef VERSOR_HAVE_RENDER
#include <versor/render/offscreen.hpp>

#include "render_frames.hpp"
#include "render_video.hpp"
#endif

namespace versor::app {
namespace {

namespace scene = ::versor::scene;
namespace fs = std::filesystem;

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested.store(true); }

// SIGINT and SIGTERM ask the render to stop at the next block while this lives.
struct StopOnSignal {
  StopOnSignal() {
    stop_requested = false;
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
  }
  ~StopOnSignal() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
};

// The folder made (with its parents) and tried with a file of this process's own: "" or why not.
std::string writable_folder(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder))
    return "cannot make the output folder " + folder.string() + (ec ? ": " + ec.message() : std::string());
  if (access(folder.c_str(), W_OK) != 0) return "the output folder " + folder.string() + " cannot be written";
  return {};
}

}  // namespace

int run_render(const RenderOptions& o, std::ostream& out, std::ostream& err) {
  // --- the options, before anything is loaded --------------------------------------------------------
  if (!(o.seconds > 0) || o.seconds > 24 * 3600) {
    err << "versor render: --seconds must be in (0, 86400], got " << o.seconds << "\n";
    return 1;
  }
  if (o.fps != 0 && (!(o.fps >= 1) || o.fps > 1000)) {
    err << "versor render: --fps must be in [1, 1000], got " << o.fps << "\n";
    return 1;
  }
  int width = 0, height = 0;
  if (!o.size.empty() && !parse_size(o.size, width, height)) {
    err << "versor render: --size must be WxH (e.g. 1280x720), got '" << o.size << "'\n";
    return 1;
  }
  std::optional<SpatialiserChoice> spatial;
  if (!o.spatialiser.empty() && !(spatial = parse_spatialiser(o.spatialiser))) {
    err << "versor render: --spatialiser must be " << spatialiser_words() << ", got '" << o.spatialiser << "'\n";
    return 1;
  }
  if (spatial)
    if (const std::string why = resolve_spatialiser(*spatial, o.patch); !why.empty()) {
      err << "versor render: --spatialiser " << o.spatialiser << ": " << why << "\n";
      return 1;
    }
  const bool frames = !o.audio_only;
#ifndef VERSOR_HAVE_RENDER
  if (frames) {
    err << "versor render: frames need the picture (render/), which this build leaves out: use --audio-only\n";
    return 1;
  }
#endif

  // --- the piece ---------------------------------------------------------------------------------------
  const std::string piece = o.patch.empty() ? std::string(default_piece_name) : o.patch;
  auto loaded = load_piece(o.patch);
  if (!loaded) {
    for (const auto& d : loaded.errors) err << d.to_string() << "\n";
    return 1;
  }
  // the command line's --fps and --spatialiser over the patch's: here, and in a score's session alike
  const scene::PatchAdjust adjust = [fps = o.fps, spatial](scene::Patch& p) {
    if (fps != 0) p.render.fps = fps;
    if (spatial) (void)apply_spatialiser(*spatial, p);
  };
  scene::Patch patch = *loaded.patch;
  adjust(patch);
  if (spatial)
    if (const std::string why = apply_spatialiser(*spatial, patch); !why.empty()) {
      err << "versor render: --spatialiser " << o.spatialiser << ": " << why << "\n";
      return 1;
    }
  {
    auto built = scene::Scene::build(patch);  // an unknown entity or parameter in a mapping, ... (where and what)
    if (!built) {
      for (const auto& d : built.errors) err << d.to_string() << "\n";
      return 1;
    }
  }
#ifdef VERSOR_HAVE_OSC
  std::optional<osc::Score> score;  // read before any folder is made: a bad line is named by its line
  if (!o.score.empty()) {
    try {
      score = osc::load_score(o.score, patch.output.sample_rate);
    } catch (const std::exception& e) {
      err << "versor render: " << e.what() << "\n";
      return 1;
    }
  }
#endif
  if (width == 0) {
    width = patch.render.size[0];
    height = patch.render.size[1];
  }
#ifdef VERSOR_HAVE_RENDER
  if (frames && (width < render::min_side || width > render::max_side || height < render::min_side ||
                 height > render::max_side)) {
    err << "versor render: the size " << width << "x" << height << " is out of range: each side in ["
        << render::min_side << ", " << render::max_side << "]\n";
    return 1;
  }
#endif

  // --- the output ----------------------------------------------------------------------------------------
  fs::path folder = o.out, wav = fs::path(o.out) / "audio.wav";
  const std::string ext = fs::path(o.out).extension().string();
  if (ext == ".wav" || ext == ".flac") {
    if (frames) {
      err << "versor render: --out " << o.out << " is a sound file: frames and video need a folder (or use "
          << "--audio-only)\n";
      return 1;
    }
    wav = o.out;
    folder = wav.has_parent_path() ? wav.parent_path() : fs::path(".");
  }
  if (const std::string bad = writable_folder(folder); !bad.empty()) {
    err << "versor render: " << bad << "\n";
    return 1;
  }
#ifdef VERSOR_HAVE_RENDER
  const fs::path frame_folder = folder / "frames";
  if (frames) {
    if (const std::string bad = writable_folder(frame_folder); !bad.empty()) {
      err << "versor render: " << bad << "\n";
      return 1;
    }
    std::string why;
    if (!render::offscreen_available(&why)) {
      err << "versor render: no offscreen picture here (" << why << "): use --audio-only\n";
      return 1;
    }
    // what an earlier render left would pass for this one's
    clear_frames(frame_folder);
    std::error_code ec;
    fs::remove(folder / "video.mp4", ec);
  }
  std::unique_ptr<FrameWriter> frame_writer;
  const auto on_frame = [&](const scene::Scene& s, std::int64_t k) {
    if (!frame_writer) frame_writer = std::make_unique<FrameWriter>(s, width, height, frame_folder);
    frame_writer->frame(s, k);
  };
#endif

  // --- the render ------------------------------------------------------------------------------------------
  const std::int64_t frames_total = static_cast<std::int64_t>(std::ceil(o.seconds * patch.render.fps));
  Progress bar(err, !o.quiet && isatty(STDERR_FILENO), frames ? frames_total : 0);
  const StopOnSignal signals;
  std::int64_t samples = 0;
  bool stopped = false;
  std::string score_note;
  try {
    if (!o.score.empty()) {
#ifdef VERSOR_HAVE_OSC
      osc::ScoreRender sr;
      sr.patch = o.patch.empty() ? default_piece_file() : o.patch;
      sr.adjust = adjust;
      sr.seconds = o.seconds;
      sr.file = wav.string();
      sr.stop = &stop_requested;
      sr.progress = [&](double f) { bar(f); };
#ifdef VERSOR_HAVE_RENDER
      if (frames) sr.on_frame = on_frame;
#endif
      const auto result = osc::render_score(sr, *score);
      bar.done();
      for (const auto& report : result.reports) err << "versor render: " << report << "\n";
      samples = result.frames;
      stopped = result.stopped;
      score_note = ", " + std::to_string(score->events.size()) + " score messages";
#else
      err << "versor render: --score needs the osc part (configured with VERSOR_WITHOUT=osc)\n";
      return 1;
#endif
    } else {
      scene::AudioRender r;
      r.seconds = o.seconds;
      r.file = wav;
      r.stop = &stop_requested;
      r.progress = [&](double f) { bar(f); };
#ifdef VERSOR_HAVE_RENDER
      if (frames) r.on_frame = on_frame;
#endif
      const auto result = scene::render_audio(patch, r);
      bar.done();
      for (const auto& report : result.reports) err << "versor render: " << report << "\n";
      samples = result.frames;
      stopped = result.stopped;
    }
#ifdef VERSOR_HAVE_RENDER
    if (frame_writer) frame_writer->finish();
#endif
  }
#ifdef VERSOR_HAVE_OSC
  catch (const osc::ScoreError& e) {  // names the score's file and line itself
    bar.done();
    err << "versor render: " << e.what() << "\n";
    return 1;
  }
#endif
  catch (const std::exception& e) {
    bar.done();
    err << "versor render: " << piece << ": " << e.what() << "\n";
    return 1;
  }
  out << wav.string() << ": " << samples << " frames" << score_note << "\n";  // frames of sound: samples a channel

#ifdef VERSOR_HAVE_RENDER
  if (frames) {
    const std::int64_t n = frame_writer ? frame_writer->frames() : 0;
    out << frame_folder.string() << "/: " << n << " pictures, " << width << "x" << height << " at " << patch.render.fps
        << " fps\n";
    if (frame_writer && frame_writer->not_drawn() > 0)
      err << "versor render: " << frame_writer->not_drawn() << " degenerate elements not drawn, over all frames\n";
    if (!o.no_video && n > 0) {
      const bool ambisonics = patch.output.spatialiser == scene::SpatialiserName::ambisonics && !patch.output.decode;
      auto engine = scene::make_engine(patch);
      if (bar.shown()) err << "  encoding " << (folder / "video.mp4").string() << " (ffmpeg) ...\n" << std::flush;
      const std::string why = encode_video(
          {.folder = folder, .fps = patch.render.fps, .channels = engine->output_channels(), .ambisonics = ambisonics});
      if (why.empty())
        out << (folder / "video.mp4").string() << ": H.264 and AAC\n";
      else
        err << "versor render: no video: " << why << "\n";
    }
  }
#endif
  if (stopped) {
    err << "versor render: stopped; " << wav.string() << " holds the first " << samples << " frames of sound";
#ifdef VERSOR_HAVE_RENDER
    if (frames)
      err << ", " << frame_folder.string() << " the first " << (frame_writer ? frame_writer->frames() : 0)
          << " pictures";
#endif
    err << "\n";
    return 130;
  }
  return 0;
}

}  // namespace versor::app
