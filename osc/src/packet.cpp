// OSC packets (packet.hpp): bundles walked here, messages decoded by liblo.
#include "versor/osc/packet.hpp"

#include <lo/lo.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

namespace versor::osc {
namespace {

std::uint32_t be32(const std::uint8_t* p) noexcept {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}
std::uint64_t be64(const std::uint8_t* p) noexcept { return (std::uint64_t{be32(p)} << 32) | be32(p + 4); }

// liblo's error codes, in words.
Fault liblo_fault(int code, std::string_view address, std::size_t at) {
  Fault f;
  f.address = address;
  f.reason = Reason::malformed;
  const char* what = "cannot be decoded";
  switch (code) {
    case LO_ENOTYPE:
      f.reason = Reason::type_tags, what = "has no type tags (OSC 1.0 asks for ',' and a tag per argument)";
      break;
    case LO_EINVALIDTYPE:
    case LO_EBADTYPE:
      f.reason = Reason::type_tags, what = "has a type tag that is not an OSC type";
      break;
    case LO_EINVALIDPATH:
      what = "has an address that is not a padded string starting with '/'";
      break;
    case LO_ESIZE:
      what = "is not a multiple of 4 bytes, or its arguments do not fit in it";
      break;
    case LO_EINVALIDARG:
      what = "has an argument that does not fit its type (a blob's size, a string's end)";
      break;
    case LO_ETERM:
      what = "has a string without its terminating zero";
      break;
    case LO_EPAD:
      what = "has a string not padded with zeros to 4 bytes";
      break;
    default:
      break;
  }
  f.detail = "the message at byte " + std::to_string(at) + " " + what;
  return f;
}

struct Walker {
  const Limits& limits;
  Sink& sink;
  const std::uint8_t* base;
  int delivered = 0;
  std::vector<Arg> args;
  std::vector<std::uint8_t> copy;  // liblo's deserialiser takes a mutable pointer

  void fault(Reason r, std::string detail, std::string_view address = {}) {
    Fault f;
    f.reason = r;
    f.address = address;
    f.detail = std::move(detail);
    sink.fault(f);
  }

  void element(const std::uint8_t* p, std::size_t n, Timetag time, int depth) {
    const std::size_t at = static_cast<std::size_t>(p - base);
    if (n >= 8 && std::memcmp(p, "#bundle", 8) == 0) return walk_bundle(p, n, time, depth + 1);
    if (n == 0 || p[0] != '/') {
      fault(Reason::malformed, "byte " + std::to_string(at) +
                                   ": neither a message (an address starting with '/') "
                                   "nor a bundle (\"#bundle\")");
      return;
    }
    message(p, n, time, depth, at);
  }

  void walk_bundle(const std::uint8_t* p, std::size_t n, Timetag outer, int depth) {
    const std::size_t at = static_cast<std::size_t>(p - base);
    if (depth > limits.max_depth) {
      fault(Reason::too_deep, "the bundle at byte " + std::to_string(at) + " is nested " + std::to_string(depth) +
                                  " deep (at most " + std::to_string(limits.max_depth) + ")");
      return;
    }
    if (n < 16 || n % 4 != 0) {
      fault(Reason::truncated, "the bundle at byte " + std::to_string(at) + " has " + std::to_string(n) +
                                   " bytes (a bundle is \"#bundle\", an 8-byte timetag, then elements, "
                                   "each a multiple of 4 bytes)");
      return;
    }
    Timetag time = be64(p + 8);
    if (time == immediately) time = outer;  // "now" inside a timed bundle is the bundle's time
    std::size_t off = 16;
    int k = 0;
    while (off < n) {
      if (n - off < 4) {
        fault(Reason::truncated, "element " + std::to_string(k) + " of the bundle at byte " + std::to_string(at) +
                                     ": its size is cut off");
        return;
      }
      const std::uint32_t size = be32(p + off);
      off += 4;
      if (size > n - off || size % 4 != 0) {
        fault(Reason::truncated, "element " + std::to_string(k) + " of the bundle at byte " + std::to_string(at) +
                                     " says " + std::to_string(size) + " bytes, " + std::to_string(n - off) +
                                     " are left" + (size % 4 ? " (and it is not a multiple of 4)" : ""));
        return;
      }
      element(p + off, size, time, depth);
      off += size;
      ++k;
    }
  }

  void message(const std::uint8_t* p, std::size_t n, Timetag time, int depth, std::size_t at) {
    // the address, for the fault's sake, when it is a terminated string within the message
    const void* end = std::memchr(p, 0, n);
    std::string_view address;
    if (end)
      address = {reinterpret_cast<const char*>(p), static_cast<std::size_t>(static_cast<const std::uint8_t*>(end) - p)};
    if (!end || address.size() > limits.max_address) {
      fault(Reason::too_large, "the address at byte " + std::to_string(at) + " is longer than " +
                                   std::to_string(limits.max_address) + " bytes");
      return;
    }
    // the type tags, checked here so that an unknown one is named as such (liblo calls it a bad argument)
    const std::size_t tags_at = (address.size() + 4) & ~std::size_t{3};
    if (tags_at < n && p[tags_at] == ',') {
      const void* tags_end = std::memchr(p + tags_at, 0, n - tags_at);
      const std::size_t count =
          tags_end ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(tags_end) - p) - tags_at : 0;
      for (std::size_t k = 1; k < count; ++k)
        if (!std::strchr("ifsbhdtTFNIcmS", p[tags_at + k])) {
          fault(Reason::type_tags,
                std::string("type tag ") + std::to_string(k) + " is '" + static_cast<char>(p[tags_at + k]) +
                    "', not an OSC 1.0/1.1 type (i f s b h d t T F N I c m S)",
                address);
          return;
        }
    }
    copy.assign(p, p + n);
    int result = 0;
    std::unique_ptr<std::remove_pointer_t<lo_message>, decltype(&lo_message_free)> m(
        lo_message_deserialise(copy.data(), n, &result), &lo_message_free);
    if (!m) {
      sink.fault(liblo_fault(result, address, at));
      return;
    }
    const int argc = lo_message_get_argc(m.get());
    const char* types = lo_message_get_types(m.get());
    if (static_cast<std::size_t>(argc) > limits.max_args) {
      fault(Reason::too_large, std::to_string(argc) + " arguments (at most " + std::to_string(limits.max_args) + ")",
            address);
      return;
    }
    lo_arg** argv = lo_message_get_argv(m.get());
    args.resize(static_cast<std::size_t>(argc));
    for (int k = 0; k < argc; ++k) {
      Arg& a = args[static_cast<std::size_t>(k)];
      a = Arg{};
      a.type = types[k];
      const lo_arg* v = argv[k];
      switch (a.type) {
        case 'i':
          a.integer = v->i, a.number = v->i;
          break;
        case 'h':
          a.integer = v->h, a.number = static_cast<double>(v->h);
          break;
        case 't':
          a.integer = static_cast<std::int64_t>((std::uint64_t{v->t.sec} << 32) | v->t.frac);
          a.number = v->t.sec + v->t.frac / 4294967296.0;
          break;
        case 'c':
          a.integer = static_cast<unsigned char>(v->c), a.number = static_cast<double>(a.integer);
          break;
        case 'f':
          a.number = v->f;
          break;
        case 'd':
          a.number = v->d;
          break;
        case 'T':
          a.integer = 1, a.number = 1;
          break;
        case 'F':
        case 'N':
        case 'I':
          break;
        case 's':
        case 'S':
          a.text = &v->s;
          if (a.text.size() > limits.max_string) {
            fault(Reason::too_large,
                  "argument " + std::to_string(k) + ": a string of " + std::to_string(a.text.size()) +
                      " bytes (at most " + std::to_string(limits.max_string) + ")",
                  address);
            return;
          }
          break;
        case 'b': {
          const auto size = static_cast<std::size_t>(lo_blob_datasize(const_cast<lo_arg*>(v)));
          if (size > limits.max_blob) {
            fault(Reason::too_large,
                  "argument " + std::to_string(k) + ": a blob of " + std::to_string(size) + " bytes (at most " +
                      std::to_string(limits.max_blob) + ")",
                  address);
            return;
          }
          a.blob = {static_cast<const std::uint8_t*>(lo_blob_dataptr(const_cast<lo_arg*>(v))), size};
          break;
        }
        case 'm':
          a.integer = static_cast<std::int64_t>(be32(v->m));
          a.number = static_cast<double>(a.integer);
          break;
        default:
          fault(Reason::type_tags,
                std::string("argument ") + std::to_string(k) + ": type '" + a.type + "' is not one this server reads",
                address);
          return;
      }
    }
    Message out;
    out.address = address;
    out.types = types;
    out.args = args;
    out.time = time;
    out.depth = depth;
    ++delivered;
    sink.message(out);
  }
};

void put32(std::string& s, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                     static_cast<char>(v)};
  s.append(b, 4);
}
void put_string(std::string& s, std::string_view v) {
  s.append(v);
  s.append(4 - v.size() % 4, '\0');
}

}  // namespace

std::string_view reason_name(Reason r) noexcept {
  static constexpr std::array<std::string_view, reason_count> names = {
      "malformed",    "truncated",  "type_tags", "too_large", "too_deep",   "unknown_address", "wrong_types",
      "out_of_range", "not_finite", "refused",   "stale",     "queue_full", "not_allowed"};
  const auto i = static_cast<std::size_t>(r);
  return i < names.size() ? names[i] : "unknown";
}

int decode(std::span<const std::uint8_t> packet, const Limits& limits, Sink& sink) {
  Walker w{limits, sink, packet.data(), 0, {}, {}};
  if (packet.size() % 4 != 0) {
    w.fault(Reason::malformed,
            "a packet of " + std::to_string(packet.size()) + " bytes (OSC packets are multiples of 4)");
    return 0;
  }
  w.element(packet.data(), packet.size(), immediately, 0);
  return w.delivered;
}

Writer& Writer::i(std::int32_t v) {
  types_ += 'i';
  put32(args_, static_cast<std::uint32_t>(v));
  return *this;
}
Writer& Writer::h(std::int64_t v) {
  types_ += 'h';
  put32(args_, static_cast<std::uint32_t>(static_cast<std::uint64_t>(v) >> 32));
  put32(args_, static_cast<std::uint32_t>(v));
  return *this;
}
Writer& Writer::f(float v) {
  types_ += 'f';
  put32(args_, std::bit_cast<std::uint32_t>(v));
  return *this;
}
Writer& Writer::d(double v) {
  types_ += 'd';
  const auto u = std::bit_cast<std::uint64_t>(v);
  put32(args_, static_cast<std::uint32_t>(u >> 32));
  put32(args_, static_cast<std::uint32_t>(u));
  return *this;
}
Writer& Writer::s(std::string_view v) {
  types_ += 's';
  put_string(args_, v);
  return *this;
}
Writer& Writer::t(bool v) {
  types_ += v ? 'T' : 'F';
  return *this;
}
std::string Writer::bytes() const {
  std::string out;
  out.reserve(address_.size() + types_.size() + args_.size() + 8);
  put_string(out, address_);
  put_string(out, types_);
  out += args_;
  return out;
}

std::string bundle(Timetag time, std::span<const std::string> messages) {
  std::string out("#bundle\0", 8);
  put32(out, static_cast<std::uint32_t>(time >> 32));
  put32(out, static_cast<std::uint32_t>(time));
  for (const auto& m : messages) {
    put32(out, static_cast<std::uint32_t>(m.size()));
    out += m;
  }
  return out;
}

}  // namespace versor::osc
