// `versor devices` (devices.hpp). The sound libraries write their diagnostics to file descriptor 2 from
// C (ALSA's snd_lib_error, JACK's error and info callbacks, PortAudio's debug output), so the quiet way
// that catches them all is to point descriptor 2 at an unnamed temporary file while they look, then count
// its lines.
#include "devices.hpp"

#include <unistd.h>

#include <cstdio>
#include <exception>
#include <string>
#include <versor/audio/device.hpp>
#ifdef VERSOR_HAVE_MIDI
#include <versor/midi/input.hpp>
#endif

namespace versor::app {
namespace {

// Descriptor 2 into a temporary file for the life of this object; lines() counts what was caught.
class QuietStderr {
 public:
  explicit QuietStderr(bool on) {
    if (!on) return;
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_ = file_ ? dup(STDERR_FILENO) : -1;
    if (saved_ >= 0 && dup2(fileno(file_), STDERR_FILENO) < 0) {
      close(saved_);
      saved_ = -1;
    }
  }
  ~QuietStderr() { restore(); }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

  // Puts descriptor 2 back and returns how many lines were written to it meanwhile.
  long restore() {
    if (saved_ < 0) return lines_;
    std::fflush(stderr);
    dup2(saved_, STDERR_FILENO);
    close(saved_);
    saved_ = -1;
    std::rewind(file_);
    for (int c = 0; (c = std::fgetc(file_)) != EOF;) lines_ += c == '\n';
    std::fclose(file_);
    file_ = nullptr;
    return lines_;
  }

 private:
  std::FILE* file_ = nullptr;
  int saved_ = -1;
  long lines_ = 0;
};

}  // namespace

int run_devices(std::ostream& out, std::ostream& err, bool verbose) {
  std::vector<audio::DeviceInfo> devices;
  std::string failure;
  QuietStderr quiet(!verbose);
  try {
    devices = audio::list_output_devices();
  } catch (const std::exception& e) {
    failure = e.what();
  }
#ifdef VERSOR_HAVE_MIDI
  std::string midi_error;
  const auto ports = midi::list_ports(midi::Api::any, &midi_error);
#endif
  const long hidden = quiet.restore();
  if (!failure.empty()) {
    err << "versor devices: " << failure << "\n";
    return 1;
  }
  out << "audio output devices:\n" << audio::describe(devices);
#ifdef VERSOR_HAVE_MIDI
  out << "MIDI input ports:\n";
  if (ports.empty()) out << "  (no MIDI input ports" << (midi_error.empty() ? "" : ": " + midi_error) << ")\n";
  for (const auto& p : ports) out << "  " << p.index << ": " << p.name << "\n";
#endif
  if (hidden > 0)
    err << "versor devices: " << hidden << " lines of the sound libraries' own diagnostics hidden (--verbose shows "
        << "them)\n";
  return 0;
}

}  // namespace versor::app
