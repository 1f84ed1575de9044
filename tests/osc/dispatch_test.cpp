// The dispatcher: exact addresses and patterns (* ? [..] {..}) against the address space, each argument
// checked (types, finiteness, range) with the reason in a /fail to the sender; the server's own
// /status (its fields in their documented order), /sync (answered once what came before is applied),
// every message accounted for.
#include <versor/audio/offline.hpp>

#include "support.hpp"

namespace {

using namespace versor::osc;
using namespace versor::osc::test;

TEST(Dispatch, AParameterReachesTheSceneAndTheEngine) {
  Rig rig;
  const auto before = rig.session->engine().command_queue(1).size_approx();
  rig.send(Writer("/voice/tone/gain_db").f(-20).bytes());
  EXPECT_EQ(rig.session->engine().command_queue(1).size_approx(), before + 1);  // straight to the engine
  rig.session->frame(rig.session->frame_end(0));
  const auto& s = rig.session->scene();
  EXPECT_EQ(s.params().get(*s.params().find("tone.gain_db")), -20);
  // an integer is a number too
  rig.send(Writer("/voice/tone/frequency").i(220).bytes());
  rig.session->frame(rig.session->frame_end(1));
  EXPECT_EQ(s.params().get(*s.params().find("tone.frequency")), 220);
  EXPECT_TRUE(rig.replies().empty());
}

TEST(Dispatch, PatternsReachEveryNodeTheyMatch) {
  Rig rig;
  rig.send(Writer("/voice/*/gain_db").f(-30).bytes());
  rig.send(Writer("/voice/{tone,hum}/glide").f(0.5).bytes());
  rig.send(Writer("/voice/t?ne/fm_index").f(2).bytes());
  rig.send(Writer("/voice/[a-h]um/fm_ratio").f(3).bytes());
  rig.session->frame(rig.session->frame_end(0));
  const auto& p = rig.session->scene().params();
  EXPECT_EQ(p.get(*p.find("tone.gain_db")), -30);
  EXPECT_EQ(p.get(*p.find("hum.gain_db")), -30);
  EXPECT_EQ(p.get(*p.find("tone.glide")), 0.5);
  EXPECT_EQ(p.get(*p.find("hum.glide")), 0.5);
  EXPECT_EQ(p.get(*p.find("tone.fm_index")), 2);
  EXPECT_EQ(p.get(*p.find("hum.fm_index")), 0);
  EXPECT_EQ(p.get(*p.find("hum.fm_ratio")), 3);
  EXPECT_EQ(rig.dispatcher->counters().accepted.load(), 4u);
}

TEST(Dispatch, RefusalsSayWhatIsWrong) {
  Rig rig;
  rig.send(Writer("/voice/tone/frequency").f(30000).bytes());
  rig.send(Writer("/scene/bal/position").f(0).f(0).f(0).bytes());
  rig.send(Writer("/scene/ball/position").f(0).f(0).bytes());
  const auto r = rig.replies();
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].strings[1], "out_of_range: argument 0 of /voice/tone/frequency is 30000, outside [1, 20000] Hz");
  EXPECT_EQ(r[1].strings[1], "unknown_address: no node at /scene/bal/position (nearest: /scene/ball/position)");
  EXPECT_EQ(r[2].strings[1], "wrong_types: /scene/ball/position expects ,fff, got ,ff");
  EXPECT_EQ(rig.dispatcher->counters().by_reason[static_cast<int>(Reason::out_of_range)].load(), 1u);
}

TEST(Dispatch, StatusRepliesWithItsFieldsInOrder) {
  Rig rig;
  rig.send(Writer("/nowhere").bytes());
  rig.send(Writer("/status").bytes());
  auto r = rig.replies();
  ASSERT_EQ(r.size(), 2u);
  ASSERT_EQ(r[1].address, "/status.reply");
  const auto& n = r[1].numbers;
  ASSERT_EQ(n.size(), 14u);
  EXPECT_EQ(n[0], 2);      // voices
  EXPECT_EQ(n[1], 2);      // entities (the listener not counted)
  EXPECT_EQ(n[6], 48000);  // sample rate
  EXPECT_EQ(n[7], 2);      // messages received (this /status included)
  EXPECT_EQ(n[8], 1);      // rejected
  EXPECT_EQ(n[11], 1);     // the address space's version
  EXPECT_EQ(n[12], 0);     // accepted, then refused as stale: none without a reload
  EXPECT_EQ(n[13], 0);     // overruns: no audio clock here
}

TEST(Dispatch, SyncIsAnsweredOnceWhatCameBeforeIsApplied) {
  Rig rig;
  rig.send(Writer("/scene/ball/position").f(1).f(2).f(-3).bytes());
  rig.send(Writer("/sync").i(42).bytes());
  EXPECT_TRUE(rig.replies().empty());  // nothing applied yet: the render thread has not run
  // the engine's clock must pass the next block too: render one
  versor::audio::OfflineRenderer r(rig.session->engine(), rig.session->scene().fps());
  r.render(
      256, [&](std::int64_t, std::int64_t end) { rig.session->frame(end); }, [](const float* const*, int) {});
  rig.session->frame(rig.session->frame_end(rig.session->frames()));
  const auto replies = rig.replies();
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].address, "/synced");
  EXPECT_EQ(replies[0].numbers, std::vector<double>{42});
  const auto& e = rig.session->scene().entity(*rig.session->scene().find_entity("ball"));
  EXPECT_NEAR(e.placement.position[0], 1, 1e-12);
  EXPECT_NEAR(e.placement.position[2], -3, 1e-12);
}

TEST(Dispatch, EveryMessageIsAccountedFor) {
  Rig rig;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    if (k % 10 == 0)
      rig.send(Writer("/voice/tone/frequency").f(1e6f).bytes());  // out of range
    else
      rig.send(Writer("/scene/wheel/color/g").f(static_cast<float>(k % 100) / 100.0f).bytes());
    if (k % 1000 == 999) rig.session->frame(rig.session->frame_end(rig.session->frames()));  // drains the queue
  }
  const auto& c = rig.dispatcher->counters();
  EXPECT_EQ(c.received.load(), static_cast<std::uint64_t>(n));
  EXPECT_EQ(c.rejected.load(), static_cast<std::uint64_t>(n / 10));
  EXPECT_EQ(c.accepted.load(), static_cast<std::uint64_t>(n - n / 10));
  EXPECT_EQ(rig.shared.applied.load(), static_cast<std::uint64_t>(n - n / 10));
}

}  // namespace
