// OSC packets decoded (OSC 1.0 and 1.1): a message is an address, a type-tag string and its arguments;
// a bundle is "#bundle", a 64-bit NTP timetag (seconds since 1900 in the high 32 bits, 2⁻³² s in the
// low) and size-prefixed elements, each a message or a bundle. Messages are decoded by liblo
// (lo_message_deserialise); bundles are walked here, so that their timetags are ours and their nesting
// is bounded. Every fault is reported with its reason and where it is; nothing is thrown.
//
//     struct Print : versor::osc::Sink {
//       void message(const versor::osc::Message& m) override { std::cout << m.address << '\n'; }
//       void fault(const versor::osc::Fault& f) override { std::cout << f.detail << '\n'; }
//     } print;
//     versor::osc::decode(bytes, {}, print);
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace versor::osc {

// Why something was refused; each is counted (docs/osc.md lists them).
enum class Reason : std::uint8_t {
  malformed,        // not an OSC packet, or a message liblo cannot decode (bad padding, sizes, strings)
  truncated,        // a bundle element runs past the packet's end
  type_tags,        // missing type tags, or a type liblo does not know
  too_large,        // a string, blob or argument list beyond the limits
  too_deep,         // bundles nested deeper than the limit
  unknown_address,  // no node at that address (or the pattern matches none)
  wrong_types,      // the arguments' types are not what the node expects
  out_of_range,     // a value outside the node's range
  not_finite,       // NaN or infinity
  refused,          // the command itself failed (a patch with errors, a path outside the patch folder, ...)
  stale,            // the address space changed (a reload) between validation and application
  queue_full,       // the render or audio queue had no room
  not_allowed,      // the sender is not on the allow-list (nothing is sent back)
  count
};
inline constexpr int reason_count = static_cast<int>(Reason::count);
[[nodiscard]] std::string_view reason_name(Reason r) noexcept;

// NTP time: the high 32 bits seconds since 1900-01-01, the low 32 bits the fraction.
using Timetag = std::uint64_t;
inline constexpr Timetag immediately = 1;  // OSC's "now"

// One argument: `type` is its OSC type tag; numbers (i h f d t c and T F as 1/0) in `number` and, for
// the integer types, exactly in `integer`; s S in `text`; b in `blob`. Views stay valid during the
// Sink's call only.
struct Arg {
  char type = 0;
  double number = 0;
  std::int64_t integer = 0;
  std::string_view text;
  std::span<const std::uint8_t> blob;
  [[nodiscard]] bool is_number() const noexcept {
    return type == 'i' || type == 'h' || type == 'f' || type == 'd' || type == 't' || type == 'c';
  }
};

struct Message {
  std::string_view address;
  std::string_view types;  // without the leading ','
  std::span<const Arg> args;
  Timetag time = immediately;  // the enclosing bundle's timetag (the innermost one not "immediately")
  int depth = 0;               // bundles around it
};

struct Fault {
  Reason reason = Reason::malformed;
  std::string_view address;  // the message's, when it was readable; else empty
  std::string detail;        // what is wrong and where ("element 2 of the bundle at byte 16: ...")
};

struct Limits {
  int max_depth = 8;              // nested bundles
  std::size_t max_string = 1024;  // bytes of one string argument
  std::size_t max_blob = 16384;   // bytes of one blob
  std::size_t max_args = 64;      // arguments of one message
  std::size_t max_address = 512;  // bytes of an address
  std::size_t max_waiting = 1 << 16;  // timed commands waiting for their samples, and for their frames
  std::size_t max_edits = 1024;       // entity edits and loads waiting while one is being built
};

class Sink {
 public:
  virtual ~Sink() = default;
  virtual void message(const Message& m) = 0;
  virtual void fault(const Fault& f) = 0;
};

// Decodes one packet (a UDP datagram, or one size-prefixed TCP frame), calling the sink for every
// message in order and for every fault. Returns the number of messages delivered.
int decode(std::span<const std::uint8_t> packet, const Limits& limits, Sink& sink);

// A message written for sending: big-endian, every part padded to 4 bytes (OSC 1.0).
//     std::string m = versor::osc::Writer("/status.reply").i(2).f(0.5f).s("ok").bytes();
class Writer {
 public:
  explicit Writer(std::string_view address) : address_(address) {}
  Writer& i(std::int32_t v);
  Writer& h(std::int64_t v);
  Writer& f(float v);
  Writer& d(double v);
  Writer& s(std::string_view v);
  Writer& t(bool v);  // T or F
  [[nodiscard]] std::string bytes() const;

 private:
  std::string address_, types_{","}, args_;
};
// A bundle of already written messages, stamped `time`.
[[nodiscard]] std::string bundle(Timetag time, std::span<const std::string> messages);

}  // namespace versor::osc
