// `--spatialiser` of `versor render` and `versor run`: the patch's [output] spatialiser replaced by the
// command line's. stereo; binaural (of the patch's order); ambisonics (AmbiX of the patch's order, or its
// decode) or hoaN (AmbiX B-format of order N, 1–3: (N + 1)² channels); vbap (the patch's layout) or
// vbap:LAYOUT (a name in layouts/ or patches/layouts/ of the patch's folder or one above it, or of the
// working folder or one above it, else a stock one of patches/layouts; or a path, with a / or ending in .toml).
//
//     auto choice = versor::app::parse_spatialiser("hoa3");          // nullopt: not one of those words
//     std::string why = versor::app::resolve_spatialiser(*choice, patch_file);   // "" or the layout's error
//     versor::app::apply_spatialiser(*choice, patch);                 // before each build (a reload too)
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <versor/scene/patch.hpp>

namespace versor::app {

struct SpatialiserChoice {
  scene::SpatialiserName name = scene::SpatialiserName::stereo;
  int order = 0;                      // hoaN: N (0: the patch's)
  std::string layout;                 // vbap:LAYOUT as given ("" : the patch's)
  std::filesystem::path layout_file;  // LAYOUT's file, found by resolve_spatialiser
};

// The option's word, or nullopt when it is none of the forms above.
[[nodiscard]] std::optional<SpatialiserChoice> parse_spatialiser(const std::string& word);

// The words, for a message: "stereo, binaural, ambisonics, hoa1 … hoa3, vbap or vbap:LAYOUT".
[[nodiscard]] const char* spatialiser_words();

// vbap:LAYOUT's file found and read as a layout (the patch's folder first, then the working folder): ""
// or why not (a layout not found, or one that does not read).
[[nodiscard]] std::string resolve_spatialiser(SpatialiserChoice& choice, const std::filesystem::path& patch_file);

// The patch's [output] as the choice says; "" or why the patch cannot take it (vbap without a layout).
std::string apply_spatialiser(const SpatialiserChoice& choice, scene::Patch& patch);

}  // namespace versor::app
