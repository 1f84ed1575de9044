// `versor run PATCH [--headless]`: the live server, in a window (live_window.hpp: the Scene drawn after its
// steps by the render loop, on the main thread as GLFW wants) unless --headless — the patch's Scene stepped
// at its frame rate and heard through the audio device (PortAudio: --device, --host-api) or, with --audio none, a
// clocked thread that renders every block on time with no sound hardware; the OSC server (docs/osc.md:
// UDP and TCP on --osc-port, bound to --osc-bind, 127.0.0.1 unless told otherwise, an optional allow-list;
// OSCQuery — the address space as JSON over HTTP, values over a WebSocket — on --oscquery-port, advertised
// over mDNS); hot reload; recording (--record FILE, and /record/start, /record/stop); the session as a
// score (--record-score FILE: every accepted message at its sample, docs/osc.md, Scores). SIGINT or SIGTERM stops it
// cleanly (the recording finalised, every port closed, exit 0). A port in use, a missing device or a bad
// patch is one message and exit 1. ADM-OSC objects sent to another renderer (--adm-out HOST:PORT); a device
// server's handshake and navigation (--device-server HOST[:PORT]); the io description (versor check
// --device-config PATCH).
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
  std::string spatialiser;       // over the patch's [output] spatialiser, at every reload too (spatialiser_option.hpp)
  int osc_port = 57130;
  int oscquery_port = 57131;  // HTTP and WebSocket (docs/osc.md, OSCQuery); 0: any free port
  bool no_mdns = false;
  std::string osc_bind = "127.0.0.1";
  std::vector<std::string> osc_allow;
  std::string record;
  std::string record_score;          // every accepted message written to this text score at the stop
  bool quiet = false;                // no status line even on a terminal
  bool verbose = false;              // the sound libraries' own diagnostics shown as they come
  bool print_space = false;          // print the address space (Markdown) and exit
  bool print_device_config = false;  // print the io description (JSON, osc/devices.hpp) and exit
  std::vector<std::string> web_origins;  // pages served elsewhere that may open the WebSocket
  std::string web_root;              // the browser surface's folder (docs/browser.md); empty: the installed one
  std::string adm_out;               // HOST:PORT: the ADM-OSC objects sent there every frame
  std::string device_server;         // HOST[:PORT]: hand-shake with a device server
  std::string name = "versor";       // as device servers and hub clients see this app
  std::vector<std::string> midi_ports;  // MIDI inputs to open: names (a part of one) or indices
  bool midi_virtual = false;            // a MIDI port of our own ("control") for others to connect to
  std::string score;                    // a score for the transport (/transport/play), docs/osc.md
  // the window (without --headless): its size WxH, full screen on a monitor (−1: windowed), vsync
  std::string window_size = "1280x720";
  int monitor = -1;
  bool no_vsync = false;
};
[[nodiscard]] int run_server(const RunOptions& options, std::ostream& out, std::ostream& err);

}  // namespace versor::app
