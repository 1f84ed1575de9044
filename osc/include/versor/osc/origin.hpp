// Which web pages may open the OSCQuery server's WebSocket. A browser sends the page's origin
// (scheme://host[:port]) with every WebSocket upgrade and lets any page connect anywhere, so without a
// check any site a performer visits could drive the show through ws://127.0.0.1. The rule:
//   no Origin header                 → accepted (not a browser: oscquery clients, python, node)
//   origin's host[:port] = the Host  → accepted (a page this server served, e.g. /web/)
//   origin listed (or "*" listed)    → accepted (a page served elsewhere, `versor run --web-origin`)
//   otherwise (and "null": a file)   → refused with 403
// Host names compare without case; a default port (80 for http, 443 for https) may be left out of either.
//
//   versor::osc::origin_allowed("http://127.0.0.1:5678", "127.0.0.1:5678", {});   // true
//   versor::osc::origin_allowed("https://evil.example", "127.0.0.1:5678", {});    // false
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace versor::osc {

[[nodiscard]] bool origin_allowed(std::string_view origin, std::string_view host, const std::vector<std::string>& listed);

}  // namespace versor::osc
