// `versor check` and `versor render` (patch_commands.hpp).
#include "patch_commands.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <versor/audio/engine.hpp>
#include <versor/scene/offline.hpp>
#include <versor/scene/patch.hpp>
#include <versor/scene/scene.hpp>
#include <versor/scene/sound.hpp>
#ifdef VERSOR_HAVE_OSC
#include <versor/osc/score.hpp>
#endif

namespace versor::app {
namespace {

namespace scene = ::versor::scene;

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested.store(true); }

// The patch loaded and its Scene built, or every problem on err.
std::unique_ptr<scene::Scene> load(const std::string& file, std::ostream& err, scene::Patch& patch) {
  auto loaded = scene::load_patch(file);
  if (!loaded) {
    for (const auto& d : loaded.errors) err << d.to_string() << "\n";
    return nullptr;
  }
  patch = *loaded.patch;
  auto built = scene::Scene::build(patch);
  if (!built) {
    for (const auto& d : built.errors) err << d.to_string() << "\n";
    return nullptr;
  }
  return std::move(built.scene);
}

const char* kind_name(scene::EntityKind k) {
  constexpr const char* names[] = {"frame", "element", "chain", "fluid", "hyper_fluid", "mesh"};
  return names[static_cast<int>(k)];
}
const char* spatialiser_name(scene::SpatialiserName s) {
  constexpr const char* names[] = {"stereo", "vbap", "ambisonics", "binaural"};
  return names[static_cast<int>(s)];
}

}  // namespace

int run_check(const CheckOptions& options, std::ostream& out, std::ostream& err) {
  scene::Patch patch;
  const auto s = load(options.patch, err, patch);
  if (!s) return 1;
  std::unique_ptr<audio::Engine> engine;
  try {
    engine = scene::make_engine(patch);
  } catch (const std::exception& e) {
    err << options.patch << ": error: output: " << e.what() << "\n";
    return 1;
  }
  out << options.patch << ": ok — " << (patch.name.empty() ? std::string("(unnamed)") : patch.name) << "\n";
  std::map<std::string, std::vector<std::string>> kinds;
  for (int i = 1; i < s->entity_count(); ++i) kinds[kind_name(s->entity(i).kind)].push_back(s->entity(i).name);
  out << "  entities  " << s->entity_count() - 1;
  for (const auto& [k, names] : kinds) {
    out << "\n    " << k << ":";
    for (const auto& n : names) out << " " << n;
  }
  out << "\n  voices    " << patch.voices.size();
  for (const auto& v : patch.voices) out << "\n    " << v.name << " on " << v.entity;
  out << "\n  mappings  " << patch.mappings.size();
  for (const auto& m : patch.mappings) out << "\n    " << m.from.text << " -> " << m.to;
  const auto& o = patch.output;
  out << "\n  output    " << spatialiser_name(o.spatialiser);
  if (o.spatialiser == scene::SpatialiserName::ambisonics || o.spatialiser == scene::SpatialiserName::binaural)
    out << " order " << o.order;
  if (!o.layout.empty()) out << " on " << o.layout;
  out << ", " << engine->output_channels() << " channels, " << o.sample_rate << " Hz, blocks of " << o.block_size
      << "\n  frames    " << s->fps() << " per second\n";
  return 0;
}

int run_render(const RenderOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.audio_only) {
    err << "versor render: only --audio-only is available in this build (frames and video come with the picture)\n";
    return 1;
  }
  if (!(options.seconds > 0) || options.seconds > 24 * 3600) {
    err << "versor render: --seconds must be in (0, 86400], got " << options.seconds << "\n";
    return 1;
  }
  scene::Patch patch;
  if (!load(options.patch, err, patch)) return 1;
  std::filesystem::path file = options.out;
  const std::string ext = file.extension().string();
  if (ext != ".wav" && ext != ".flac") file /= "audio.wav";
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) {
    err << "versor render: cannot create the folder " << file.parent_path() << ": " << ec.message() << "\n";
    return 1;
  }
  const bool bar = !options.quiet && isatty(STDERR_FILENO);
  stop_requested = false;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  int last_percent = -1;
  scene::AudioRender r;
  r.seconds = options.seconds;
  r.file = file;
  r.stop = &stop_requested;
  if (bar)
    r.progress = [&](double f) {
      const int percent = static_cast<int>(f * 100);
      if (percent == last_percent) return;
      last_percent = percent;
      const int filled = percent / 5;
      err << "\r  [" << std::string(static_cast<std::size_t>(filled), '#')
          << std::string(static_cast<std::size_t>(20 - filled), ' ') << "] " << percent << "%" << std::flush;
    };
  if (!options.score.empty()) {
#ifdef VERSOR_HAVE_OSC
    try {
      const auto score = osc::load_score(options.score, patch.output.sample_rate);
      osc::ScoreRender sr;
      sr.patch = options.patch;
      sr.seconds = options.seconds;
      sr.file = file.string();
      sr.stop = &stop_requested;
      sr.progress = r.progress;
      const auto result = osc::render_score(sr, score);
      if (bar) err << "\n";
      for (const auto& report : result.reports) err << "versor render: " << report << "\n";
      out << file.string() << ": " << result.frames << " frames, " << score.events.size() << " score messages\n";
      std::signal(SIGINT, SIG_DFL);
      std::signal(SIGTERM, SIG_DFL);
      if (result.stopped) {
        err << "versor render: stopped; " << file.string() << " holds the first " << result.frames << " frames\n";
        return 130;
      }
      return 0;
    } catch (const std::exception& e) {
      if (bar) err << "\n";
      err << "versor render: " << e.what() << "\n";
      return 1;
    }
#else
    err << "versor render: --score needs the osc part (configured with VERSOR_WITHOUT=osc)\n";
    return 1;
#endif
  }
  try {
    const auto result = scene::render_audio(patch, r);
    if (bar) err << "\n";
    for (const auto& report : result.reports) err << "versor render: " << report << "\n";
    out << file.string() << ": " << result.frames << " frames\n";
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (result.stopped) {
      err << "versor render: stopped; " << file.string() << " holds the first " << result.frames << " frames\n";
      return 130;
    }
    return 0;
  } catch (const std::exception& e) {
    if (bar) err << "\n";
    err << "versor render: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace versor::app
