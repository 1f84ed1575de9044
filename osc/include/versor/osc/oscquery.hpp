// OSCQuery (the Vidvox OSCQuery proposal, which ossia score, Chataigne, VDMX and TouchDesigner read): the
// address space (space.hpp) as a JSON tree. An address /a/b/c is the node CONTENTS.a.CONTENTS.b.CONTENTS.c
// of the root "/"; the prefixes that are not nodes themselves are containers (FULL_PATH, CONTENTS, ACCESS 0),
// and a node may be a container too (/scene/ball/spin and /scene/ball/spin/speed). A node's attributes:
//
//     FULL_PATH    its address
//     TYPE         OSC type tags: what it reads back as, or (write only) its longest argument list
//     ACCESS       0 none, 1 read, 2 write, 3 both
//     VALUE        [its value's arguments] (T as true/false), read from a Snapshot
//     RANGE        [{MIN, MAX}] per argument (an infinite end left out), [{VALS: [...]}] for a choice
//     CLIPMODE     "both" per ranged argument (out-of-range values are refused), else "none"
//     UNIT         [its unit per argument] when it has one
//     DESCRIPTION  the address space's description
//
// Keys are written in that fixed order and containers' children sorted by name, so that the same tree
// and values give the same bytes. The values come from a Snapshot the render thread publishes between
// Scene steps (the HTTP side never reads the Scene).
//
//     versor::osc::QueryTree tree(space);           // per address space version
//     std::string all = tree.json("/", snapshot);    // the whole tree
//     std::string body; int status = tree.attribute("/voice/tone/frequency", "VALUE", snapshot, body);  // 200
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "versor/osc/space.hpp"

namespace versor::osc {

// Every readable node's value at the end of one frame: values[i] is node i's (empty when it has none).
struct Snapshot {
  std::shared_ptr<const AddressSpace> space;
  std::vector<Value> values;
  std::uint64_t frame = 0;  // Shared::frames when it was taken
};

// The node's value as an OSC message to its own address (its value_types' tags), e.g. for a LISTEN.
[[nodiscard]] std::string value_message(const Node& n, const Value& v);

struct HostInfo {
  std::string name;
  std::string osc_ip;
  int osc_port = 0;
};
// {"NAME", "OSC_IP", "OSC_PORT", "OSC_TRANSPORT": "UDP", "EXTENSIONS": {...}}
[[nodiscard]] std::string host_info_json(const HostInfo& info);

// The proposal's attribute names this server knows (each answers /path?NAME).
[[nodiscard]] bool is_attribute(std::string_view name) noexcept;

class QueryTree {
 public:
  explicit QueryTree(std::shared_ptr<const AddressSpace> space);
  [[nodiscard]] const std::shared_ptr<const AddressSpace>& space() const noexcept { return space_; }
  // True when `path` is a node or a container ("/" included).
  [[nodiscard]] bool contains(std::string_view path) const;
  // The JSON of `path` and everything under it (an empty string when there is no such path).
  [[nodiscard]] std::string json(std::string_view path, const Snapshot& values) const;
  // One attribute as {"NAME": ...}: 200, 204 (the path has no such value, e.g. a container's VALUE), 400
  // (not an attribute) or 404 (no such path); `out` holds the body (a JSON error for 400 and 404).
  [[nodiscard]] int attribute(std::string_view path, std::string_view name, const Snapshot& values,
                              std::string& out) const;

 private:
  struct Entry {
    std::string name, path;
    int node = -1;              // in the address space, or −1 for a container only
    std::vector<int> children;  // entries, sorted by name
    // the JSON that does not change until the next reload, written once: the key ("name"), the object's
    // opening up to its VALUE and what follows the VALUE up to its CONTENTS
    std::string key, head, tail;
  };
  [[nodiscard]] int entry(std::string_view path) const;
  void write(int e, const Snapshot& values, std::string& out) const;

  std::shared_ptr<const AddressSpace> space_;
  std::vector<Entry> entries_;          // entries_[0] is "/"
  mutable std::size_t bytes_hint_ = 0;  // the whole tree's size last time (its buffer reserved at once)
};

// What changed from one address space to the next, as the WebSocket's notifications: PATH_ADDED and
// PATH_REMOVED for the topmost paths that appeared or went (a new entity's container, not each of its
// nodes), PATH_CHANGED for a node whose types, ranges, unit, access or description changed.
struct PathChange {
  enum Kind : std::uint8_t { added, removed, changed } kind;
  std::string path;
};
[[nodiscard]] std::vector<PathChange> diff(const AddressSpace& before, const AddressSpace& after);
// {"COMMAND": "PATH_ADDED", "DATA": "/scene/ball"}
[[nodiscard]] std::string notification(const PathChange& c);

}  // namespace versor::osc
