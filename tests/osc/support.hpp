// What the osc tests share: a Session on the test patch with its Dispatcher on a fixed clock (rig.hpp),
// the replies decoded, and OSC packets written by hand.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>
#include <versor/osc/packet.hpp>

#include "rig.hpp"

namespace versor::osc::test {

// A reply, decoded: its address and arguments as text and numbers.
struct Reply {
  std::string address;
  std::vector<std::string> strings;
  std::vector<double> numbers;
};

struct Collect : Sink {
  std::vector<Reply> replies;
  std::vector<Fault> faults;
  void message(const Message& m) override {
    Reply r;
    r.address = m.address;
    for (const Arg& a : m.args) {
      if (a.type == 's')
        r.strings.emplace_back(a.text);
      else
        r.numbers.push_back(a.number);
    }
    replies.push_back(std::move(r));
  }
  void fault(const Fault& f) override { faults.push_back(f); }
};

struct Rig : SessionRig {
  using SessionRig::SessionRig;
  void send(const std::string& bytes, Peer from = 0) {
    dispatcher->packet({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, from);
  }
  // Every reply since the last call.
  std::vector<Reply> replies() {
    std::vector<Outbox::Packet> packets;
    outbox.take(packets);
    Collect c;
    for (const auto& p : packets)
      if (!p.stream) decode({reinterpret_cast<const std::uint8_t*>(p.bytes.data()), p.bytes.size()}, {}, c);
    return c.replies;
  }
  // Steps frames (no audio) until nothing is in flight (a reload, an edit), at most `frames`.
  void settle(int frames = 600) {
    for (int k = 0; k < frames; ++k) {
      session->frame(session->frame_end(session->frames()));
      if (!session->busy() && k > 2) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
};

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace versor::osc::test
