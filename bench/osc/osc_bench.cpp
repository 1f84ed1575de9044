// The dispatcher's rate on one core: packets decoded (liblo), matched against the address space,
// validated and queued for the render thread (and, for a voice's parameter, the engine), the queues
// drained between batches as the render and audio threads would. items_per_second is messages per second.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <versor/osc/dispatcher.hpp>
#include <versor/osc/session.hpp>

#include "../common/summary.hpp"

namespace {

using namespace versor::osc;

struct Rig {
  RenderQueue queue{1 << 16};
  Outbox outbox;
  Shared shared;
  std::unique_ptr<Session> session;
  std::unique_ptr<Dispatcher> dispatcher;
  Rig() {
    session = std::make_unique<Session>(
        SessionOptions{.patch = std::string(VERSOR_SOURCE_DIR) + "/tests/osc/patches/tone.toml", .watch = false}, queue,
        outbox, shared);
    dispatcher = std::make_unique<Dispatcher>(session->engine(), 1, queue, outbox, shared,
                                              AudioClock::fixed(Timetag{1} << 32, 48000));
    dispatcher->set_space(session->space());
  }
  void drain() {
    Command c;
    while (queue.try_pop(c)) benchmark::DoNotOptimize(c.v[0]);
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

BENCHMARK(BM_SceneParameter);
BENCHMARK(BM_VoiceParameter);
BENCHMARK(BM_Pose);
BENCHMARK(BM_Pattern);
BENCHMARK(BM_UnknownAddress);
BENCHMARK(BM_TimedBundle);

}  // namespace

// --summary: messages per second on one core (CPU time) against the 100,000 the server must take.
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
  });
}
