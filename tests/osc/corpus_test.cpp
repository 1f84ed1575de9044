// The corpus of bad packets (tests/osc/bad_packets, written by make.py there): each one is refused with the
// reason reasons.txt gives, answered by one /fail to its sender, counted, and nothing is queued; a good
// packet after them all is still applied.
#include <sstream>

#include "support.hpp"

namespace {

using namespace versor::osc;
using namespace versor::osc::test;

TEST(Corpus, EveryBadPacketGivesItsReason) {
  Rig rig;
  std::istringstream list(read_file(std::string(VERSOR_OSC_TEST_DIR) + "/bad_packets/reasons.txt"));
  std::string line;
  int cases = 0;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string file, reason;
    fields >> file >> reason;
    const std::string bytes = read_file(std::string(VERSOR_OSC_TEST_DIR) + "/bad_packets/" + file);
    ASSERT_FALSE(bytes.empty()) << file;
    const auto rejected = rig.dispatcher->counters().rejected.load();
    rig.send(bytes);
    EXPECT_EQ(rig.dispatcher->counters().rejected.load(), rejected + 1) << file;
    const auto replies = rig.replies();
    ASSERT_EQ(replies.size(), 1u) << file;
    EXPECT_EQ(replies[0].address, "/fail") << file;
    ASSERT_EQ(replies[0].strings.size(), 2u) << file;
    EXPECT_EQ(replies[0].strings[1].substr(0, reason.size() + 1), reason + ":")
        << file << ": " << replies[0].strings[1];
    ++cases;
  }
  EXPECT_GE(cases, 20);
  EXPECT_EQ(rig.queue.size_approx(), 0u);  // nothing refused reached the render thread
  const auto& c = rig.dispatcher->counters();
  EXPECT_EQ(c.received.load(), c.accepted.load() + c.rejected.load());
  rig.send(Writer("/voice/tone/frequency").f(550).bytes());
  EXPECT_EQ(rig.queue.size_approx(), 1u);
}

// The same corpus the whole way in: each bad packet dispatched, then a frame of the Session stepped (what
// was queued applied to the Scene, as fuzz_dispatch.cpp does): no parameter moves, nothing reaches the
// engine, and the good packet after them does.
TEST(Corpus, NoBadPacketReachesTheScene) {
  Rig rig;
  const auto step = [&] { rig.session->frame(rig.session->frame_end(rig.session->frames())); };
  step();
  const auto& params = rig.session->scene().params();
  std::vector<double> before;
  for (int i = 0; i < params.size(); ++i) before.push_back(params.get(i));
  std::istringstream list(read_file(std::string(VERSOR_OSC_TEST_DIR) + "/bad_packets/reasons.txt"));
  std::string line;
  versor::audio::Command a;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string file;
    fields >> file;
    rig.send(read_file(std::string(VERSOR_OSC_TEST_DIR) + "/bad_packets/" + file));
    rig.dispatcher->pump(rig.session->next_start() + (1 << 20));
    EXPECT_FALSE(rig.session->engine().command_queue(1).try_dequeue(a)) << file;
    step();
    // (a mapping from a spinning frame's speed moves in its last bits: equal to 1e-9)
    for (int i = 0; i < params.size(); ++i) EXPECT_NEAR(params.get(i), before[static_cast<std::size_t>(i)], 1e-9) << file;
  }
  rig.send(Writer("/voice/tone/frequency").f(550).bytes());
  step();
  EXPECT_EQ(params.get(*params.find("tone.frequency")), 550.0);
  EXPECT_TRUE(rig.session->engine().command_queue(1).try_dequeue(a));
}

}  // namespace
