// The audio clock of `versor run --audio none` (clocked_audio.hpp).
#include "clocked_audio.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <versor/audio/rt_guard.hpp>

namespace versor::app {

using Clock = std::chrono::steady_clock;

// P = 5 ms: on time within a period of its due time; late when woken 4 ms late for 2 ms of work; an overrun
// when the work alone takes 6 ms, however early it began.
static_assert(BlockTiming::judge(0, 1'000'000, 5'000'000, 5'000'000) == BlockTiming::Verdict::on_time);
static_assert(BlockTiming::judge(0, 4'000'000, 6'000'000, 5'000'000) == BlockTiming::Verdict::late_wake);
static_assert(BlockTiming::judge(0, 0, 6'000'000, 5'000'000) == BlockTiming::Verdict::overrun);
static_assert(BlockTiming::judge(0, 3'000'000, 9'000'000, 5'000'000) == BlockTiming::Verdict::overrun);

ClockedAudio::ClockedAudio(audio::Engine& engine, Sink sink, osc::Shared& shared)
    : engine_(engine), sink_(std::move(sink)), shared_(shared) {
  const int n = engine.output_channels(), b = engine.config().block_size;
  storage_.assign(static_cast<std::size_t>(n * b), 0.0f);
  for (int c = 0; c < n; ++c) out_.push_back(storage_.data() + static_cast<std::size_t>(c * b));
}

void ClockedAudio::start() {
  running_ = true;
  thread_ = std::thread([this] { loop(); });
}

void ClockedAudio::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void ClockedAudio::loop() {
  // real-time priority where the system grants it (as JACK's and PortAudio's callbacks have): a busy
  // machine then delays the OSC and render threads, not the audio
  sched_param sp{};
  sp.sched_priority = std::max(1, sched_get_priority_max(SCHED_FIFO) - 10);
  realtime_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
  const int b = engine_.config().block_size;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(b / static_cast<double>(engine_.config().sample_rate)));
  const auto ns = [](Clock::duration d) { return std::chrono::duration_cast<std::chrono::nanoseconds>(d).count(); };
  auto due = Clock::now();  // s_k: when block k should start
  while (running_.load(std::memory_order_relaxed)) {
    const auto woke = Clock::now();
    {
      audio::rt::AudioCallbackScope scope;
      engine_.process(out_.data(), b);
      sink_(out_.data(), b);
    }
    const auto done = Clock::now();
    const std::int64_t work = ns(done - woke), late = ns(woke - due);
    if (work > longest_work_ns_.load(std::memory_order_relaxed)) longest_work_ns_.store(work, std::memory_order_relaxed);
    if (late > latest_wake_ns_.load(std::memory_order_relaxed)) latest_wake_ns_.store(late, std::memory_order_relaxed);
    switch (BlockTiming::judge(0, late, late + work, ns(period))) {
      case BlockTiming::Verdict::on_time:
        break;
      case BlockTiming::Verdict::overrun:
        shared_.deadline_misses.fetch_add(1, std::memory_order_relaxed);
        shared_.overruns.fetch_add(1, std::memory_order_relaxed);
        break;
      case BlockTiming::Verdict::late_wake:
        shared_.deadline_misses.fetch_add(1, std::memory_order_relaxed);
        break;
    }
    due += period;
    if (done > due + 10 * period) due = done;  // far behind (a stopped process): start again from now
    std::this_thread::sleep_until(due);
  }
}

}  // namespace versor::app
