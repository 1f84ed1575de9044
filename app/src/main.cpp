// versor: the command-line face of the engine. Sub-commands: tour, eval and table (the run-time layer),
// devices (the audio part), check and render (the Scene), run (the live server: osc). A part left out of the build
// (VERSOR_WITHOUT=runtime, =audio) leaves its sub-commands out; asked for one, versor says which part is missing and
// exits 1.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#ifdef VERSOR_HAVE_AUDIO
#include "devices.hpp"
#endif
#ifdef VERSOR_HAVE_RUNTIME
#include "eval.hpp"
#ifdef VERSOR_HAVE_SCENE
#include "patch_commands.hpp"
#endif
#ifdef VERSOR_HAVE_OSC
#include "run.hpp"
#endif
#ifdef VERSOR_HAVE_RENDER
#include "still.hpp"
#endif
#include "table.hpp"
#endif
#include "tour.hpp"

namespace {

// A sub-command of a part this build leaves out: it takes any arguments and only says so.
[[maybe_unused]] CLI::App* absent(CLI::App& app, const std::string& name, const std::string& part) {
  auto* sub = app.add_subcommand(name, "(not in this build: configured with VERSOR_WITHOUT=" + part + ")");
  sub->allow_extras();
  sub->prefix_command();
  return sub;
}
[[maybe_unused]] int say_absent(const std::string& name, const std::string& part) {
  std::cerr << "error: 'versor " << name << "' is not in this build: it was configured with VERSOR_WITHOUT=" << part
            << " (reconfigure without it to have '" << name << "')\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"versor — conformal geometric algebra engine and performance server"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "versor 0.1.0");
  auto* tour = app.add_subcommand("tour", "print worked examples of the algebra (thesis sections 2-3), checked");

#ifdef VERSOR_HAVE_RUNTIME
  versor::app::EvalOptions eval_options;
  auto* eval = app.add_subcommand("eval", "evaluate an expression of the algebra (docs/expressions.md)");
  eval->add_option("--algebra", eval_options.algebra,
                   "the algebra of numbers, constants and constructors: cga (default) or g3");
  eval->add_flag("--json", eval_options.json, "print one JSON object: type, grades, coefficients, algebra");
  eval->add_option("--file", eval_options.file, "run the program in this file first");
  eval->add_option("expression", eval_options.expression, "the expression, e.g. \"point(1,0,0) ^ point(0,1,0)\"");

  versor::app::TableOptions table_options;
  auto* table =
      app.add_subcommand("table", "one-operation expressions of named types that make each type (thesis App. A)");
  table->add_option("--algebra", table_options.algebra,
                    "the algebra whose named types are listed: cga (default) or g3");
  table->add_flag("--json", table_options.json, "print a JSON object {type: [expressions]}");
  table->add_option("--from", table_options.from, "what one operation makes from these types, e.g. Cir,Pnt");
  table->add_option("type", table_options.type, "only this type");
#else
  auto* eval = absent(app, "eval", "runtime");
  auto* table = absent(app, "table", "runtime");
#endif

#ifdef VERSOR_HAVE_AUDIO
  auto* devices = app.add_subcommand("devices", "list the audio output devices (PortAudio: JACK, ALSA) and MIDI ports");
  bool devices_verbose = false;
  devices->add_flag("--verbose", devices_verbose, "show the sound libraries' own diagnostics too");
#else
  auto* devices = absent(app, "devices", "audio");
#endif
#ifdef VERSOR_HAVE_SCENE
  versor::app::CheckOptions check_options;
  auto* check = app.add_subcommand("check", "validate a patch and print what it holds (docs/patch.md)");
  check->add_option("patch", check_options.patch, "the patch file (none: the default piece)");
  versor::app::RenderOptions render_options;
  auto* render = app.add_subcommand(
      "render", "render a patch offline: DIR/audio.wav, DIR/frames/NNNNNN.png, DIR/video.mp4 (docs/show.md)");
  render->add_option("patch", render_options.patch, "the patch file (none: the default piece)");
  render->add_option("--seconds", render_options.seconds, "how long (default 10)");
  render->add_option("--out", render_options.out, "the output folder, or a .wav/.flac file (default out)");
  render->add_flag("--audio-only", render_options.audio_only, "only the sound");
  render->add_flag("--no-video", render_options.no_video, "the sound and the frames, no video.mp4");
  render->add_option("--fps", render_options.fps, "frames per second (default: the patch's [render] fps)");
  render->add_option("--spatialiser", render_options.spatialiser,
                     "stereo, binaural, ambisonics, hoa1..hoa3, vbap or vbap:LAYOUT (default: the patch's [output])");
  render->add_flag("--quiet", render_options.quiet, "no progress bar");
  render->add_option("--score", render_options.score,
                     "a score of timed OSC messages, text or scsynth's NRT (docs/osc.md, Scores)");
#ifdef VERSOR_HAVE_RENDER
  versor::app::StillOptions still_options;
  render->add_option("--still", still_options.time, "one picture at this time (s), to --out FILE.png");
  render->add_option("--size", render_options.size, "the picture's WxH (default: the patch's [render] size)");
  render->add_flag("--names", still_options.names, "label every entity of the still with its name");
#endif
#endif
#ifdef VERSOR_HAVE_OSC
  versor::app::RunOptions run_options;
  auto* run = app.add_subcommand("run", "run a patch live: audio, OSC control, hot reload (docs/osc.md)");
  run->add_option("patch", run_options.patch, "the patch file");
  run->add_flag("--headless", run_options.headless, "without a window: the sound and the control surface alone");
  run->add_option("--window-size", run_options.window_size, "the window's size WxH (default 1280x720)");
  run->add_option("--monitor", run_options.monitor, "full screen on this monitor (0: the primary)");
  run->add_flag("--no-vsync", run_options.no_vsync, "swap without waiting for the display's refresh");
  run->add_option("--audio", run_options.audio, "device (PortAudio, default) or none (a clocked thread, no sound)");
  run->add_option("--device", run_options.device, "the output device: a name, a unique part of one, or an index");
  run->add_option("--host-api", run_options.host_api, "the host API: JACK, ALSA, ...");
  run->add_option("--spatialiser", run_options.spatialiser,
                  "stereo, binaural, ambisonics, hoa1..hoa3, vbap or vbap:LAYOUT (default: the patch's [output]; "
                  "kept at every reload)");
  run->add_option("--osc-port", run_options.osc_port, "the OSC port, UDP and TCP (default 57130)");
  run->add_option("--oscquery-port", run_options.oscquery_port,
                  "the OSCQuery port, HTTP and WebSocket (default 57131; 0: any free port, printed at the start)");
  run->add_flag("--no-mdns", run_options.no_mdns, "do not advertise the server over mDNS (Avahi)");
  run->add_option("--osc-bind", run_options.osc_bind, "the address to listen on (default 127.0.0.1; 0.0.0.0: all)");
  run->add_option("--osc-allow", run_options.osc_allow,
                  "only these clients (IPv4 addresses or a.b.c.d/n, comma-separated)")
      ->delimiter(',');
  run->add_option("--record", run_options.record, "record the output to this .wav or .flac file");
  run->add_option("--record-score", run_options.record_score,
                  "write every accepted OSC message, at its sample, to this text score at the stop");
  run->add_flag("--quiet", run_options.quiet, "no status line");
  run->add_flag("--verbose", run_options.verbose, "show the sound libraries' own diagnostics as the device opens");
  run->add_flag("--print-address-space", run_options.print_space, "print the patch's OSC address space and exit");
  run->add_option("--adm-out", run_options.adm_out,
                  "send every ADM-OSC object's /adm/obj/N/aed and /xyz to HOST:PORT each frame (docs/osc.md, ADM-OSC)");
  run->add_option("--device-server", run_options.device_server,
                  "hand-shake with the device server at HOST[:PORT] (12000) and take its navigation (docs/osc.md)");
  run->add_option("--web-root", run_options.web_root,
                  "the browser surface's folder, served at /web/ (default: the installed web/, docs/browser.md)");
  run->add_option("--web-origin", run_options.web_origins,
                  "a page served elsewhere (scheme://host[:port], or *) that may open the WebSocket (docs/browser.md)")
      ->delimiter(',');
  run->add_option("--name", run_options.name, "the name this app gives device servers and hub clients (versor)");
  run->add_option("--midi-port", run_options.midi_ports, "open this MIDI input: a name (a part of one) or an index")
      ->delimiter(',');
  run->add_flag("--midi-virtual", run_options.midi_virtual, "open a MIDI port of our own (control) for others");
  run->add_option("--score", run_options.score, "a score the transport plays (/transport/play, /transport/seek)");
#ifdef VERSOR_HAVE_SCENE
  check->add_flag("--device-config", run_options.print_device_config,
                  "print the patch's io description for a device server (JSON: sources, sinks, mappings) and exit");
#endif
#elif defined(VERSOR_HAVE_AUDIO)
  auto* run = absent(app, "run", "osc");
#endif

  CLI11_PARSE(app, argc, argv);
  if (*tour) return versor::app::run_tour(std::cout) == 0 ? 0 : 1;
#ifdef VERSOR_HAVE_RUNTIME
  if (*eval) return versor::app::run_eval(eval_options, std::cout, std::cerr);
  if (*table) return versor::app::run_table(table_options, std::cout, std::cerr);
#else
  if (*eval) return say_absent("eval", "runtime");
  if (*table) return say_absent("table", "runtime");
#endif
#ifdef VERSOR_HAVE_AUDIO
  if (*devices) return versor::app::run_devices(std::cout, std::cerr, devices_verbose);
#else
  if (*devices) return say_absent("devices", "audio");
#endif
#if defined(VERSOR_HAVE_SCENE) && defined(VERSOR_HAVE_OSC)
  if (*check && run_options.print_device_config) {
    run_options.patch = check_options.patch;
    return versor::app::run_server(run_options, std::cout, std::cerr);
  }
#endif
#ifdef VERSOR_HAVE_SCENE
  if (*check) return versor::app::run_check(check_options, std::cout, std::cerr);
#ifdef VERSOR_HAVE_RENDER
  if (*render && render->count("--still")) {
    still_options.patch = render_options.patch;
    still_options.size = render_options.size;
    still_options.out = render->count("--out") ? render_options.out : "";
    return versor::app::run_still(still_options, std::cout, std::cerr);
  }
#endif
  if (*render) return versor::app::run_render(render_options, std::cout, std::cerr);
#endif
#ifdef VERSOR_HAVE_OSC
  if (*run) return versor::app::run_server(run_options, std::cout, std::cerr);
#elif defined(VERSOR_HAVE_AUDIO)
  if (*run) return say_absent("run", "osc");
#endif
  return 0;
}
