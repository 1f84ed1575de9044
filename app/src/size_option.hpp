// A picture's size as the command line gives it, "WxH" (e.g. 1280x720): `versor render --size`,
// `versor run --window-size`.
#pragma once

#include <exception>
#include <string>

namespace versor::app {

// "1280x720" into its two numbers; false when it is not of that form (nothing before or after them).
[[nodiscard]] inline bool parse_size(const std::string& s, int& w, int& h) {
  const auto x = s.find('x');
  if (x == std::string::npos || x == 0 || x + 1 == s.size()) return false;
  try {
    std::size_t a = 0, b = 0;
    w = std::stoi(s.substr(0, x), &a);
    h = std::stoi(s.substr(x + 1), &b);
    return a == x && b == s.size() - x - 1;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace versor::app
