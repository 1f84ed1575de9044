// `versor run` (run.hpp): the threads of the live server — OSC (the Server's), render (here), audio (the
// device's callback, or the clocked thread here) — started, watched, and stopped in reverse order.
#include "run.hpp"

#include "clocked_audio.hpp"
#include "default_piece.hpp"
#include "quiet_stderr.hpp"
#include "spatialiser_option.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <versor/audio/device.hpp>
#include <versor/audio/recorder.hpp>
#include <versor/osc/adm.hpp>
#include <versor/osc/devices.hpp>
#include <versor/osc/dispatcher.hpp>
#include <versor/osc/mdns.hpp>
#include <versor/osc/oscquery_server.hpp>
#include <versor/osc/score.hpp>
#include <versor/osc/server.hpp>
#include <versor/osc/session.hpp>
#include <versor/osc/transport.hpp>
#ifdef VERSOR_HAVE_MIDI
#include "midi_control.hpp"
#endif
#ifdef VERSOR_HAVE_RENDER
#include "live_window.hpp"
#include "size_option.hpp"
#endif

namespace versor::app {
namespace {

namespace osc = ::versor::osc;
using Clock = std::chrono::steady_clock;

// The browser surface's folder: asked for, else installed beside the executable (share/versor/web), else
// the source tree's (a build that was not installed); empty when none is there.
std::string web_folder(const std::string& asked) {
  if (!asked.empty()) return asked;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share" / "versor" / "web";
    if (std::filesystem::exists(installed / "index.html", ec)) return installed.string();
  }
#ifdef VERSOR_WEB_DIR
  if (std::filesystem::exists(std::filesystem::path(VERSOR_WEB_DIR) / "index.html", ec)) return VERSOR_WEB_DIR;
#endif
  return {};
}

std::atomic<bool> stop_flag{false};
extern "C" void on_stop_signal(int) { stop_flag.store(true); }

// Recording: one Recorder at a time, attached to the audio's RecordingTap (the clocked thread's own, or the
// device stream's): the audio thread only reads a pointer atomically; a stop detaches it (attach waits
// until no push is in flight), then drains and closes the file here.
class Recording {
 public:
  Recording(int channels, int rate, std::string fallback)
      : channels_(channels), rate_(rate), fallback_(std::move(fallback)) {}
  ~Recording() { (void)stop(); }

  // The tap to record through (before the first start): a device stream's.
  void use(audio::RecordingTap& tap) noexcept { tap_ = &tap; }
  // Audio thread (the clocked one).
  void push(const float* const* out, int n) noexcept { own_.push(out, n); }
  std::string start(const std::string& asked) {
    std::lock_guard lock(mutex_);
    if (recorder_) return "already recording to " + path_;
    std::string path = asked.empty() ? fallback_ : asked;
    if (path.empty()) path = "versor-take-" + std::to_string(++takes_) + ".wav";
    if (!asked.empty()) {  // from OSC: a file of the working folder, nowhere else
      const std::filesystem::path p(asked);
      const auto ext = p.extension().string();
      bool up = false;
      for (const auto& part : p) up = up || part == "..";
      if (p.is_absolute() || up || (ext != ".wav" && ext != ".flac"))
        return "a recording is a .wav or .flac file of the working folder, not " + asked;
    }
    try {
      recorder_ = std::make_unique<audio::Recorder>(path, channels_, rate_);
      recorder_->start();
    } catch (const std::exception& e) {
      recorder_.reset();
      return std::string("cannot record to ") + path + ": " + e.what();
    }
    path_ = path;
    (void)tap_->attach(recorder_.get());
    return "";
  }
  std::string stop() {
    std::lock_guard lock(mutex_);
    if (!recorder_) return "not recording";
    (void)tap_->attach(nullptr);
    recorder_->stop();
    lost_ += recorder_->frames_lost();
    recorder_.reset();
    return "";
  }
  [[nodiscard]] std::string path() {
    std::lock_guard lock(mutex_);
    return recorder_ ? path_ : std::string();
  }
  [[nodiscard]] std::uint64_t lost() const noexcept { return lost_; }

 private:
  int channels_, rate_;
  std::string fallback_, path_;
  int takes_ = 0;
  std::mutex mutex_;
  std::unique_ptr<audio::Recorder> recorder_;
  audio::RecordingTap own_;
  audio::RecordingTap* tap_ = &own_;
  std::uint64_t lost_ = 0;
};

}  // namespace

int run_server(const RunOptions& options, std::ostream& out, std::ostream& err) {
  RunOptions o = options;
  if (o.patch.empty()) o.patch = default_piece_file();  // no PATCH: the default piece (default_piece.hpp)
  const bool windowed = !o.headless && !o.print_space && !o.print_device_config;
#ifndef VERSOR_HAVE_RENDER
  if (windowed) {
    err << "versor run: only --headless is available in this build (render/ was left out)\n";
    return 2;
  }
#else
  LiveWindowOptions window_options{.monitor = o.monitor, .vsync = !o.no_vsync};
  if (windowed && !parse_size(o.window_size, window_options.width, window_options.height)) {
    err << "versor run: --window-size is WxH (e.g. 1280x720), not '" << o.window_size << "'\n";
    return 2;
  }
#endif
  if (o.audio != "device" && o.audio != "none") {
    err << "versor run: --audio is device or none, not '" << o.audio << "'\n";
    return 2;
  }
  // --spatialiser over the patch's: checked here, then applied to every load of the session (reloads too)
  scene::PatchAdjust adjust;
  std::string adjust_error;  // the first load's (on this thread; reloads run on others)
  std::atomic<bool> adjusted_once{false};
  if (!o.spatialiser.empty()) {
    auto choice = parse_spatialiser(o.spatialiser);
    if (!choice) {
      err << "versor run: --spatialiser must be " << spatialiser_words() << ", not '" << o.spatialiser << "'\n";
      return 2;
    }
    if (const std::string why = resolve_spatialiser(*choice, o.patch); !why.empty()) {
      err << "versor run: --spatialiser " << o.spatialiser << ": " << why << "\n";
      return 1;
    }
    adjust = [choice = *choice, &adjust_error, &adjusted_once](scene::Patch& p) {
      std::string why = apply_spatialiser(choice, p);
      if (!adjusted_once.exchange(true)) adjust_error = std::move(why);
    };
  }
  osc::RenderQueue queue(1 << 15);
  osc::Outbox outbox;
  osc::Shared shared;
  std::unique_ptr<osc::Session> session;
  try {
    session = std::make_unique<osc::Session>(osc::SessionOptions{.patch = o.patch, .adjust = adjust}, queue, outbox,
                                             shared);
  } catch (const std::exception& e) {
    if (adjust_error.empty()) err << "versor run: " << o.patch << ": " << e.what() << "\n";
  }
  if (!adjust_error.empty()) {  // the patch cannot take it (its engine is not made)
    err << "versor run: --spatialiser " << o.spatialiser << ": " << adjust_error << "\n";
    return 1;
  }
  if (!session) return 1;
  if (o.print_space) {
    out << osc::markdown(*session->space(), session->scene());
    return 0;
  }
  if (o.print_device_config) {
    out << osc::device_config(*session->space(), session->scene(), o.name, o.osc_port);
    return 0;
  }
#ifdef VERSOR_HAVE_RENDER
  // the window first: without a display nothing else is started (the message points to --headless)
  std::unique_ptr<LiveWindow> window;
  if (windowed) {
    try {
      const std::string& title = session->scene().patch().name;
      window = std::make_unique<LiveWindow>(window_options, "versor: " + (title.empty() ? o.patch : title));
    } catch (const std::exception& e) {
      err << "versor run: " << e.what() << "\n";
      return 1;
    }
  }
#endif
  std::unique_ptr<osc::AdmSender> adm_out;
  std::unique_ptr<osc::DeviceClient> device_client;
  try {
    if (!o.adm_out.empty()) adm_out = std::make_unique<osc::AdmSender>(o.adm_out);
    if (!o.device_server.empty())
      device_client = std::make_unique<osc::DeviceClient>(
          osc::DeviceClientOptions{.server = o.device_server, .name = o.name, .in_port = o.osc_port});
  } catch (const std::exception& e) {
    err << "versor run: " << e.what() << "\n";
    return 2;
  }
  if (device_client) session->navigation().on_heard = [&device_client] { device_client->heard(); };
  audio::Engine& engine = session->engine();
  const int rate = static_cast<int>(engine.config().sample_rate), block = engine.config().block_size;
  osc::Dispatcher dispatcher(engine, 1, queue, outbox, shared, osc::AudioClock::live(rate));
  dispatcher.set_space(session->space());
  dispatcher.hub_name = o.name;
  // scores live: the session recorded (--record-score, /record/score/start), a score played (--score,
  // /transport/load) from the patch's folder, a frame and two blocks ahead of its samples
  osc::ScoreTake score(rate);
  if (!o.record_score.empty()) (void)score.start(o.record_score);
  dispatcher.on_accept = [&score](std::int64_t n, const osc::Message& m, osc::Action a) { score.record(n, m, a); };
  dispatcher.score_take = &score;
  dispatcher.score_folder = std::filesystem::absolute(o.patch).parent_path();
  dispatcher.transport().set_ahead(
      static_cast<std::int64_t>(std::ceil(rate / session->scene().fps())) + 2 * static_cast<std::int64_t>(block));
  if (!o.score.empty())
    if (const std::string e = dispatcher.load_score(o.score); !e.empty()) {
      err << "versor run: " << e << "\n";
      return 1;
    }
  session->on_space = [&](std::shared_ptr<const osc::AddressSpace> s) { dispatcher.set_space(std::move(s)); };
  std::mutex log_mutex;
  const bool tty = isatty(STDERR_FILENO) && !o.quiet;
  session->log = [&](const std::string& line) {
    std::lock_guard lock(log_mutex);
    err << (tty ? "\r\033[K" : "") << "versor run: " << line << "\n" << std::flush;
  };

  std::unique_ptr<osc::Server> server;
  try {
    server = std::make_unique<osc::Server>(
        osc::ServerOptions{.bind = o.osc_bind, .port = o.osc_port, .allow = o.osc_allow}, dispatcher, outbox, shared);
  } catch (const std::exception& e) {
    err << "versor run: " << e.what() << "\n";
    return 1;
  }

  // OSCQuery on the same address and allow-list; its WebSocket's OSC packets dispatched by the OSC thread
  std::unique_ptr<osc::QueryServer> query;
  const std::string stem = std::filesystem::path(o.patch).stem().string();
  const std::string& patch_name = session->scene().patch().name;
  const std::string web = web_folder(o.web_root);  // the browser surface's files (docs/browser.md)
  try {
    query = std::make_unique<osc::QueryServer>(
        osc::QueryOptions{.bind = o.osc_bind,
                          .port = o.oscquery_port,
                          .allow = o.osc_allow,
                          .host = {.name = "versor: " + (patch_name.empty() ? stem : patch_name),
                                   .osc_ip = o.osc_bind,
                                   .osc_port = server->port()},
                          .web_root = web,
                          .origins = o.web_origins},
        shared);
  } catch (const std::exception& e) {
    err << "versor run: " << e.what() << "\n";
    return 1;
  }
  query->on_packet = [&server](std::string bytes, osc::Peer from) { return server->inject(std::move(bytes), from); };
  server->on_external = [&query](osc::Peer to, const std::string& bytes) { query->deliver(to, bytes); };
  server->on_external_stream = [&query](osc::Peer to, const std::string& bytes) { return query->stream(to, bytes); };

  Recording recording(engine.output_channels(), rate, o.record);
  std::unique_ptr<ClockedAudio> clocked;
  std::unique_ptr<audio::DeviceStream> device;
  const auto& po = session->scene().patch().output;
  const std::string device_name = o.device.empty() ? po.device : o.device;
  const std::string host_api = o.host_api.empty() ? po.host_api : o.host_api;
  // the sound libraries' own diagnostics while the device opens (ALSA's and JACK's, some eighty lines on a
  // machine without a sound card) kept aside and counted (quiet_stderr.hpp); --verbose shows them
  const auto hidden_note = [&](long lines) {
    if (lines > 0)
      err << "versor run: audio: " << lines << " lines of the sound libraries' own diagnostics hidden (--verbose "
          << "shows them)\n";
  };
  if (o.audio == "device") {
    QuietStderr quiet(!o.verbose);
    try {
      device = std::make_unique<audio::DeviceStream>(engine, device_name, host_api);
    } catch (const std::exception& e) {
      hidden_note(quiet.restore());
      err << "versor run: audio: " << e.what() << "\n(use --audio none to run without sound hardware)\n";
      return 1;
    }
    hidden_note(quiet.restore());
    recording.use(device->tap());
  } else {
    clocked = std::make_unique<ClockedAudio>(
        engine, [&recording](const float* const* out, int n) { recording.push(out, n); }, shared);
  }
  if (!o.record.empty()) {
    if (const std::string r = recording.start(""); !r.empty()) {
      err << "versor run: " << r << "\n";
      return 1;
    }
  }
  session->record_start = [&](const std::string& p) { return recording.start(p); };
  session->record_stop = [&] { return recording.stop(); };
#ifdef VERSOR_HAVE_MIDI
  // MIDI: the ports opened, the bindings made now and at every swap, applied before every step
  MidiControl midi(outbox);
  {
    std::vector<std::string> warnings;
    if (const std::string e = midi.open(session->scene(), o.midi_ports, o.midi_virtual, warnings); !e.empty()) {
      err << "versor run: " << e << "\n";
      return 1;
    }
    for (const auto& w : warnings) session->log(w);
  }
  session->on_scene = [&midi](const scene::Scene& s) { midi.bind(s); };
  session->before_step = [&midi](scene::Scene& s) { midi.apply(s); };
  session->midi_learn = [&](const std::string& p, osc::Peer peer) { return midi.learn(p, peer, session->scene()); };
#else
  if (!o.midi_ports.empty() || o.midi_virtual) {
    err << "versor run: MIDI is not in this build (midi/ was left out)\n";
    return 2;
  }
#endif

  stop_flag = false;
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGPIPE, SIG_IGN);

  std::atomic<bool> rendering{true};
  std::int64_t k = 0;
  // the render loop's one step: a frame is stepped one block before its first sample is rendered; false
  // (after at most 2 ms of sleep) when none is due yet
  auto step_due = [&] {
    const std::int64_t start = session->next_start();
    const std::int64_t now = engine.now();
    if (now + block >= start) {
      session->frame(session->frame_end(k++));
      // the values OSCQuery serves, taken between steps (the HTTP thread never reads the Scene)
      query->publish(session->space(), session->scene(), shared.frames.load(std::memory_order_relaxed));
      if (adm_out) adm_out->send(session->scene());
      return true;
    }
    const auto wait = std::chrono::microseconds((start - block - now) * 1000000 / rate);
    std::this_thread::sleep_for(std::min<std::chrono::microseconds>(wait, std::chrono::milliseconds(2)));
    return false;
  };
  std::thread render;
  if (!windowed)
    render = std::thread([&] {
      while (rendering.load(std::memory_order_relaxed)) (void)step_due();
    });
  server->start();
  query->start();
  std::unique_ptr<osc::Advertiser> mdns;
  if (!o.no_mdns)
    mdns = std::make_unique<osc::Advertiser>("versor " + stem, query->port(), server->port(), session->log);
  if (device_client) device_client->start();
  if (clocked) clocked->start();
  if (device) device->start();

  {
    std::lock_guard lock(log_mutex);
    out << "versor run: " << o.patch << " — OSC on udp+tcp " << o.osc_bind << ":" << server->port()
        << (o.osc_bind == "127.0.0.1" ? " (this machine only: --osc-bind 0.0.0.0 for others)" : "")
        << (o.osc_allow.empty() ? "" : ", allowed clients only") << "; OSCQuery on http+ws " << o.osc_bind << ":"
        << query->port() << (web.empty() ? "" : " (the browser surface at /web/)") << "; audio " << (device ? "on " + device->device().name : std::string("none (clocked)"))
        << ", " << rate << " Hz, blocks of " << block << ", " << engine.output_channels() << " channels"
        << (o.record.empty() ? "" : "; recording to " + o.record)
        << (adm_out ? "; ADM-OSC to " + o.adm_out : std::string())
        << (device_client ? "; device server " + o.device_server : std::string())
#ifdef VERSOR_HAVE_MIDI
        << (midi.active() ? "; MIDI from " + [&] {
             std::string names;
             for (const auto& n : midi.port_names()) names += (names.empty() ? "" : ", ") + n;
             return names;
           }()
                          : std::string())
#endif
        << "\n"
        << std::flush;
  }

  // the status line on a terminal, at most twice a second (DSP load, voices, clients, messages/s)
  auto last = Clock::now();
  std::uint64_t last_received = 0;
  auto status_line = [&] {
    if (!tty || Clock::now() - last < std::chrono::milliseconds(500)) return;
    const double s = std::chrono::duration<double>(Clock::now() - last).count();
    last = Clock::now();
    const auto received = dispatcher.counters().received.load();
    char line[256];
    std::snprintf(line, sizeof line, "\r\033[K  DSP %4.1f%%  voices %d  clients %d  msgs/s %.0f  rejected %llu%s",
                  100.0 * shared.average_load.load(), engine.active_voices(),
                  shared.clients.load() + shared.web_clients.load(),
                  static_cast<double>(received - last_received) / s,
                  static_cast<unsigned long long>(dispatcher.counters().rejected.load()),
                  recording.path().empty() ? "" : "  ● rec");
    last_received = received;
    std::lock_guard lock(log_mutex);
    err << line << std::flush;
  };
#ifdef VERSOR_HAVE_RENDER
  // windowed, the main thread is the render loop (GLFW's windows and events belong to it): every frame due
  // is stepped, then the picture drawn once; nothing here waits on the audio or the network
  while (window && !stop_flag.load()) {
    bool stepped = false;
    while (!stop_flag.load() && step_due()) {
      window->stepped(session->scene());
      stepped = true;
    }
    if (stepped && !window->draw(session->scene())) stop_flag = true;  // closed by the user
    status_line();
  }
#endif
  while (!windowed && !stop_flag.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    status_line();
  }
  if (tty) err << "\n";
  // stop in reverse: no more OSC (the device server told first; OSCQuery next: its clients' packets go
  // through the OSC thread), the voices released, the audio run out, the file closed
  if (device_client) device_client->stop();
  mdns.reset();
  query->stop();
  server->stop();
  if (score.recording())
    if (const std::string e = score.stop(); !e.empty()) err << "versor run: " << e << "\n";
  rendering = false;
  if (render.joinable()) render.join();
  session->stop(engine.now());
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the releases heard in the recording
  (void)recording.stop();
  if (clocked) clocked->stop();
  if (device) device->stop();
  out << "versor run: stopped — " << dispatcher.counters().received.load() << " messages received, "
      << dispatcher.counters().rejected.load() << " rejected, " << dispatcher.counters().late.load() << " late, "
      << shared.deadline_misses.load() << " deadline misses" << (recording.lost() ? ", recording lost frames" : "");
  if (clocked) {
    char timing[160];
    std::snprintf(timing, sizeof timing, " (%llu overruns; the longest block %.0f µs of %.0f, the latest wake-up %.0f µs)",
                  static_cast<unsigned long long>(shared.overruns.load()), clocked->longest_work_us(),
                  1e6 * block / rate, clocked->latest_wake_us());
    out << timing;
  }
  out << "\n";
#ifdef VERSOR_HAVE_RENDER
  if (window) out << "versor run: " << window->summary() << "\n";
#endif
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  return 0;
}

}  // namespace versor::app
