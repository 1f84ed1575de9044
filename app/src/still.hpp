// `versor render PATCH --still T --out FILE.png [--size WxH] [--names]`: the patch's picture at time T, one PNG
// (render/, docs/render.md). The size defaults to the patch's [render] size.
#pragma once

#include <iosfwd>
#include <string>

namespace versor::app {

struct StillOptions {
  std::string patch;
  double time = 0;     // --still T (s)
  std::string out;     // FILE.png
  std::string size;    // "WxH", empty: the patch's
  bool names = false;  // --names: every entity labelled with its name
};
[[nodiscard]] int run_still(const StillOptions& options, std::ostream& out, std::ostream& err);

}  // namespace versor::app
