// Hot reload: a patch's files watched, a changed patch loaded, validated and built into a new Scene on a
// thread of its own (never the render or audio thread), then swapped in at a frame boundary by the
// caller: entities that keep their names keep their state (Scene::adopt), voices that keep their names
// and sound glide to their new parameters, the others are crossfaded (SceneSound::switch_to). A patch
// with an error leaves the old one playing; the error is reported once.
//
//     versor::scene::PatchSource source("patches/orbit.toml");       // watches every file it includes
//     auto first = source.load();                                      // Result of the first load
//     // every frame, on the render thread:
//     if (auto next = source.take()) versor::scene::swap_in(scene, std::move(next), sound, t);
//     for (auto& e : source.take_errors()) log(e);
//     source.request();                                                // reload now (e.g. from OSC)
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "versor/scene/scene.hpp"
#include "versor/scene/sound.hpp"

namespace versor::scene {

// A new scene, or why there is none (every diagnostic, "file:line:column: error: ...").
struct SceneLoad {
  std::unique_ptr<Scene> scene;
  std::vector<std::string> errors;
  [[nodiscard]] explicit operator bool() const noexcept { return scene != nullptr; }
};
// A change made to every patch loaded before it is built (a command line's override of the patch's
// [output], as `versor run --spatialiser`): applied to the first load and to every reload alike.
using PatchAdjust = std::function<void(Patch&)>;
// Loads, validates, adjusts (when given) and builds (on the calling thread).
[[nodiscard]] SceneLoad load_scene(const std::filesystem::path& file, const PatchAdjust& adjust = {});

class PatchSource {
 public:
  explicit PatchSource(std::filesystem::path file, std::chrono::milliseconds poll = std::chrono::milliseconds(250),
                       PatchAdjust adjust = {});
  ~PatchSource();
  PatchSource(const PatchSource&) = delete;
  PatchSource& operator=(const PatchSource&) = delete;

  // The first load, on the calling thread; it also starts the watcher (on success or not: a patch fixed
  // on disk is then picked up).
  [[nodiscard]] SceneLoad load();
  // Asks the watcher to reload now, whether or not a file changed.
  void request();
  // The newest scene built since the last take (nullptr when none): never blocks.
  [[nodiscard]] std::unique_ptr<Scene> take();
  // The errors of reloads that failed since the last call.
  [[nodiscard]] std::vector<std::string> take_errors();
  // Reloads tried (succeeded or not), for tests and /status.
  [[nodiscard]] std::uint64_t attempts() const noexcept { return attempts_.load(); }

 private:
  struct Stamp {
    std::filesystem::file_time_type time{};
    std::uintmax_t size = 0;
    std::size_t hash = 0;
  };
  void watch();
  bool changed();
  void reload();

  std::filesystem::path file_;
  std::chrono::milliseconds poll_;
  PatchAdjust adjust_;
  std::vector<std::pair<std::filesystem::path, Stamp>> stamps_;  // the watcher's own
  std::mutex mutex_;                                             // guards ready_, errors_, wake_
  std::condition_variable wake_cv_;
  std::unique_ptr<Scene> ready_;
  std::vector<std::string> errors_;
  bool wake_ = false, stop_ = false;
  std::atomic<std::uint64_t> attempts_{0};
  std::thread thread_;
};

// Swaps `next` in for `current` at sample time t: next adopts current's state, the sound switches over.
void swap_in(std::unique_ptr<Scene>& current, std::unique_ptr<Scene> next, SceneSound& sound, std::int64_t t);

}  // namespace versor::scene
