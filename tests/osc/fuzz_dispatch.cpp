// libFuzzer: raw packets through the whole way in — decoded, matched and validated by a Dispatcher against
// the address space of a Session built from tests/osc/patches/tone.toml, then the commands it queued
// applied to the Scene in a frame (Session::frame). Every byte string must end in messages accepted or
// rejected (received = accepted + rejected after every input), never a crash, a hang, a read out of
// bounds or a parameter that is not finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rig.hpp"

namespace {
using versor::osc::Outbox;
using Rig = versor::osc::test::SessionRig;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Rig rig;  // one Session for the run: its state carries from input to input, as a live one's does
  rig.dispatcher->packet({data, size}, 0);
  rig.dispatcher->pump(rig.session->next_start());
  rig.session->frame(rig.session->frame_end(rig.session->frames()));
  std::vector<Outbox::Packet> out;
  rig.outbox.take(out);
  versor::audio::Command a;
  while (rig.session->engine().command_queue(1).try_dequeue(a)) {
  }
  const auto& c = rig.dispatcher->counters();
  if (c.received.load() != c.accepted.load() + c.rejected.load()) __builtin_trap();
  const auto& params = rig.session->scene().params();
  for (int i = 0; i < params.size(); ++i)
    if (!std::isfinite(params.get(i))) __builtin_trap();
  return 0;
}
