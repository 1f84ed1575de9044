// The video of an offline render, by the ffmpeg program (render_video.hpp).
#include "render_video.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <initializer_list>
#include <sstream>
#include <string_view>
#include <vector>

extern char** environ;

namespace versor::app {

bool have_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::string_view rest = path ? path : "/usr/bin:/bin";
  while (!rest.empty()) {
    const auto colon = rest.find(':');
    const std::string folder(rest.substr(0, colon));
    if (!folder.empty() && access((folder + "/ffmpeg").c_str(), X_OK) == 0) return true;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return false;
}

std::string encode_video(const VideoJob& job) {
  if (!have_ffmpeg()) return "ffmpeg is not installed (the frames and the sound are there)";
  const auto final_file = job.folder / "video.mp4";
  const auto part = job.folder / ".video.mp4.part";
  std::ostringstream rate;
  rate.precision(17);
  rate << job.fps;
  std::vector<std::string> args;
  const auto add = [&](std::initializer_list<std::string> more) { args.insert(args.end(), more); };
  add({"ffmpeg", "-nostdin", "-v", "error", "-y", "-threads", "1", "-filter_threads", "1"});
  add({"-framerate", rate.str(), "-start_number", "0", "-i", (job.folder / "frames" / "%06d.png").string()});
  add({"-i", (job.folder / "audio.wav").string(), "-map", "0:v:0", "-map", "1:a:0"});
  // 4:2:0 needs even sides: an odd one gets a black column or row
  add({"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "veryfast", "-crf", "20"});
  add({"-pix_fmt", "yuv420p", "-threads", "1", "-x264-params", "threads=1:lookahead-threads=1:sliced-threads=0"});
  if (job.ambisonics && job.channels >= 2)
    add({"-af", "pan=stereo|c0=0.5*c0+0.5*c1|c1=0.5*c0-0.5*c1"});
  else if (job.channels > 2)
    add({"-af", "pan=stereo|c0=c0|c1=c1"});
  add({"-c:a", "aac", "-b:a", "192k"});
  // no time stamps, no encoder names, no metadata: the same inputs give the same bytes
  add({"-fflags", "+bitexact", "-flags:v", "+bitexact", "-flags:a", "+bitexact", "-map_metadata", "-1"});
  add({"-map_chapters", "-1", "-f", "mp4", part.string()});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return "ffmpeg could not be started";
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return "ffmpeg could not be waited for";
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(part, ec);
    return WIFEXITED(status) ? "ffmpeg failed (exit " + std::to_string(WEXITSTATUS(status)) + ")"
                             : "ffmpeg was stopped by a signal";
  }
  std::filesystem::rename(part, final_file, ec);
  if (ec) return "cannot rename " + part.string() + " to " + final_file.string() + ": " + ec.message();
  return {};
}

}  // namespace versor::app
