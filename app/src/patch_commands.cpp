// `versor check` (patch_commands.hpp); `versor render` is in render_command.cpp.
#include "patch_commands.hpp"

#include <exception>
#include <map>
#include <versor/audio/engine.hpp>
#include <versor/scene/patch.hpp>
#include <versor/scene/scene.hpp>
#include <versor/scene/sound.hpp>

#include "default_piece.hpp"

namespace versor::app {
namespace {

namespace scene = ::versor::scene;

// The patch loaded (the default piece when the name is empty) and its Scene built, or every problem on err.
std::unique_ptr<scene::Scene> load(const std::string& file, std::ostream& err, scene::Patch& patch) {
  auto loaded = load_piece(file);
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

}  // namespace

int run_check(const CheckOptions& options, std::ostream& out, std::ostream& err) {
  scene::Patch patch;
  const auto s = load(options.patch, err, patch);
  if (!s) return 1;
  std::unique_ptr<audio::Engine> engine;
  try {
    engine = scene::make_engine(patch);
  } catch (const std::exception& e) {
    err << (options.patch.empty() ? std::string(default_piece_name) : options.patch) << ": error: output: " << e.what()
        << "\n";
    return 1;
  }
  out << (options.patch.empty() ? std::string(default_piece_name) : options.patch) << ": ok — "
      << (patch.name.empty() ? std::string("(unnamed)") : patch.name) << "\n";
  std::map<std::string, std::vector<std::string>> kinds;
  for (int i = 1; i < s->entity_count(); ++i)
    kinds[std::string(scene::name(s->entity(i).kind))].push_back(s->entity(i).name);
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
  out << "\n  output    " << scene::name(o.spatialiser);
  if (o.spatialiser == scene::SpatialiserName::ambisonics || o.spatialiser == scene::SpatialiserName::binaural)
    out << " order " << o.order;
  if (!o.layout.empty()) out << " on " << o.layout;
  out << ", " << engine->output_channels() << " channels, " << o.sample_rate << " Hz, blocks of " << o.block_size
      << "\n  frames    " << s->fps() << " per second\n";
  return 0;
}

}  // namespace versor::app
