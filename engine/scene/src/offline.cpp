// Offline rendering of a patch's sound (offline.hpp).
#include "versor/scene/offline.hpp"

#include <cmath>
#include <stdexcept>
#include <versor/audio/offline.hpp>
#include <versor/audio/sound_file.hpp>

#include "versor/scene/sound.hpp"

namespace versor::scene {

AudioRendered render_audio(const Patch& patch, const AudioRender& options) {
  auto built = Scene::build(patch);
  if (!built) {
    std::string message = "the patch has errors:";
    for (const auto& d : built.errors) message.append("\n").append(d.to_string());
    throw std::runtime_error(message);
  }
  Scene& scene = *built.scene;
  auto engine = make_engine(patch);
  SceneSound sound(*engine);
  audio::OfflineRenderer renderer(*engine, scene.fps());
  const std::int64_t total = static_cast<std::int64_t>(std::llround(options.seconds * engine->config().sample_rate));
  const std::int64_t frames_total = static_cast<std::int64_t>(std::ceil(options.seconds * scene.fps()));
  AudioRendered out;
  sound.start(scene, 0);
  audio::SoundFileWriter writer(options.file.string(), engine->output_channels(),
                                static_cast<int>(engine->config().sample_rate), engine->config().block_size);
  const int block = engine->config().block_size;
  std::int64_t done = 0;
  // rendered block by block, so a stop request ends it between blocks with a valid file
  while (done < total) {
    if (options.stop && options.stop->load(std::memory_order_relaxed)) {
      out.stopped = true;
      break;
    }
    const std::int64_t n = std::min<std::int64_t>(block, total - done);
    renderer.render(
        n,
        [&](std::int64_t frame, std::int64_t end) {
          scene.step();
          sound.publish(scene, end);
          if (options.on_frame) options.on_frame(scene, frame);
          if (options.progress && frames_total > 0)
            options.progress(std::min(1.0, static_cast<double>(frame + 1) / static_cast<double>(frames_total)));
        },
        [&](const float* const* data, int count) { writer.write(data, count); });
    done += n;
  }
  writer.close();
  out.frames = done;
  out.health = scene.health();
  out.reports = scene.take_reports();
  out.dropped_commands = sound.dropped();
  return out;
}

}  // namespace versor::scene
