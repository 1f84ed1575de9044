// Descriptor 2 into a temporary file and back (quiet_stderr.hpp).
#include "quiet_stderr.hpp"

#include <unistd.h>

#include <cstdio>

namespace versor::app {

QuietStderr::QuietStderr(bool on) {
  if (!on) return;
  std::fflush(stderr);
  std::FILE* f = std::tmpfile();  // no name: nothing to collide with or leave behind
  if (!f) return;
  saved_ = dup(STDERR_FILENO);
  if (saved_ < 0 || dup2(fileno(f), STDERR_FILENO) < 0) {
    if (saved_ >= 0) close(saved_);
    saved_ = -1;
    std::fclose(f);
    return;
  }
  file_ = f;
}

QuietStderr::~QuietStderr() { restore(); }

long QuietStderr::restore() {
  if (saved_ < 0) return lines_;
  std::fflush(stderr);
  dup2(saved_, STDERR_FILENO);
  close(saved_);
  saved_ = -1;
  auto* f = static_cast<std::FILE*>(file_);
  std::rewind(f);
  for (int c = 0; (c = std::fgetc(f)) != EOF;) lines_ += c == '\n';
  std::fclose(f);
  file_ = nullptr;
  return lines_;
}

}  // namespace versor::app
