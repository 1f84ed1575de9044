// The dispatcher's rate on one core: packets decoded (liblo), matched against the address space,
// validated and queued for the render thread (and, for a voice's parameter, the engine), the queues
// drained between batches as the render and audio threads would. items_per_second is messages per second.
// Over a real loopback socket (BM_Udp*): a sender here (sendmmsg, batches of 64 datagrams) against the
// Server's thread (recvmmsg), a drain thread standing in for the render and audio threads; every message
// sent is accounted for — received (then accepted or rejected) or dropped by the kernel. And the latency of
// an untimed change (BM_UntimedLatency): from its send to the end of the first block that applied it, with
// the clocked audio thread of --audio none (blocks of 256 at 48 kHz: 5.33 ms).
#include <arpa/inet.h>
#include <benchmark/benchmark.h>
#include <netinet/in.h>
#include <pthread.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>
#include <versor/audio/rt_guard.hpp>
#include <versor/osc/dispatcher.hpp>
#include <versor/osc/server.hpp>
#include <versor/osc/session.hpp>

#include "../common/summary.hpp"
#include "rig.hpp"

namespace {

using namespace versor::osc;

struct Rig : test::SessionRig {
  Rig() : SessionRig(test::tone_patch, 1 << 16, Timetag{1} << 32) {}
  void drain() {
    Command c;
    while (queue.try_dequeue(c)) benchmark::DoNotOptimize(c.v[0]);
    versor::audio::Command a;
    while (session->engine().command_queue(1).try_dequeue(a)) benchmark::DoNotOptimize(a.value);
    dispatcher->pump(std::int64_t{1} << 60);  // timed ones: all due
    while (session->engine().command_queue(1).try_dequeue(a)) benchmark::DoNotOptimize(a.value);
  }
};

void run(benchmark::State& state, const std::string& packet) {
  Rig rig;
  const auto* p = reinterpret_cast<const std::uint8_t*>(packet.data());
  std::int64_t n = 0;
  for (auto _ : state) {
    for (int k = 0; k < 1000; ++k) rig.dispatcher->packet({p, packet.size()}, 0);
    rig.drain();
    std::vector<Outbox::Packet> out;
    rig.outbox.take(out);
    n += 1000;
  }
  state.SetItemsProcessed(n);
  state.counters["rejected"] = static_cast<double>(rig.dispatcher->counters().rejected.load());
}

void BM_SceneParameter(benchmark::State& s) { run(s, Writer("/scene/wheel/color/g").f(0.5f).bytes()); }
void BM_VoiceParameter(benchmark::State& s) { run(s, Writer("/voice/tone/frequency").f(330).bytes()); }
void BM_Pose(benchmark::State& s) {
  run(s, Writer("/scene/ball/pose").f(1).f(0).f(0).f(0).f(0).f(0).f(1).f(0).bytes());
}
void BM_Pattern(benchmark::State& s) { run(s, Writer("/voice/*/gain_db").f(-20).bytes()); }
void BM_UnknownAddress(benchmark::State& s) { run(s, Writer("/scene/whel/color/g").f(0.5f).bytes()); }
void BM_TimedBundle(benchmark::State& s) {
  const std::string m = Writer("/voice/tone/frequency").f(330).bytes();
  run(s, bundle((Timetag{2} << 32), std::span(&m, 1)));
}

using Steady = std::chrono::steady_clock;

// A sender's socket connected to the server's port.
struct Sender {
  int fd = -1;
  explicit Sender(int port) {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(port));
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    (void)::connect(fd, reinterpret_cast<sockaddr*>(&to), sizeof to);
  }
  ~Sender() { ::close(fd); }
  // `count` copies of the packet, 64 datagrams a system call.
  std::int64_t send(const std::string& packet, std::int64_t count) {
    std::array<iovec, 64> v{};
    std::array<mmsghdr, 64> h{};
    for (int k = 0; k < 64; ++k) {
      v[k] = {const_cast<char*>(packet.data()), packet.size()};
      h[k].msg_hdr.msg_iov = &v[k];
      h[k].msg_hdr.msg_iovlen = 1;
    }
    std::int64_t sent = 0;
    while (sent < count) {
      const int n = ::sendmmsg(fd, h.data(), static_cast<unsigned>(std::min<std::int64_t>(64, count - sent)), 0);
      if (n < 0) break;
      sent += n;
    }
    return sent;
  }
};

// The server on a free port, with a thread draining what it queues (as the render and audio threads).
struct Live {
  Rig rig;
  std::unique_ptr<Server> server;
  std::atomic<bool> draining{true};
  std::thread drain;
  Live() {
    ServerOptions o;
    o.port = 0;
    server = std::make_unique<Server>(o, *rig.dispatcher, rig.outbox, rig.shared);
    server->start();
    drain = std::thread([this] {
      Command c;
      versor::audio::Command a;
      while (draining.load(std::memory_order_relaxed)) {
        bool any = false;
        while (rig.queue.try_dequeue(c)) any = true;
        while (rig.session->engine().command_queue(1).try_dequeue(a)) any = true;
        if (!any) std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    });
  }
  ~Live() {
    server->stop();
    draining = false;
    drain.join();
  }
  std::uint64_t accounted() const {
    return rig.dispatcher->counters().received.load() + server->counters().kernel_drops.load();
  }
};

// Sends `per_iteration` messages (paced at `rate` a second when rate > 0, else as fast as sendmmsg goes) and
// waits until every one is received or counted as dropped.
void udp(benchmark::State& state, double rate) {
  Live live;
  const std::string packet = Writer("/voice/tone/frequency").f(330).bytes();
  Sender sender(live.server->port());
  const std::int64_t per_iteration = 100000;
  std::int64_t sent = 0;
  double seconds = 0;
  for (auto _ : state) {
    const auto t0 = Steady::now();
    std::int64_t here = 0;
    while (here < per_iteration) {
      if (rate > 0) {  // 64 at a time on their schedule
        const auto due = t0 + std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double>(here / rate));
        std::this_thread::sleep_until(due);
      }
      here += sender.send(packet, rate > 0 ? std::min<std::int64_t>(64, per_iteration - here) : per_iteration - here);
    }
    sent += here;
    const auto give_up = Steady::now() + std::chrono::seconds(10);
    while (live.accounted() < static_cast<std::uint64_t>(sent) && Steady::now() < give_up)
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    const double s = std::chrono::duration<double>(Steady::now() - t0).count();
    seconds += s;
    state.SetIterationTime(s);
  }
  const auto& c = live.rig.dispatcher->counters();
  const double received = static_cast<double>(c.received.load()),
               drops = static_cast<double>(live.server->counters().kernel_drops.load());
  state.SetItemsProcessed(static_cast<std::int64_t>(received));  // messages received per second
  state.counters["sent"] = static_cast<double>(sent);
  state.counters["received"] = received;
  state.counters["accepted"] = static_cast<double>(c.accepted.load());
  state.counters["kernel_drops"] = drops;
  state.counters["unaccounted"] = static_cast<double>(sent) - received - drops;
  state.counters["per_batch"] =
      received / std::max<double>(1, static_cast<double>(live.server->counters().udp_batches.load()));
  state.counters["rcvbuf_KiB"] = static_cast<double>(live.server->counters().receive_buffer.load()) / 1024;
  state.counters["received_per_s"] = received / seconds;
}
void BM_UdpFlood(benchmark::State& s) { udp(s, 0); }
void BM_UdpPaced(benchmark::State& s) { udp(s, static_cast<double>(s.range(0))); }

// The clocked audio thread of --audio none; after each block it notes whether the block applied a command
// of the OSC queue (one was waiting at its start) and when the block ended.
struct Clocked {
  versor::audio::Engine& engine;
  std::atomic<bool> running{true};
  std::atomic<std::int64_t> applied_at{0};  // steady-clock ns at the end of the last block that applied one
  std::atomic<std::int64_t> started_at{0};  // and at its start (when the engine drained its queue)
  std::thread thread;
  explicit Clocked(versor::audio::Engine& e) : engine(e) {
    thread = std::thread([this] {
      // real-time priority where granted, as --audio none's thread asks
      sched_param sp{};
      sp.sched_priority = std::max(1, sched_get_priority_max(SCHED_FIFO) - 10);
      (void)pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
      const int b = engine.config().block_size, n = engine.output_channels();
      std::vector<float> storage(static_cast<std::size_t>(n * b));
      std::vector<float*> out;
      for (int c = 0; c < n; ++c) out.push_back(storage.data() + static_cast<std::size_t>(c * b));
      const auto period =
          std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double>(b / engine.config().sample_rate));
      auto deadline = Steady::now() + period;
      while (running.load(std::memory_order_relaxed)) {
        {
          versor::audio::rt::AudioCallbackScope scope;
          const auto start = Steady::now().time_since_epoch().count();
          const bool waiting = engine.command_queue(1).peek() != nullptr;
          engine.process(out.data(), b);
          if (waiting) {
            started_at.store(start, std::memory_order_relaxed);
            applied_at.store(Steady::now().time_since_epoch().count(), std::memory_order_release);
          }
        }
        std::this_thread::sleep_until(deadline);
        deadline += period;
      }
    });
  }
  ~Clocked() {
    running = false;
    thread.join();
  }
};

void BM_UntimedLatency(benchmark::State& state) {
  Rig rig;
  ServerOptions o;
  o.port = 0;
  Server server(o, *rig.dispatcher, rig.outbox, rig.shared);
  server.start();
  Clocked audio(rig.session->engine());
  Sender sender(server.port());
  std::mt19937 random(1);
  const double block_s = rig.session->engine().config().block_size / rig.session->engine().config().sample_rate;
  std::vector<double> seen, drained, queued;
  int k = 0;
  for (auto _ : state) {
    // a random phase against the audio thread's blocks
    std::this_thread::sleep_for(std::chrono::duration<double>(std::uniform_real_distribution<>(0, block_s)(random)));
    const std::string packet = Writer("/voice/tone/frequency").f(k++ % 2 ? 330.0f : 440.0f).bytes();
    const auto before = audio.applied_at.load();
    const auto t0 = Steady::now();
    sender.send(packet, 1);
    // when the OSC thread has put it on the engine's queue (or the audio thread already took it)
    while (rig.session->engine().command_queue(1).peek() == nullptr && audio.applied_at.load() == before)
      std::this_thread::yield();
    queued.push_back(std::chrono::duration<double>(Steady::now() - t0).count());
    while (audio.applied_at.load(std::memory_order_acquire) == before) std::this_thread::yield();
    const double s = static_cast<double>(audio.applied_at.load() - t0.time_since_epoch().count()) * 1e-9;
    seen.push_back(s);
    // the start of the block that took it: the design's part (at most a block period after its arrival,
    // the OSC thread being prompt) without the block's own rendering
    drained.push_back(static_cast<double>(audio.started_at.load() - t0.time_since_epoch().count()) * 1e-9);
    state.SetIterationTime(s);
    Command c;
    while (rig.queue.try_dequeue(c)) {
    }
  }
  std::sort(seen.begin(), seen.end());
  state.counters["median_ms"] = seen[seen.size() / 2] * 1e3;
  state.counters["max_ms"] = seen.back() * 1e3;
  state.counters["block_ms"] = block_s * 1e3;
  state.counters["within_a_block"] =
      static_cast<double>(std::count_if(seen.begin(), seen.end(), [&](double x) { return x <= block_s; })) /
      static_cast<double>(seen.size());
  std::sort(drained.begin(), drained.end());
  std::sort(queued.begin(), queued.end());
  state.counters["queued_max_ms"] = queued.back() * 1e3;  // the OSC thread's part: from the send to the queue
  state.counters["drained_max_ms"] = drained.back() * 1e3;
  state.counters["drained_within"] =
      static_cast<double>(std::count_if(drained.begin(), drained.end(), [&](double x) { return x <= block_s; })) /
      static_cast<double>(drained.size());
}

BENCHMARK(BM_SceneParameter);
BENCHMARK(BM_VoiceParameter);
BENCHMARK(BM_Pose);
BENCHMARK(BM_Pattern);
BENCHMARK(BM_UnknownAddress);
BENCHMARK(BM_TimedBundle);
BENCHMARK(BM_UdpFlood)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_UdpPaced)->Arg(150000)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_UntimedLatency)->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(300);

}  // namespace

// --summary: messages per second on one core (CPU time) against the 100,000 the server must take; over
// the loopback socket; and the untimed latency against one block.
int main(int argc, char** argv) {
  return versor::bench::run(argc, argv, [](const versor::bench::Medians& m) {
    std::printf("\n%-20s %16s %10s\n", "messages", "per s (CPU)", "≥ 100,000");
    for (const char* name :
         {"BM_SceneParameter", "BM_VoiceParameter", "BM_Pose", "BM_Pattern", "BM_UnknownAddress", "BM_TimedBundle"}) {
      const double ns = m.cpu(name);
      if (ns <= 0) continue;
      const double rate = 1000.0 / ns * 1e9;  // 1000 messages per iteration
      std::printf("%-20s %16.0f %10s\n", name + 3, rate, rate >= 1e5 ? "yes" : "NO");
    }
    std::printf("\n%-20s %14s %10s %12s %12s %10s\n", "UDP loopback", "received/s", "≥ 100,000", "kernel drops",
                "unaccounted", "per call");
    for (const char* name : {"BM_UdpFlood", "BM_UdpPaced"}) {
      const double rate = m.counter(name, "received_per_s");
      if (rate < 0) continue;
      std::printf("%-20s %14.0f %10s %12.0f %12.0f %10.1f\n", name + 3, rate, rate >= 1e5 ? "yes" : "NO",
                  m.counter(name, "kernel_drops"), m.counter(name, "unaccounted"), m.counter(name, "per_batch"));
    }
    if (const double med = m.counter("BM_UntimedLatency", "median_ms"); med >= 0)
      std::printf("\nuntimed latency: median %.2f ms, max %.2f ms, %.0f%% within one block (%.2f ms)\n", med,
                  m.counter("BM_UntimedLatency", "max_ms"), 100 * m.counter("BM_UntimedLatency", "within_a_block"),
                  m.counter("BM_UntimedLatency", "block_ms"));
    if (const double d = m.counter("BM_UntimedLatency", "drained_max_ms"); d >= 0)
      std::printf("the block that took it started within %.2f ms at most, %.1f%% within one block; on the engine's "
                  "queue within %.2f ms at most\n",
                  d, 100 * m.counter("BM_UntimedLatency", "drained_within"), m.counter("BM_UntimedLatency", "queued_max_ms"));
  });
}
