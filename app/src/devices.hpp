// `versor devices`: the audio output devices PortAudio sees (index, name, host API, channels).
#pragma once

#include <ostream>

namespace versor::app {

// Prints the device list; returns 0, or 1 with the reason on `err` when PortAudio cannot list them.
int run_devices(std::ostream& out, std::ostream& err);

}  // namespace versor::app
