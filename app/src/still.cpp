// `versor render PATCH --still T --out FILE.png [--size WxH]` (still.hpp).
#include "still.hpp"

#include <exception>
#include <ostream>
#include <versor/render/offscreen.hpp>
#include <versor/render/still.hpp>
#include <versor/scene/patch.hpp>

#include "default_piece.hpp"
#include "size_option.hpp"

namespace versor::app {

int run_still(const StillOptions& options, std::ostream& out, std::ostream& err) {
  render::StillOptions o;
  o.time = options.time;
  o.out = options.out;
  o.names = options.names;
  if (options.out.empty()) {
    err << "versor render: --still needs --out FILE.png\n";
    return 1;
  }
  if (!options.size.empty() && !parse_size(options.size, o.width, o.height)) {
    err << "versor render: --size must be WxH (e.g. 1280x720), got '" << options.size << "'\n";
    return 1;
  }
  // the options are checked before the patch is loaded or anything rendered
  if (const std::string bad = render::check_still(o); !bad.empty()) {
    err << "versor render: " << bad << "\n";
    return 1;
  }
  auto loaded = load_piece(options.patch);  // none: the default piece
  if (!loaded) {
    for (const auto& d : loaded.errors) err << d.to_string() << "\n";
    return 1;
  }
  try {
    const auto r = render::render_still(*loaded.patch, o);
    for (const auto& report : r.reports) err << "versor render: " << report << "\n";
    if (r.skipped.total() > 0)
      err << "versor render: " << r.skipped.total() << " degenerate elements not drawn (" << r.skipped.non_finite
          << " not finite, " << r.skipped.at_infinity << " at infinity, " << r.skipped.zero_size << " of zero size, "
          << r.skipped.undrawable << " with no picture)\n";
    out << options.out << ": frame " << r.frame << ", " << r.width << "x" << r.height << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << "versor render: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace versor::app
