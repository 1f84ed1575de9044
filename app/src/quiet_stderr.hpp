// The sound libraries' own diagnostics kept off the terminal: they write to file descriptor 2 from C
// (ALSA's snd_lib_error, JACK's error and info callbacks, PortAudio's debug output), so the one way that
// catches them all is to point descriptor 2 at an unnamed temporary file while they look, and count its
// lines afterwards (nothing is hidden without a count).
//
//     versor::app::QuietStderr quiet(!verbose);
//     auto devices = versor::audio::list_output_devices();
//     long hidden = quiet.restore();      // lines the libraries wrote meanwhile
#pragma once

namespace versor::app {

class QuietStderr {
 public:
  explicit QuietStderr(bool on);  // off: nothing is redirected, restore() returns 0
  ~QuietStderr();                 // restores, if restore() was not called
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

  // Puts descriptor 2 back and returns how many lines were written to it meanwhile.
  long restore();

 private:
  void* file_ = nullptr;  // the std::FILE* of the temporary file
  int saved_ = -1;
  long lines_ = 0;
};

}  // namespace versor::app
