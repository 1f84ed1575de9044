// The device server's vocabulary and the hub: /mx moves the listener right in its own axes (and after a
// quarter turn, "right" is the turned frame's), eased with [osc] nav_smooth; /tx … spin about its axes;
// /halt and /home; /handshake answered with the address space to the registering peer only, every node
// with its ranges; /handshake/bye.
#include <cmath>
#include <numbers>
#include <versor/osc/devices.hpp>

#include "support.hpp"

namespace {

using namespace versor::osc;
using namespace versor::osc::test;
namespace vs = versor::scene;

void frames(Rig& rig, int n) {
  for (int k = 0; k < n; ++k) rig.session->frame(rig.session->frame_end(rig.session->frames()));
}

TEST(Navigation, MxMovesTheListenerRightEased) {
  Rig rig;
  const auto& s = rig.session->scene();
  rig.send(Writer("/mx").f(0.5f).bytes());
  frames(rig, 1);
  // after one frame the velocity has eased a fraction 1 − e^(−dt/τ) of the way (τ = 0.1 s, dt = 1/fps)
  const double k = 1 - std::exp(-1 / (s.fps() * 0.1));
  EXPECT_NEAR(s.move_velocity(0)[0], 0.5 * k, 1e-9);
  frames(rig, 120);
  EXPECT_NEAR(s.move_velocity(0)[0], 0.5, 1e-6);
  EXPECT_NEAR(s.move_velocity(0)[1], 0, 1e-9);
  EXPECT_NEAR(s.move_velocity(0)[2], 0, 1e-9);
  EXPECT_GT(s.listener().placement.position[0], 0.5);  // it went right
  rig.send(Writer("/get").s("/mx").bytes());
  frames(rig, 1);
  const auto r = rig.replies();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].numbers[0], 0.5, 1e-6);
  // /halt: at rest at once, where it is
  const double x = s.listener().placement.position[0];
  rig.send(Writer("/halt").bytes());
  frames(rig, 10);
  EXPECT_EQ(s.move_velocity(0)[0], 0);
  EXPECT_NEAR(s.listener().placement.position[0], x, 0.5 / s.fps() + 1e-9);
  // /home: back to the start
  rig.send(Writer("/home").bytes());
  frames(rig, 2);
  EXPECT_NEAR(s.listener().placement.position[0], 0, 1e-9);
}

TEST(Navigation, ForwardFollowsTheTurn) {
  Rig rig;
  const auto& s = rig.session->scene();
  // a quarter turn to the left about up (the right-hand rule about +y), then forward: −x of the world
  rig.send(Writer("/ty").f(1).bytes());
  frames(rig, 1);
  const double t = std::numbers::pi / 2;
  while (true) {
    const auto r = s.listener().placement.rotation;
    // the forward axis −z turned: its x part is −sin θ
    const versor::cga::Vec f = versor::cga::Vec(0, 0, -1).spin(r);
    if (f[0] <= -std::sin(t) + 0.02 || s.frame() > 2000) break;
    frames(rig, 1);
  }
  rig.send(Writer("/ty").f(0).bytes());
  rig.send(Writer("/mz").f(1).bytes());
  frames(rig, 200);
  const versor::cga::Vec v = s.move_velocity(0);
  EXPECT_LT(v[0], -0.9);  // forward is now the world's −x (to the old left)
  EXPECT_NEAR(v[2], 0, 0.2);
}

TEST(Hub, AHandshakeAnswersTheAddressSpaceToThatPeerWithItsRanges) {
  Rig rig;
  std::vector<std::tuple<Peer, bool, int>> calls;
  rig.dispatcher->on_notify = [&](Peer p, bool on, int port) {
    calls.emplace_back(p, on, port);
    return true;
  };
  rig.send(Writer("/handshake").s("tablet").i(9123).bytes(), 3);
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0], std::make_tuple(Peer{3}, true, 9123));
  std::vector<Outbox::Packet> packets;
  rig.outbox.take(packets);
  EXPECT_TRUE(packets.empty());  // the listing is the render thread's (it reads the values)
  // the values as the node reads them now: the listing is written before the frame's step
  std::vector<Value> now;
  for (const Node& n : rig.session->space()->nodes()) now.push_back(rig.session->space()->read(n, rig.session->scene()));
  rig.session->frame(rig.session->frame_end(rig.session->frames()));
  rig.outbox.take(packets);
  ASSERT_FALSE(packets.empty());
  Collect c;
  for (const auto& p : packets) {
    EXPECT_TRUE(p.stream);  // through the subscription, to its port
    EXPECT_EQ(p.peer, 3);   // and to that peer only
    EXPECT_LE(p.bytes.size(), 8192u);
    decode({reinterpret_cast<const std::uint8_t*>(p.bytes.data()), p.bytes.size()}, {}, c);
  }
  const auto& space = *rig.session->space();
  ASSERT_EQ(c.replies[0].address, "/handshake.reply");
  EXPECT_EQ(c.replies[0].strings[0], "versor");
  EXPECT_EQ(c.replies[0].numbers[1], space.size());
  ASSERT_EQ(c.replies.size(), static_cast<std::size_t>(space.size()) + 1);
  for (std::size_t k = 1; k < c.replies.size(); ++k) {
    const Node& n = space[static_cast<int>(k - 1)];
    EXPECT_EQ(c.replies[k].strings[0], n.address);
    const auto& got = c.replies[k].numbers;
    // n, the n ranges, then the value as the node read it when the listing was written
    const Value& v = now[k - 1];
    ASSERT_EQ(got.size(), 1 + 2 * n.ranges.size() + v.numbers.size()) << n.address;
    EXPECT_EQ(got[0], static_cast<double>(n.ranges.size())) << n.address;
    for (std::size_t i = 0; i < n.ranges.size(); ++i) {
      EXPECT_EQ(got[1 + 2 * i], static_cast<float>(n.ranges[i].first)) << n.address;
      EXPECT_EQ(got[2 + 2 * i], static_cast<float>(n.ranges[i].second)) << n.address;
    }
    for (std::size_t i = 0; i < v.numbers.size(); ++i)
      EXPECT_EQ(got[1 + 2 * n.ranges.size() + i], static_cast<float>(v.numbers[i])) << n.address;
    if (n.value_types.find('s') != std::string::npos) {
      EXPECT_EQ(c.replies[k].strings.back(), v.text) << n.address;
    }
  }
  // a value the patch gives, known without the space: the tone's frequency (tone.toml: 440 Hz)
  bool seen = false;
  for (const auto& r : c.replies) {
    if (r.strings.empty() || r.strings[0] != "/voice/tone/frequency") continue;
    seen = true;
    EXPECT_EQ(r.numbers.back(), 440.0);
  }
  EXPECT_TRUE(seen);
  rig.send(Writer("/handshake/bye").bytes(), 3);
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[1], std::make_tuple(Peer{3}, false, 0));
  rig.send(Writer("/handshake").s("tablet").i(0).bytes(), 3);  // a port out of range
  const auto r = rig.replies();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].strings[1].rfind("out_of_range", 0), 0u) << r[0].strings[1];
}

}  // namespace
