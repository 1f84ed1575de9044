// The render side of the control surface: the Scene and its sound, stepped frame by frame; between
// steps the commands of the OSC thread are applied (a timed one in the frame its sample falls in), hot
// reloads and patch edits swapped in (each rebuilding the address space with a new version), and the
// state stream written for subscribers. Reloads, loads and entity edits are built off this thread and
// answered with /done when swapped in (or /fail with the patch's errors). /sync is answered once every
// command before it is applied: the render thread's at once, the engine's by the end of the block after
// it was sent.
//
// Frame k covers the samples [⌊k·sr/fps⌋, ⌊(k+1)·sr/fps⌋) as offline (audio/offline.hpp): frame(end)
// steps the Scene once and publishes its snapshot stamped `end`.
//
//     versor::osc::Session s({.patch = "patches/orbit.toml"}, queue, outbox, shared);   // throws on errors
//     dispatcher.set_space(s.space());
//     s.frame(s.frame_end(0));                      // render thread, once per frame
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <vector>
#include <versor/audio/engine.hpp>
#include <versor/scene/reload.hpp>
#include <versor/scene/sound.hpp>

#include "versor/osc/commands.hpp"
#include "versor/osc/devices.hpp"
#include "versor/osc/packet.hpp"
#include "versor/osc/space.hpp"

namespace versor::osc {

struct SessionOptions {
  std::filesystem::path patch;
  std::chrono::milliseconds poll{250};  // the patch's files are looked at this often (hot reload)
  bool watch = true;                    // false: reload only when asked (/patch/reload)
  int max_voices = 0;
  // Applied to the patch before every build: the first load, each reload and /patch/load (the host's
  // override of the patch's [output], e.g. `versor run --spatialiser`).
  scene::PatchAdjust adjust = {};
};

class Session {
 public:
  // Loads and builds the patch and its engine; throws std::runtime_error with every error.
  Session(SessionOptions options, RenderQueue& queue, Outbox& outbox, Shared& shared);
  ~Session();

  [[nodiscard]] audio::Engine& engine() noexcept { return *engine_; }
  [[nodiscard]] const scene::Scene& scene() const noexcept { return *scene_; }
  [[nodiscard]] scene::Scene& scene() noexcept { return *scene_; }
  [[nodiscard]] std::shared_ptr<const AddressSpace> space() const noexcept { return space_; }
  [[nodiscard]] std::int64_t frame_end(std::int64_t k) const noexcept;
  [[nodiscard]] std::int64_t frames() const noexcept { return frames_; }
  // The sample the next frame starts at.
  [[nodiscard]] std::int64_t next_start() const noexcept { return start_; }
  [[nodiscard]] bool busy() const noexcept;  // a reload or edit in flight
  // The device server's navigation (render thread; its on_heard may be set before the first frame).
  [[nodiscard]] Navigation& navigation() noexcept { return navigation_; }

  // Render thread: commands applied, jobs swapped in, one step, the snapshot stamped `end`, the stream.
  void frame(std::int64_t end);
  // Every voice released at sample t (before the server stops).
  void stop(std::int64_t t);

  // Called with each new address space (the dispatcher's set_space).
  std::function<void(std::shared_ptr<const AddressSpace>)> on_space;
  // Recording, by the host: "" when done, else why not.
  std::function<std::string(const std::string& path)> record_start;
  std::function<std::string()> record_stop;
  // Messages for the operator (reload errors nobody asked for, the Scene's reports).
  std::function<void(const std::string&)> log;
  // MIDI input, by the host (midi/ is not a part of osc/): each new Scene after a swap (bind), the Scene
  // before every step (apply), and /midi/learn <parameter> from a peer ("" when armed, else why not).
  std::function<void(const scene::Scene&)> on_scene;
  std::function<void(scene::Scene&)> before_step;
  std::function<std::string(const std::string& parameter, Peer peer)> midi_learn;

 private:
  struct Job {
    std::future<scene::SceneLoad> result;
    std::unique_ptr<scene::PatchSource> source;  // a /patch/load's new source (watching the new file)
    Command command;
  };
  void apply(Command& c);
  void start_job(Command c, std::function<scene::SceneLoad()> build, std::unique_ptr<scene::PatchSource> source);
  void swap(std::unique_ptr<scene::Scene> next);
  void rebuild_space();
  void done(const Command& c);
  void refuse(const Command& c, Reason r, const std::string& detail);
  void stream();
  void poll_jobs();

  SessionOptions options_;
  RenderQueue& queue_;
  Outbox& outbox_;
  Shared& shared_;
  std::unique_ptr<scene::PatchSource> source_;
  std::unique_ptr<scene::Scene> scene_;
  std::unique_ptr<audio::Engine> engine_;
  std::unique_ptr<scene::SceneSound> sound_;
  std::shared_ptr<const AddressSpace> space_;
  scene::OutputSpec engine_output_;  // what the engine was made from (a reload cannot change it)
  std::uint32_t version_ = 1;
  std::filesystem::path folder_;  // the first patch's folder: /patch/load stays inside it
  std::int64_t start_ = 0, frames_ = 0;
  std::vector<Command> held_;  // timed commands waiting for their frame
  std::vector<Command> reload_waiters_;
  std::deque<Command> edits_;  // edits waiting for the job in flight
  std::unique_ptr<Job> job_;
  struct Sync {
    std::int64_t horizon;
    Command command;
  };
  std::vector<Sync> syncs_;
  Navigation navigation_;
};

}  // namespace versor::osc
