// `versor run PATCH --headless`: the live server without a window — the patch's Scene stepped at its frame
// rate and heard through the audio device (PortAudio: --device, --host-api) or, with --audio none, a
// clocked thread that renders every block on time with no sound hardware; the OSC server (docs/osc.md:
// UDP and TCP on --osc-port, bound to --osc-bind, 127.0.0.1 unless told otherwise, an optional allow-list);
// hot reload; recording (--record FILE, and /record/start, /record/stop). SIGINT or SIGTERM stops it
// cleanly (the recording finalised, every port closed, exit 0). A port in use, a missing device or a bad
// patch is one message and exit 1.
//
//     versor run patches/twist_line.toml --headless --audio none --osc-port 57130 --record take.wav
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace versor::app {

struct RunOptions {
  std::string patch;
  bool headless = false;
  std::string audio = "device";  // or "none"
  std::string device, host_api;  // default: the patch's [output]
  int osc_port = 57130;
  std::string osc_bind = "127.0.0.1";
  std::vector<std::string> osc_allow;
  std::string record;
  bool quiet = false;        // no status line even on a terminal
  bool print_space = false;  // print the address space (Markdown) and exit
};
[[nodiscard]] int run_server(const RunOptions& options, std::ostream& out, std::ostream& err);

}  // namespace versor::app
