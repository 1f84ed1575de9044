// `--spatialiser` (spatialiser_option.hpp).
#include "spatialiser_option.hpp"

#include <exception>
#include <versor/audio/layout.hpp>

namespace versor::app {
namespace {

namespace fs = std::filesystem;
using S = scene::SpatialiserName;

// LAYOUT.toml in layouts/ or patches/layouts/ of `from` or a folder above it; empty when none.
fs::path find_layout(const std::string& name, fs::path from) {
  std::error_code ec;
  for (from = fs::absolute(from, ec);; from = from.parent_path()) {
    for (const char* sub : {"layouts", "patches/layouts"})
      if (fs::is_regular_file(from / sub / (name + ".toml"), ec))
        return (from / sub / (name + ".toml")).lexically_normal();
    if (from.empty() || from == from.parent_path()) return {};
  }
}

// The stock layouts: installed beside the executable (share/versor/layouts), else the source tree's.
fs::path stock_layout(const std::string& name) {
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share" / "versor" / "layouts" / (name + ".toml");
    if (fs::is_regular_file(installed, ec)) return installed;
  }
#ifdef VERSOR_LAYOUT_DIR
  if (const fs::path p = fs::path(VERSOR_LAYOUT_DIR) / (name + ".toml"); fs::is_regular_file(p, ec)) return p;
#endif
  return {};
}

}  // namespace

const char* spatialiser_words() { return "stereo, binaural, ambisonics, hoa1 ... hoa3, vbap or vbap:LAYOUT"; }

std::optional<SpatialiserChoice> parse_spatialiser(const std::string& w) {
  SpatialiserChoice c;
  if (w == "stereo") return c;
  if (w == "binaural") return c.name = S::binaural, c;
  if (w == "ambisonics") return c.name = S::ambisonics, c;
  if (w.size() == 4 && w.starts_with("hoa") && w[3] >= '1' && w[3] <= '3') {
    c.name = S::ambisonics;
    c.order = w[3] - '0';
    return c;
  }
  if (w == "vbap") return c.name = S::vbap, c;
  if (w.starts_with("vbap:") && w.size() > 5) {
    c.name = S::vbap;
    c.layout = w.substr(5);
    return c;
  }
  return std::nullopt;
}

std::string resolve_spatialiser(SpatialiserChoice& c, const fs::path& patch_file) {
  if (c.layout.empty()) return {};
  std::error_code ec;
  if (c.layout.find('/') != std::string::npos || c.layout.ends_with(".toml")) {
    if (!fs::is_regular_file(c.layout, ec)) return "the layout file " + c.layout + " is not there";
    c.layout_file = fs::absolute(c.layout, ec).lexically_normal();
  } else {
    const fs::path folder = patch_file.empty() ? fs::path() : fs::absolute(patch_file, ec).parent_path();
    c.layout_file = folder.empty() ? fs::path() : find_layout(c.layout, folder);
    if (c.layout_file.empty()) c.layout_file = find_layout(c.layout, fs::current_path(ec));
    if (c.layout_file.empty()) c.layout_file = stock_layout(c.layout);
    if (c.layout_file.empty())
      return "no layout '" + c.layout + "' in layouts/ or patches/layouts/ of the patch's folder, the working " +
             "folder or one above them, nor among the stock ones (or give a path to its .toml file)";
  }
  try {
    (void)audio::load_layout(c.layout_file.string());
  } catch (const std::exception& e) {
    return "the layout " + c.layout_file.string() + ": " + e.what();
  }
  return {};
}

std::string apply_spatialiser(const SpatialiserChoice& c, scene::Patch& patch) {
  scene::OutputSpec& o = patch.output;
  o.spatialiser = c.name;
  if (c.order > 0) {
    o.order = c.order;
    o.decode = false;  // hoaN: the B-format itself
  }
  if (!c.layout_file.empty()) {
    o.layout = c.layout;
    o.layout_file = c.layout_file;
  }
  if (c.name == S::vbap && o.layout_file.empty())
    return "vbap needs a layout: the patch has none, so give one as vbap:LAYOUT (e.g. vbap:quad)";
  return {};
}

}  // namespace versor::app
