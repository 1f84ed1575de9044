// Hot reload (reload.hpp): the watcher thread, and the swap at a frame boundary.
#include "versor/scene/reload.hpp"

#include <fstream>
#include <functional>
#include <sstream>

namespace versor::scene {
namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

SceneLoad load_scene(const std::filesystem::path& file, const PatchAdjust& adjust) {
  SceneLoad out;
  LoadedPatch loaded = load_patch(file);
  if (!loaded) {
    for (const auto& d : loaded.errors) out.errors.push_back(d.to_string());
    return out;
  }
  if (adjust) adjust(*loaded.patch);
  Scene::Built built = Scene::build(*loaded.patch);
  if (!built) {
    for (const auto& d : built.errors) out.errors.push_back(d.to_string());
    return out;
  }
  out.scene = std::move(built.scene);
  return out;
}

PatchSource::PatchSource(std::filesystem::path file, std::chrono::milliseconds poll, PatchAdjust adjust)
    : file_(std::move(file)), poll_(poll), adjust_(std::move(adjust)) {}

PatchSource::~PatchSource() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

SceneLoad PatchSource::load() {
  SceneLoad first = load_scene(file_, adjust_);
  // the files to watch: those the patch read, or at least the patch itself
  std::vector<std::filesystem::path> files{file_};
  if (first.scene) files = first.scene->patch().files;
  stamps_.clear();
  for (const auto& f : files) stamps_.emplace_back(f, Stamp{});
  (void)changed();  // take the stamps of now
  if (!thread_.joinable()) thread_ = std::thread([this] { watch(); });
  return first;
}

void PatchSource::request() {
  {
    std::lock_guard lock(mutex_);
    wake_ = true;
  }
  wake_cv_.notify_all();
}

std::unique_ptr<Scene> PatchSource::take() {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return nullptr;  // the watcher is handing one over: next frame
  return std::move(ready_);
}

std::vector<std::string> PatchSource::take_errors() {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  out.swap(errors_);
  return out;
}

// True when a watched file's time, size or content differs from the stamp (and the stamps are renewed).
bool PatchSource::changed() {
  bool any = false;
  for (auto& [path, stamp] : stamps_) {
    std::error_code ec;
    const auto time = std::filesystem::last_write_time(path, ec);
    const auto size = ec ? 0 : std::filesystem::file_size(path, ec);
    if (!ec && time == stamp.time && size == stamp.size) continue;
    const std::size_t hash = ec ? 0 : std::hash<std::string>{}(read_all(path));
    if (hash != stamp.hash) any = true;
    stamp = {time, size, hash};
  }
  return any;
}

void PatchSource::reload() {
  ++attempts_;
  SceneLoad next = load_scene(file_, adjust_);
  std::lock_guard lock(mutex_);
  if (next.scene) {
    // watch what the new patch reads (an include may have come or gone)
    std::vector<std::pair<std::filesystem::path, Stamp>> stamps;
    for (const auto& f : next.scene->patch().files) {
      Stamp s;
      for (const auto& [p, old] : stamps_)
        if (p == f) s = old;
      stamps.emplace_back(f, s);
    }
    stamps_ = std::move(stamps);
    ready_ = std::move(next.scene);  // a newer one replaces one not yet taken
  } else {
    for (auto& e : next.errors) errors_.push_back(std::move(e));
  }
}

void PatchSource::watch() {
  for (;;) {
    bool requested = false;
    {
      std::unique_lock lock(mutex_);
      wake_cv_.wait_for(lock, poll_, [this] { return stop_ || wake_; });
      if (stop_) return;
      requested = wake_;
      wake_ = false;
    }
    if (changed() || requested) reload();
  }
}

void swap_in(std::unique_ptr<Scene>& current, std::unique_ptr<Scene> next, SceneSound& sound, std::int64_t t) {
  if (!next) return;
  if (current) {
    next->adopt(*current);
    sound.switch_to(*current, *next, t);
  } else {
    sound.start(*next, t);
  }
  current = std::move(next);
}

}  // namespace versor::scene
