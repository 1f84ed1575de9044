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

}  // namespace
