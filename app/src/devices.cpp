// `versor devices` (devices.hpp): the lists taken while the libraries' stderr is kept aside
// (quiet_stderr.hpp).
#include "devices.hpp"

#include <exception>
#include <string>
#include <versor/audio/device.hpp>
#ifdef VERSOR_HAVE_MIDI
#include <versor/midi/input.hpp>
#endif

#include "quiet_stderr.hpp"

namespace versor::app {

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
