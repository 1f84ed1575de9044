// A Session on a patch with its Dispatcher on a fixed clock (sample 0 is the timetag `origin`), wired as
// the server wires them (the dispatcher follows each new address space). Without GoogleTest, so that the
// tests (support.hpp), the libFuzzer target (fuzz_dispatch.cpp, which cannot link it) and bench/osc share it.
//
//     versor::osc::test::SessionRig rig(patch);          // queue of 2^14 commands, origin 3900000000 s
//     rig.dispatcher->packet(bytes, 0);
#pragma once

#include <memory>
#include <string>
#include <versor/osc/dispatcher.hpp>
#include <versor/osc/session.hpp>

namespace versor::osc::test {

inline const std::string tone_patch = std::string(VERSOR_OSC_TEST_DIR) + "/patches/tone.toml";
inline constexpr Timetag origin = (Timetag{3900000000u} << 32);

struct SessionRig {
  RenderQueue queue;
  Outbox outbox;
  Shared shared;
  std::unique_ptr<Session> session;
  std::unique_ptr<Dispatcher> dispatcher;
  explicit SessionRig(const std::string& patch = tone_patch, int queue_capacity = 1 << 14, Timetag at = origin)
      : queue(queue_capacity) {
    session = std::make_unique<Session>(SessionOptions{.patch = patch, .watch = false}, queue, outbox, shared);
    dispatcher =
        std::make_unique<Dispatcher>(session->engine(), 1, queue, outbox, shared, AudioClock::fixed(at, 48000));
    dispatcher->set_space(session->space());
    session->on_space = [this](std::shared_ptr<const AddressSpace> s) { dispatcher->set_space(std::move(s)); };
  }
};

}  // namespace versor::osc::test
