// The default piece's text and its per-process copy (default_piece.hpp).
#include "default_piece.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace versor::app {

namespace {
// The folder of this process's copy, removed at exit (a fixed /tmp name would collide between processes).
std::filesystem::path& copy_folder() {
  static std::filesystem::path folder;
  return folder;
}
extern "C" void remove_copy() {
  std::error_code ec;
  if (!copy_folder().empty()) std::filesystem::remove_all(copy_folder(), ec);
}
}  // namespace

scene::LoadedPatch load_piece(const std::string& file) {
  if (!file.empty()) return scene::load_patch(file);
  return scene::parse_patch(default_piece(), default_piece_name, std::filesystem::current_path());
}

std::string default_piece_file() {
  static const std::string file = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::filesystem::path folder = (tmp && *tmp) ? tmp : "/tmp";
    folder /= "versor-" + std::to_string(getpid());
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    const auto path = folder / "default.toml";
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    const auto text = default_piece();
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write the default piece to " + path.string());
    copy_folder() = folder;
    std::atexit(remove_copy);
    return path.string();
  }();
  return file;
}

}  // namespace versor::app
