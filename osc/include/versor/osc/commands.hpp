// What the OSC thread hands the render thread: typed commands, validated against the address space of
// one version (a command of an older version is refused as stale); and what comes back: replies and the
// state stream, as encoded packets for a peer (a client) or for every subscriber.
//
//     versor::osc::RenderQueue q(4096);
//     q.try_enqueue(versor::osc::Command{.kind = versor::osc::Action::param, .index = 3, .v = {440}});
//     versor::osc::Command c;
//     while (q.try_dequeue(c)) { /* render thread, between Scene steps */ }
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>
#include <versor/audio/spsc_ring.hpp>

#include "versor/osc/space.hpp"

namespace versor::osc {

// A client, as the server numbers them (−1: nobody, e.g. a score); replies go back to it.
using Peer = int;

struct Command {
  Action kind = Action::param;
  int index = -1;  // the entity, parameter, mapping or node (get) it acts on
  int part = 0;    // its node's part (ADM-OSC's parameter, a navigation command)
  std::array<double, 8> v{};
  int count = 0;                     // numbers in v
  std::vector<std::string> strings;  // names, kinds, expressions, paths, addresses, in order
  std::int64_t time = -1;            // the sample it is for (a timetagged bundle), −1 as soon as possible
  std::uint32_t version = 0;         // of the address space it was validated against
  Peer peer = -1;
  std::string address;  // the address it came to, for /done and /fail
  // a voice's parameter the OSC thread has itself sent to the engine (SceneSound::sent)
  int voice = -1;
  std::uint8_t audio_param = 0;
  float sent = 0;
  bool sent_to_audio = false;
  std::int64_t horizon = 0;  // /sync: the sample by which every audio command before it is applied
};

// The render thread's queue: the OSC thread enqueues, the render thread dequeues between Scene steps.
using RenderQueue = audio::SpscRing<Command>;

// Packets on their way out, from any thread to the OSC thread (which sends them): to one peer, or to
// every subscriber of the state stream (peer −1).
class Outbox {
 public:
  struct Packet {
    Peer peer = -1;
    std::string bytes;
    bool stream = false;  // the state stream (to subscribers; not rate-limited as replies are)
  };
  void push(Packet p);
  // Takes every packet queued (swapped into out, which is cleared first).
  void take(std::vector<Packet>& out);
  // Called after a push, e.g. to wake the OSC thread's poll.
  void on_push(std::function<void()> f);

 private:
  std::mutex mutex_;
  std::vector<Packet> packets_;
  std::function<void()> wake_;
};

// What the render side tells the OSC side between frames (any thread reads them).
struct Shared {
  std::atomic<double> output_gain_db{0};  // for a voice's gain sent straight to the engine
  std::atomic<int> entities{0}, voices{0};
  std::atomic<int> subscribers{0}, clients{0};       // of the state stream; peers known (set by the server)
  std::atomic<int> web_clients{0};                   // WebSocket clients open (set by the OSCQuery server)
  std::atomic<float> average_load{0}, peak_load{0};  // DSP load (fractions); the peak since the last /status
  std::atomic<std::uint64_t> xruns{0};
  std::atomic<std::uint64_t> frames{0}, applied{0}, stale{0}, reloads{0};
  std::atomic<std::uint64_t> deadline_misses{0};  // audio blocks that missed their deadline (the host's count)
  std::atomic<std::uint64_t> held{0};      // timed commands the render thread holds for their frames
  std::atomic<std::uint64_t> edits{0};     // edits it holds while one is being built
  std::atomic<std::uint64_t> overruns{0};  // of those, the blocks whose work alone took longer than a period
};

}  // namespace versor::osc
