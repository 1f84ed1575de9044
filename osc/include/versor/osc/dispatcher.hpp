// The dispatcher: on the OSC thread, every packet decoded (packet.hpp), every message matched against the
// address space (an exact address, or a pattern: * ? [..] {..}), its arguments checked against the node
// (types, finiteness, range), and turned into typed commands — for the render thread (RenderQueue), and
// for a voice's parameter also straight to the audio engine's command queue of the OSC thread, at its
// exact sample: a bundle's timetag through the AudioClock (docs/osc.md, Timing), or the next block's start
// when untimed. Timed audio commands wait in a heap until they are due within `lead` samples, so a
// command for later never holds back the queue (which is first in, first out). Anything refused gets
// `/fail <address> <reason>` to its sender (rate-limited by the server) and is counted by reason.
//
//     versor::osc::Dispatcher d(engine, 1, render_queue, outbox, shared, versor::osc::AudioClock::live(48000));
//     d.set_space(std::make_shared<versor::osc::AddressSpace>(build_space(scene, sound.ids(), 1)));
//     d.packet(bytes, peer);            // OSC thread
//     d.pump(engine.now());             // OSC thread, every wake-up
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <queue>
#include <span>
#include <vector>
#include <versor/audio/engine.hpp>

#include "versor/osc/clock.hpp"
#include "versor/osc/commands.hpp"
#include "versor/osc/packet.hpp"
#include "versor/osc/space.hpp"
#include "versor/osc/transport.hpp"

namespace versor::osc {

struct Counters {
  std::atomic<std::uint64_t> packets{0};
  std::atomic<std::uint64_t> received{0};  // messages (and undecodable elements, each counted once)
  std::atomic<std::uint64_t> accepted{0};  // queued for the render thread or the engine
  std::atomic<std::uint64_t> rejected{0};
  std::atomic<std::uint64_t> late{0};  // timetags already past: applied at the next block's start
  std::array<std::atomic<std::uint64_t>, reason_count> by_reason{};
};

class Dispatcher {
 public:
  Dispatcher(audio::Engine& engine, int audio_queue, RenderQueue& render, Outbox& outbox, Shared& shared,
             AudioClock clock, Limits limits = {});
  ~Dispatcher();

  // Any thread (the session, after a reload): the tree commands are validated against from now on.
  void set_space(std::shared_ptr<const AddressSpace> space);

  // OSC thread: one packet from `from`.
  void packet(std::span<const std::uint8_t> bytes, Peer from);
  // OSC thread: a sender refused before decoding (not on the allow-list): counted only.
  void not_allowed() noexcept;
  // OSC thread: timed engine commands due before now + lead into the engine's queue; returns the number
  // of samples until the next one is due (or −1 when none waits).
  std::int64_t pump(std::int64_t now);
  [[nodiscard]] std::size_t waiting() const noexcept { return heap_.size(); }

  [[nodiscard]] AudioClock& clock() noexcept { return clock_; }
  [[nodiscard]] std::int64_t now() const noexcept { return engine_.now(); }
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }
  // Lead: how early a timed command goes into the engine's queue (default two blocks).
  void set_lead(std::int64_t samples) noexcept { lead_ = samples; }

  // Validation only, against the tree of now (a score's lines, before rendering): true when the message
  // would be accepted by at least one node (whose actions are appended to `actions`); else the reason and
  // what is wrong. Nothing is queued, counted or sent.
  [[nodiscard]] bool check(const Message& m, Reason& why, std::string& detail, std::vector<Action>* actions = nullptr);

  // OSC thread: every message accepted, with its sample (timed: its timetag's; untimed: the engine's clock
  // when it arrived) and the action of the first node that took it (a score being recorded, score.hpp).
  std::function<void(std::int64_t sample, const Message& m, Action action)> on_accept;

  // The server's part of /notify: (peer, on, port (0: the sender's own)); true when it was done.
  std::function<bool(Peer, bool, int)> on_notify;
  // The name a /handshake is answered with (devices.hpp).
  std::string hub_name = "versor";

  // The transport (OSC thread): its score's events handed over in pump(), each as a bundle stamped with its
  // sample. load_score reads a file and checks every event against the tree ("" or the first error).
  [[nodiscard]] Transport& transport() noexcept { return transport_; }
  [[nodiscard]] std::string load_score(const std::filesystem::path& file);
  // /transport/load takes files of this folder only (the patch's); empty: refused.
  std::filesystem::path score_folder;
  // /record/score/start and stop: the host's take (none: refused).
  ScoreTake* score_take = nullptr;

  // Counts a refusal and sends /fail <address> <reason: detail> to the peer (any thread that owns the
  // outbox's producer side may call it: the session does for its own refusals).
  static void fail(Outbox& out, Peer to, std::string_view address, Reason r, std::string_view detail);

 private:
  struct Timed {
    std::int64_t time;
    std::uint64_t seq;
    audio::Command command;
    bool operator>(const Timed& o) const noexcept { return time != o.time ? time > o.time : seq > o.seq; }
  };
  class Decoding;
  void message(const Message& m, Peer from);
  bool validate(const Node& n, const Message& m, Command& c, Reason& why, std::string& detail) const;
  bool apply(const Node& n, const Message& m, std::int64_t at, Peer from, Reason& why, std::string& detail);
  std::int64_t sample_of(const Message& m, bool& late) const noexcept;
  std::string unknown(const AddressSpace& space, std::string_view address);
  void reject(Peer to, std::string_view address, Reason r, const std::string& detail);
  void status_reply(Peer to);
  bool live_score(Action a, const Command& c, std::int64_t now, Reason& why, std::string& detail);
  bool refresh_space();

  audio::Engine& engine_;
  int audio_queue_;
  RenderQueue& render_;
  Outbox& outbox_;
  Shared& shared_;
  AudioClock clock_;
  Limits limits_;
  Counters counters_;
  std::int64_t lead_;
  std::uint64_t seq_ = 0;
  std::priority_queue<Timed, std::vector<Timed>, std::greater<Timed>> heap_;
  std::vector<int> matches_;
  double hints_ = 50;  // nearest-address hints left (a token bucket)
  std::chrono::steady_clock::time_point hint_time_{};

  std::mutex space_mutex_;
  std::shared_ptr<const AddressSpace> next_space_;
  std::atomic<bool> space_changed_{false};
  std::shared_ptr<const AddressSpace> space_;  // the OSC thread's own copy
  Transport transport_;
};

}  // namespace versor::osc
