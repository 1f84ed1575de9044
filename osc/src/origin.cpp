// Which pages may open the WebSocket (origin.hpp).
#include <algorithm>
#include <cctype>
#include <versor/osc/origin.hpp>

namespace versor::osc {
namespace {

std::string lower(std::string_view s) {
  std::string r(s);
  std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return r;
}

// host[:port] → host:port, the port filled in from the scheme's default when left out; "[::1]:80" kept whole.
std::string authority(std::string_view a, std::string_view default_port) {
  std::string s = lower(a);
  const std::size_t bracket = s.rfind(']'), colon = s.rfind(':');
  const bool has_port = colon != std::string::npos && (bracket == std::string::npos || colon > bracket);
  if (!has_port) s.append(":").append(default_port);
  return s;
}

}  // namespace

bool origin_allowed(std::string_view origin, std::string_view host, const std::vector<std::string>& listed) {
  if (origin.empty()) return true;
  for (const auto& l : listed)
    if (l == "*" || lower(l) == lower(origin)) return true;
  const std::size_t sep = origin.find("://");
  if (sep == std::string_view::npos || host.empty()) return false;  // "null" (a file, a sandboxed frame)
  const std::string scheme = lower(origin.substr(0, sep));
  const std::string_view port = scheme == "https" ? "443" : "80";
  std::string_view rest = origin.substr(sep + 3);
  if (const std::size_t slash = rest.find('/'); slash != std::string_view::npos) rest = rest.substr(0, slash);
  return authority(rest, port) == authority(host, port);
}

}  // namespace versor::osc
