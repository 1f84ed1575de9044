// Timetags on the audio clock, offline: the dispatcher and the engine driven on the offline renderer's
// clock (sample 0 is the timetag `origin`). A timetagged frequency change sounds from its exact sample —
// the output is byte for byte the one where the same change was given to the engine directly at that
// sample, and differs from the ones a sample earlier or later; a late bundle is applied at the start of the
// next block (and counted); an untimed message at the start of the next block, within one block of its
// arrival.
#include <versor/audio/offline.hpp>

#include "support.hpp"

namespace {

using namespace versor::osc;
using namespace versor::osc::test;
namespace va = versor::audio;

constexpr int block = 256;

// Renders `blocks` blocks; before block `at_block` (and after the frames before it), `before` runs.
std::vector<float> render(Rig& rig, int blocks, int at_block, const std::function<void()>& before) {
  va::Engine& e = rig.session->engine();
  va::OfflineRenderer r(e, rig.session->scene().fps());
  std::vector<float> out;
  for (int b = 0; b < blocks; ++b) {
    if (b == at_block) before();
    rig.dispatcher->pump(e.now());
    r.render(
        block, [&](std::int64_t, std::int64_t end) { rig.session->frame(end); },
        [&](const float* const* o, int n) { out.insert(out.end(), o[0], o[0] + n); });
  }
  return out;
}

std::uint32_t tone_id(Rig& rig) {
  return rig.session->space()->operator[](rig.session->space()->find("/voice/tone/frequency")).source;
}

// The reference: the change given to the engine itself, at sample n.
std::vector<float> reference(std::int64_t n, int at_block = 0) {
  Rig rig;
  const std::uint32_t id = tone_id(rig);
  return render(rig, 40, at_block, [&] {
    ASSERT_TRUE(
        rig.session->engine().command_queue(1).try_enqueue(va::Command::set(id, n, va::VoiceParam::frequency, 880.0f)));
  });
}

TEST(Timing, ATimetaggedChangeLandsOnItsExactSample) {
  const std::int64_t n = 5000;  // inside block 19, frame 6
  Rig rig;
  const auto clock = AudioClock::fixed(origin, 48000);
  const std::string b = [&] {
    const std::string m = Writer("/voice/tone/frequency").f(880).bytes();
    return bundle(clock.timetag(n), std::span(&m, 1));
  }();
  const auto osc = render(rig, 40, 0, [&] { rig.send(b); });
  EXPECT_EQ(rig.dispatcher->counters().accepted.load(), 1u);
  EXPECT_EQ(rig.dispatcher->counters().late.load(), 0u);
  EXPECT_EQ(osc, reference(n));  // 0 samples of error
  EXPECT_NE(osc, reference(n - 1));
  EXPECT_NE(osc, reference(n + 1));
  // the Scene agrees, and its bridge did not send the change again
  const int i = *rig.session->scene().params().find("tone.frequency");
  EXPECT_EQ(rig.session->scene().params().get(i), 880);
}

TEST(Timing, TheTimetagToSampleMapIsExactBothWays) {
  const auto clock = AudioClock::fixed(origin, 48000);
  for (std::int64_t n : {0LL, 1LL, 47999LL, 48000LL, 123456789LL, -5LL}) EXPECT_EQ(clock.sample(clock.timetag(n)), n);
  // one second is 2³² units: sample 48000
  EXPECT_EQ(clock.sample(origin + (Timetag{1} << 32)), 48000);
  // half a sample (2³²/96000 units) rounds up; a little less rounds down
  EXPECT_EQ(clock.sample(origin + 44740), 1);
  EXPECT_EQ(clock.sample(origin + 44739), 0);
}

TEST(Timing, ALateBundleIsAppliedAtTheNextBlockAndCounted) {
  Rig rig;
  const auto clock = AudioClock::fixed(origin, 48000);
  const std::string m = Writer("/voice/tone/frequency").f(880).bytes();
  const std::string b = bundle(clock.timetag(100), std::span(&m, 1));  // sample 100, long gone by block 10
  const auto osc = render(rig, 40, 10, [&] { rig.send(b); });
  EXPECT_EQ(rig.dispatcher->counters().late.load(), 1u);
  EXPECT_EQ(osc, reference(10 * block, 10));
}

TEST(Timing, AnUntimedChangeIsHeardFromTheNextBlock) {
  Rig rig;
  const auto osc = render(rig, 40, 12, [&] { rig.send(Writer("/voice/tone/frequency").f(880).bytes()); });
  EXPECT_EQ(osc, reference(12 * block, 12));  // arrival before block 12: heard from its first sample
}

TEST(Timing, ALiveClockFollowsTheEngine) {
  // blocks of 256 at 48 kHz seen at their wall times: the clock maps each wall time to the next block's start
  auto clock = AudioClock::live(48000);
  const Timetag w0 = origin;
  const auto wall = [&](std::int64_t samples) { return w0 + static_cast<Timetag>((samples << 32) / 48000); };
  for (int k = 0; k < 100; ++k) clock.observe((k + 1) * 256, wall(k * 256));
  EXPECT_NEAR(static_cast<double>(clock.sample(wall(100 * 256))), 101 * 256, 2);
}

}  // namespace

// A timetag far ahead waits in memory, so only so many may wait: past Limits::max_waiting a timed
// message is refused (queue_full, counted as rejected), and one due now is still taken.
TEST(Timing, TimedCommandsWaitingAreBounded) {
  Rig rig;
  const auto clock = AudioClock::fixed(origin, 48000);
  const std::size_t limit = Limits{}.max_waiting;
  const std::string m = Writer("/voice/tone/gain_db").f(-20).bytes();
  const std::string far = bundle(clock.timetag(48000LL * 3600), std::span(&m, 1));  // an hour ahead
  for (std::size_t k = 0; k < limit + 10; ++k) {
    rig.send(far);
    if (k % 4096 == 4095) {
      rig.session->frame(rig.session->frame_end(rig.session->frames()));  // the render thread takes its share
      (void)rig.replies();
    }
  }
  rig.session->frame(rig.session->frame_end(rig.session->frames()));
  EXPECT_EQ(rig.dispatcher->waiting(), limit);
  EXPECT_EQ(rig.shared.held.load(), limit);
  EXPECT_EQ(rig.dispatcher->counters().accepted.load(), limit);
  EXPECT_EQ(rig.dispatcher->counters().rejected.load(), 10u);
  const auto r = rig.replies();
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.back().address, "/fail");
  ASSERT_GE(r.back().strings.size(), 2u);
  EXPECT_EQ(r.back().strings[1].rfind("queue_full", 0), 0u) << r.back().strings[1];
  rig.send(Writer("/voice/tone/gain_db").f(-30).bytes());  // untimed: not held back
  EXPECT_EQ(rig.dispatcher->counters().accepted.load(), limit + 1);
}
