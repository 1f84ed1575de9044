// `versor render` of the default piece timed as a process (wall clock, medians of repetitions): what a
// user waits for. 10 s of the piece: sound only; sound and 1280×720 frames at 30 fps; and with the
// video (ffmpeg's H.264 + AAC, single-threaded). The budgets (docs/show.md, Speed): ≤ 2 s sound only, ≤ 60 s with frames.
//   show_bench --summary
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "summary.hpp"

extern char** environ;

namespace {

// Runs versor render with these arguments into a folder of this process's own; false when it fails.
bool render(std::vector<std::string> args) {
  const auto out = std::filesystem::temp_directory_path() / ("versor_show_bench_" + std::to_string(getpid()));
  args.insert(args.begin(), {VERSOR_EXECUTABLE, "render", "--quiet", "--seconds", "10", "--out", out.string()});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const bool spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0;
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  const bool ok = spawned && waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::error_code ec;
  std::filesystem::remove_all(out, ec);
  return ok;
}

void run(benchmark::State& state, const std::vector<std::string>& args) {
  for (auto _ : state)
    if (!render(args)) state.SkipWithError("versor render failed");
}

void BM_RenderAudioOnly(benchmark::State& state) { run(state, {"--audio-only"}); }
void BM_RenderFrames(benchmark::State& state) { run(state, {"--size", "1280x720", "--fps", "30", "--no-video"}); }
void BM_RenderFramesVideo(benchmark::State& state) { run(state, {"--size", "1280x720", "--fps", "30"}); }

BENCHMARK(BM_RenderAudioOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(5);
BENCHMARK(BM_RenderFrames)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1)->Repetitions(3);
BENCHMARK(BM_RenderFramesVideo)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1)->Repetitions(3);

void print_summary(const versor::bench::Medians& m) {
  const auto line = [&](const char* what, const char* name, double budget_s) {
    const double s = m.wall(name) / 1e9;
    std::printf("  %-46s %8.2f s   (budget %.0f s: %s)\n", what, s, budget_s, s <= budget_s ? "met" : "MISSED");
  };
  std::printf("versor render, the default piece, 10 s (medians, wall clock; a shared machine: noisy)\n");
  line("sound only", "BM_RenderAudioOnly", 2);
  line("sound + 1280x720 frames at 30 fps", "BM_RenderFrames", 60);
  line("sound + frames + video.mp4", "BM_RenderFramesVideo", 60);
}

}  // namespace

int main(int argc, char** argv) { return versor::bench::run(argc, argv, print_summary); }
