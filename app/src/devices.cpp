// `versor devices`: one line per output device, from versor::audio::list_output_devices.
#include "devices.hpp"

#include <exception>
#include <versor/audio/device.hpp>

namespace versor::app {

int run_devices(std::ostream& out, std::ostream& err) {
  try {
    const auto devices = versor::audio::list_output_devices();
    out << versor::audio::describe(devices);
    return 0;
  } catch (const std::exception& e) {
    err << "versor devices: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace versor::app
