// The audio clock of `versor run --audio none`: Engine::process once every block period on a thread of
// its own (real-time priority where the system grants it), as a sound card's callback would be called,
// and a count of the blocks finished after their deadline, each put down to its cause:
//
//   block k is due to start at s_k = s_0 + k·P (P = block / rate) and to be done by d_k = s_k + P;
//   woken at a_k, done at f_k: a miss when f_k > d_k —
//     an overrun when the work itself took longer than a period (f_k − a_k > P: the patch is too heavy),
//     a late wake otherwise (a_k − s_k > P − (f_k − a_k): the system gave the thread the CPU too late).
//
// A performer's question — is my patch too heavy, or is the machine keeping the audio waiting? — is then
// answered by the two counts (`/status.reply`, the stop line), with the longest work and the latest wake.
//
//   ClockedAudio clock(engine, [&](const float* const* out, int n) { tap.push(out, n); }, shared);
//   clock.start();  …  clock.stop();
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>
#include <versor/audio/engine.hpp>
#include <versor/osc/commands.hpp>

namespace versor::app {

// The deadline arithmetic of one block, apart from the thread so that it is tested on its own.
// Times in ns from any origin: due = s_k, woke = a_k, done = f_k, period = P.
struct BlockTiming {
  enum class Verdict { on_time, overrun, late_wake };
  [[nodiscard]] static constexpr Verdict judge(std::int64_t due, std::int64_t woke, std::int64_t done,
                                               std::int64_t period) noexcept {
    if (done - due <= period) return Verdict::on_time;
    return done - woke > period ? Verdict::overrun : Verdict::late_wake;
  }
};

class ClockedAudio {
 public:
  using Sink = std::function<void(const float* const*, int)>;  // called on the audio thread: must not block
  ClockedAudio(audio::Engine& engine, Sink sink, osc::Shared& shared);
  ~ClockedAudio() { stop(); }
  void start();
  void stop();
  [[nodiscard]] bool realtime() const noexcept { return realtime_.load(); }
  // The longest work of a block and the latest wake-up, in µs (read after stop, or any time: relaxed).
  [[nodiscard]] double longest_work_us() const noexcept { return static_cast<double>(longest_work_ns_.load()) * 1e-3; }
  [[nodiscard]] double latest_wake_us() const noexcept { return static_cast<double>(latest_wake_ns_.load()) * 1e-3; }

 private:
  void loop();
  audio::Engine& engine_;
  Sink sink_;
  osc::Shared& shared_;
  std::atomic<bool> realtime_{false}, running_{false};
  std::atomic<std::int64_t> longest_work_ns_{0}, latest_wake_ns_{0};
  std::vector<float> storage_;
  std::vector<float*> out_;
  std::thread thread_;
};

}  // namespace versor::app
