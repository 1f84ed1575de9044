// `versor devices [--verbose]`: the audio output devices PortAudio sees (index, name, host API, channels)
// and the MIDI input ports RtMidi sees, quietly: what the sound libraries print while they look (ALSA's
// errors on a machine without a sound card, JACK's "cannot connect to server", PortAudio's notes) is kept
// off the terminal and only counted, unless --verbose.
#pragma once

#include <ostream>

namespace versor::app {

// Prints the lists; returns 0, or 1 with the reason on `err` when PortAudio cannot list the devices.
int run_devices(std::ostream& out, std::ostream& err, bool verbose = false);

}  // namespace versor::app
