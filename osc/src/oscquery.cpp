// OSCQuery's JSON (oscquery.hpp): the address space as a tree of containers, each node's attributes,
// HOST_INFO, and the notifications of a changed tree. JSON by nlohmann::ordered_json (keys in the order
// they are written, so that the same tree gives the same bytes).
#include "versor/osc/oscquery.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "versor/osc/packet.hpp"

namespace versor::osc {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view attribute_names[] = {"FULL_PATH", "CONTENTS", "TYPE", "ACCESS",     "VALUE",
                                                "RANGE",     "CLIPMODE", "UNIT", "DESCRIPTION"};

// The node's OSCQuery TYPE: what it reads back as, else its longest argument list.
std::string type_of(const Node& n) {
  if (!n.value_types.empty()) return n.value_types;
  std::string longest;
  for (const auto& s : n.signatures)
    if (s.size() > longest.size()) longest = s;
  return longest;
}

bool takes_range(char t) noexcept { return t == 'f' || t == 'i' || t == 'h' || t == 'd' || t == 'T'; }

// A number as nlohmann writes one: the shortest digits d₁…d_k that read back the same double, with the
// decimal point after n of them (x = 0.d₁…d_k · 10ⁿ) laid out as its dump does — d…d000.0 when k ≤ n ≤ 15,
// d.ddd when 0 < n ≤ 15, 0.000ddd when −4 < n ≤ 0, else d.ddde±XX (two exponent digits at least).
void write_number(double x, std::string& out) {
  if (!std::isfinite(x)) {
    out += "null";  // JSON has no infinities
    return;
  }
  if (std::signbit(x)) out += '-', x = -x;
  if (x == 0) {
    out += "0.0";
    return;
  }
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);  // d.ddde±XX
  char* e = std::find(buf, r.ptr, 'e');
  std::string digits(1, buf[0]);
  if (e - buf > 2) digits.append(buf + 2, e);
  int exponent = 0;
  std::from_chars(e + 1 + (e[1] == '+'), r.ptr, exponent);
  const int k = static_cast<int>(digits.size()), n = exponent + 1;
  if (k <= n && n <= 15) {
    out += digits;
    out.append(static_cast<std::size_t>(n - k), '0');
    out += ".0";
  } else if (0 < n && n <= 15) {
    out.append(digits, 0, static_cast<std::size_t>(n));
    out += '.';
    out.append(digits, static_cast<std::size_t>(n));
  } else if (-4 < n && n <= 0) {
    out += "0.";
    out.append(static_cast<std::size_t>(-n), '0');
    out += digits;
  } else {
    out += digits[0];
    if (k > 1) out += '.', out.append(digits, 1);
    const int m = n - 1;
    out += m < 0 ? "e-" : "e+";
    const std::string ex = std::to_string(m < 0 ? -m : m);
    if (ex.size() < 2) out += '0';
    out += ex;
  }
}

Json value_json(const std::string& type, const Value& v) {
  Json a = Json::array();
  std::size_t k = 0;
  for (char t : type) {
    if (t == 's') {
      a.push_back(v.text);
      continue;
    }
    const double x = k < v.numbers.size() ? v.numbers[k] : 0.0;
    ++k;
    if (t == 'T')
      a.push_back(x != 0);
    else if (t == 'i' || t == 'h')
      a.push_back(static_cast<std::int64_t>(std::llround(x)));
    else if (std::isfinite(x))
      a.push_back(x);
    else
      a.push_back(nullptr);  // JSON has no infinities
  }
  return a;
}

// One attribute of node n into j (nothing when it has none).
void put(Json& j, std::string_view name, const Node& n, const Value* v) {
  const std::string type = type_of(n);
  if (name == "TYPE") {
    if (!type.empty()) j["TYPE"] = type;
  } else if (name == "ACCESS") {
    j["ACCESS"] = static_cast<int>(n.access);
  } else if (name == "VALUE") {
    if (v && !n.value_types.empty() && (v->numbers.size() + (v->text.empty() ? 0 : 1)) > 0)
      j["VALUE"] = value_json(n.value_types, *v);
  } else if (name == "RANGE" || name == "CLIPMODE") {
    const bool choice = n.action == Action::mapping_curve;
    Json range = Json::array(), clip = Json::array();
    bool any = false;
    std::size_t k = 0;
    for (char t : type) {
      if (t == 's' && choice) {
        range.push_back(Json{{"VALS", {"linear", "exponential", "db", "power"}}});
        clip.push_back("none");
        any = true;
        continue;
      }
      if (!takes_range(t) || k >= n.ranges.size()) {
        range.push_back(nullptr);
        clip.push_back("none");
        continue;
      }
      const auto [lo, hi] = n.ranges[k++];
      if (t == 'T') {
        range.push_back(nullptr);
        clip.push_back("none");
        continue;
      }
      Json r = Json::object();
      const bool integer = t == 'i' || t == 'h';
      if (std::isfinite(lo)) integer ? r["MIN"] = static_cast<std::int64_t>(lo) : r["MIN"] = lo;
      if (std::isfinite(hi)) integer ? r["MAX"] = static_cast<std::int64_t>(hi) : r["MAX"] = hi;
      // refused outside the range (docs/osc.md, Replies: out_of_range), not clipped: "both" tells a
      // client to keep within it
      clip.push_back(r.empty() ? "none" : "both");
      if (!r.empty()) any = true;
      range.push_back(r.empty() ? Json(nullptr) : std::move(r));
    }
    if (any) j[std::string(name)] = name == "RANGE" ? std::move(range) : std::move(clip);
  } else if (name == "UNIT") {
    if (!n.unit.empty()) {
      Json u = Json::array();
      for (char t : type) u.push_back(t == 's' ? std::string() : n.unit);
      j["UNIT"] = std::move(u);
    }
  } else if (name == "DESCRIPTION") {
    if (!n.description.empty()) j["DESCRIPTION"] = n.description;
  }
}

}  // namespace

std::string value_message(const Node& n, const Value& v) {
  Writer w(n.address);
  append_value(w, n, v);
  return w.bytes();
}

bool is_attribute(std::string_view name) noexcept {
  return std::find(std::begin(attribute_names), std::end(attribute_names), name) != std::end(attribute_names);
}

std::string host_info_json(const HostInfo& info) {
  Json j;
  j["NAME"] = info.name;
  j["OSC_IP"] = info.osc_ip;
  j["OSC_PORT"] = info.osc_port;
  j["OSC_TRANSPORT"] = "UDP";
  Json e;
  // what this server answers (true) and what it does not (false), in the proposal's names
  for (const char* yes : {"ACCESS", "VALUE", "RANGE", "DESCRIPTION", "UNIT", "CLIPMODE", "LISTEN", "PATH_CHANGED",
                          "PATH_ADDED", "PATH_REMOVED"})
    e[yes] = true;
  for (const char* no : {"TAGS", "EXTENDED_TYPE", "CRITICAL", "PATH_RENAMED", "HTML"}) e[no] = false;
  j["EXTENSIONS"] = std::move(e);
  return j.dump();
}

namespace {

// A JSON string as nlohmann's dump writes one (UTF-8 kept): the quote, the backslash and the control
// characters escaped (\b \f \n \r \t, else \u00xx).
void write_string(std::string_view text, std::string& out) {
  out += '"';
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          constexpr char hex[] = "0123456789abcdef";
          out += "\\u00";
          out += hex[c >> 4];
          out += hex[c & 15];
        } else {
          out += ch;
        }
    }
  }
  out += '"';
}

// RANGE, CLIPMODE, UNIT and DESCRIPTION of node n, each as ,"KEY":... when it has it: put()'s keys and
// values, written straight (the index of a 10,000-node tree in a few ms rather than through a Json each).
void write_tail(const Node& n, std::string& out) {
  const std::string type = type_of(n);
  const bool choice = n.action == Action::mapping_curve;
  std::string range = "[", clip = "[";
  bool any = false;
  std::size_t k = 0;
  for (std::size_t t = 0; t < type.size(); ++t) {
    if (t) range += ',', clip += ',';
    const char c = type[t];
    if (c == 's' && choice) {
      range += R"({"VALS":["linear","exponential","db","power"]})";
      clip += R"("none")";
      any = true;
      continue;
    }
    if (!takes_range(c) || k >= n.ranges.size()) {
      range += "null", clip += R"("none")";
      continue;
    }
    const auto [lo, hi] = n.ranges[k++];
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (c == 'T' || (!has_lo && !has_hi)) {
      range += "null", clip += R"("none")";
      continue;
    }
    const bool integer = c == 'i' || c == 'h';
    const auto number = [&](double x) {
      if (integer)
        range += std::to_string(static_cast<std::int64_t>(x));
      else
        write_number(x, range);
    };
    range += '{';
    if (has_lo) range += R"("MIN":)", number(lo);
    if (has_hi) range += has_lo ? R"(,"MAX":)" : R"("MAX":)", number(hi);
    range += '}';
    clip += R"("both")";  // refused outside the range, not clipped: a client keeps within it
    any = true;
  }
  if (any) out += R"(,"RANGE":)" + range + R"(],"CLIPMODE":)" + clip + ']';
  if (!n.unit.empty()) {
    out += R"(,"UNIT":[)";
    for (std::size_t t = 0; t < type.size(); ++t) {
      if (t) out += ',';
      write_string(type[t] == 's' ? std::string_view() : std::string_view(n.unit), out);
    }
    out += ']';
  }
  if (!n.description.empty()) out += R"(,"DESCRIPTION":)", write_string(n.description, out);
}

}  // namespace

QueryTree::QueryTree(std::shared_ptr<const AddressSpace> space) : space_(std::move(space)) {
  entries_.push_back({"", "/", -1, {}, {}, {}, {}});
  std::unordered_map<std::string, int> at{{"/", 0}};
  const auto& nodes = space_->nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string& a = nodes[i].address;
    int parent = 0;
    std::size_t from = 1;
    while (from <= a.size()) {
      std::size_t slash = a.find('/', from);
      if (slash == std::string::npos) slash = a.size();
      std::string path = a.substr(0, slash);
      auto it = at.find(path);
      int e;
      if (it == at.end()) {
        e = static_cast<int>(entries_.size());
        entries_.push_back({a.substr(from, slash - from), path, -1, {}, {}, {}, {}});
        entries_[static_cast<std::size_t>(parent)].children.push_back(e);
        at.emplace(std::move(path), e);
      } else {
        e = it->second;
      }
      parent = e;
      from = slash + 1;
    }
    entries_[static_cast<std::size_t>(parent)].node = static_cast<int>(i);
  }
  for (auto& e : entries_) {
    std::sort(e.children.begin(), e.children.end(), [this](int x, int y) {
      return entries_[static_cast<std::size_t>(x)].name < entries_[static_cast<std::size_t>(y)].name;
    });
    write_string(e.name, e.key);
    // the object's opening up to its VALUE (no closing brace: VALUE, the tail and CONTENTS follow)
    e.head = R"({"FULL_PATH":)";
    write_string(e.path, e.head);
    if (e.node >= 0) {
      const Node& n = nodes[static_cast<std::size_t>(e.node)];
      if (const std::string type = type_of(n); !type.empty()) e.head += R"(,"TYPE":)", write_string(type, e.head);
      e.head += R"(,"ACCESS":)" + std::to_string(static_cast<int>(n.access));
      write_tail(n, e.tail);
    } else {
      e.head += R"(,"ACCESS":0)";
    }
  }
}

int QueryTree::entry(std::string_view path) const {
  if (path.empty() || path == "/") return 0;
  if (path.front() != '/') return -1;
  int e = 0;
  std::size_t from = 1;
  while (from <= path.size()) {
    std::size_t slash = path.find('/', from);
    if (slash == std::string_view::npos) slash = path.size();
    const std::string_view name = path.substr(from, slash - from);
    const auto& kids = entries_[static_cast<std::size_t>(e)].children;
    const auto it = std::lower_bound(kids.begin(), kids.end(), name, [this](int k, std::string_view n) {
      return entries_[static_cast<std::size_t>(k)].name < n;
    });
    if (it == kids.end() || entries_[static_cast<std::size_t>(*it)].name != name) return -1;
    e = *it;
    from = slash + 1;
  }
  return e;
}

bool QueryTree::contains(std::string_view path) const { return entry(path) >= 0; }

namespace {

const Value* value_of(const Snapshot& s, const AddressSpace& space, int node) {
  // a snapshot of another tree (a reload between the request and the snapshot) has no values for this one
  if (node < 0 || s.space.get() != &space || static_cast<std::size_t>(node) >= s.values.size()) return nullptr;
  return &s.values[static_cast<std::size_t>(node)];
}

}  // namespace


// VALUE's array as put() writes it through nlohmann (the same bytes), without building the object.
void write_value(const std::string& types, const Value& v, std::string& out) {
  out += '[';
  std::size_t k = 0;
  for (std::size_t t = 0; t < types.size(); ++t) {
    if (t) out += ',';
    if (types[t] == 's') {
      out += Json(v.text).dump();
      continue;
    }
    const double x = k < v.numbers.size() ? v.numbers[k] : 0.0;
    ++k;
    if (types[t] == 'T')
      out += x != 0 ? "true" : "false";
    else if (types[t] == 'i' || types[t] == 'h')
      out += std::to_string(std::llround(x));
    else
      write_number(x, out);
  }
  out += ']';
}

void QueryTree::write(int e, const Snapshot& values, std::string& out) const {
  const Entry& x = entries_[static_cast<std::size_t>(e)];
  out += x.head;
  if (x.node >= 0) {
    const Node& n = (*space_)[x.node];
    if (const Value* v = value_of(values, *space_, x.node);
        v && !n.value_types.empty() && (v->numbers.size() + (v->text.empty() ? 0 : 1)) > 0) {
      out += ",\"VALUE\":";
      write_value(n.value_types, *v, out);
    }
  }
  out += x.tail;
  if (!x.children.empty()) {
    out += ",\"CONTENTS\":{";
    bool first = true;
    for (int k : x.children) {
      if (!first) out += ',';
      first = false;
      out += entries_[static_cast<std::size_t>(k)].key;
      out += ':';
      write(k, values, out);  // depth bounded: an address is at most 512 bytes
    }
    out += '}';
  }
  out += '}';
}

std::string QueryTree::json(std::string_view path, const Snapshot& values) const {
  const int root = entry(path);
  if (root < 0) return {};
  std::string out;
  out.reserve(root == 0 ? bytes_hint_ : 4096);
  write(root, values, out);
  if (root == 0) bytes_hint_ = std::max(bytes_hint_, out.size());
  return out;
}

int QueryTree::attribute(std::string_view path, std::string_view name, const Snapshot& values, std::string& out) const {
  const int e = entry(path);
  if (e < 0) {
    out = Json{{"ERROR", "no node at " + std::string(path)}, {"PATH", std::string(path)}}.dump();
    return 404;
  }
  if (!is_attribute(name)) {
    out = Json{{"ERROR", "no attribute " + std::string(name) +
                             " (one of FULL_PATH CONTENTS TYPE ACCESS VALUE "
                             "RANGE CLIPMODE UNIT DESCRIPTION, or HOST_INFO at /)"},
               {"PATH", std::string(path)}}
              .dump();
    return 400;
  }
  const Entry& x = entries_[static_cast<std::size_t>(e)];
  Json j;
  if (name == "FULL_PATH") {
    j["FULL_PATH"] = x.path;
  } else if (name == "CONTENTS") {
    if (x.children.empty()) return out.clear(), 204;
    // the whole subtree's CONTENTS, as json(path) writes them
    Json whole = Json::parse(json(path, values));
    j["CONTENTS"] = std::move(whole["CONTENTS"]);
  } else if (x.node < 0) {
    if (name != "ACCESS") return out.clear(), 204;
    j["ACCESS"] = 0;
  } else {
    put(j, name, (*space_)[x.node], value_of(values, *space_, x.node));
  }
  if (j.empty()) return out.clear(), 204;
  out = j.dump();
  return 200;
}

std::vector<PathChange> diff(const AddressSpace& before, const AddressSpace& after) {
  const auto same = [](const Node& a, const Node& b) {
    return a.signatures == b.signatures && a.value_types == b.value_types && a.ranges == b.ranges && a.unit == b.unit &&
           a.access == b.access && a.description == b.description;
  };
  // every path (node or container) of each tree
  const auto paths = [](const AddressSpace& s) {
    std::map<std::string, int> out;  // path → node (−1: a container only)
    for (int i = 0; i < s.size(); ++i) {
      const std::string& a = s[i].address;
      for (std::size_t k = a.find('/', 1); k != std::string::npos; k = a.find('/', k + 1))
        out.emplace(a.substr(0, k), -1);
      out[a] = i;
    }
    return out;
  };
  const auto b = paths(before), a = paths(after);
  const auto parent = [](const std::string& p) { return p.substr(0, std::max<std::size_t>(p.rfind('/'), 1)); };
  std::vector<PathChange> out;
  for (const auto& [p, i] : b)
    if (!a.count(p) && (parent(p) == "/" || a.count(parent(p)))) out.push_back({PathChange::removed, p});
  for (const auto& [p, i] : a) {
    const auto it = b.find(p);
    if (it == b.end()) {
      if (parent(p) == "/" || b.count(parent(p))) out.push_back({PathChange::added, p});
    } else if (i >= 0 && it->second >= 0 && !same(before[it->second], after[i])) {
      out.push_back({PathChange::changed, p});
    } else if ((i >= 0) != (it->second >= 0)) {
      out.push_back({PathChange::changed, p});  // a container became a node, or the other way
    }
  }
  return out;
}

std::string notification(const PathChange& c) {
  constexpr const char* names[] = {"PATH_ADDED", "PATH_REMOVED", "PATH_CHANGED"};
  return Json{{"COMMAND", names[c.kind]}, {"DATA", c.path}}.dump();
}

}  // namespace versor::osc
