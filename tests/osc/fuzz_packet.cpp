// libFuzzer: raw packets to the decoder (bundles walked, messages decoded by liblo); every byte string
// must end in messages or faults, never a crash, a hang or a read out of bounds. Each message decoded is
// written again (Writer) and decoded once more, which must give the same address.
#include <cstddef>
#include <cstdint>
#include <string>
#include <versor/osc/packet.hpp>

namespace {
struct Check : versor::osc::Sink {
  int depth = 0;
  void message(const versor::osc::Message& m) override {
    if (depth > 0) return;
    versor::osc::Writer w{std::string(m.address)};
    for (const auto& a : m.args) {
      if (a.type == 's' || a.type == 'S')
        w.s(a.text);
      else
        w.d(a.number);
    }
    const std::string again = w.bytes();
    struct Same : versor::osc::Sink {
      std::string_view address;
      void message(const versor::osc::Message& n) override {
        if (n.address != address) __builtin_trap();
      }
      void fault(const versor::osc::Fault&) override {}
    } same;
    same.address = m.address;
    ++depth;
    versor::osc::decode({reinterpret_cast<const std::uint8_t*>(again.data()), again.size()}, {}, same);
    --depth;
  }
  void fault(const versor::osc::Fault& f) override {
    if (f.detail.empty()) __builtin_trap();  // every fault says what is wrong
  }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Check c;
  versor::osc::decode({data, size}, {}, c);
  return 0;
}
