// The default piece: patches/default.toml, embedded in the executable at build time, for `versor render`
// and `versor run` without a PATCH. Its text is one function; a part that needs a file (the live
// session watches its patch) gets a copy written once per process to a folder of its own.
//
//     auto loaded = versor::scene::parse_patch(versor::app::default_piece(), versor::app::default_piece_name, ".");
//     std::string file = versor::app::default_piece_file();   // "/tmp/versor-1234/default.toml"
#pragma once

#include <string>
#include <string_view>
#include <versor/scene/patch.hpp>

namespace versor::app {

// How diagnostics name the embedded piece ("default piece:12:3: error: ...").
inline constexpr const char* default_piece_name = "default piece";

// The TOML text of patches/default.toml as it was when this executable was built.
[[nodiscard]] std::string_view default_piece();

// A patch file loaded and checked, or the default piece when `file` is empty.
[[nodiscard]] scene::LoadedPatch load_piece(const std::string& file);

// The piece written to $TMPDIR/versor-<pid>/default.toml (made on the first call, removed at exit);
// throws std::runtime_error when it cannot be written.
[[nodiscard]] std::string default_piece_file();

}  // namespace versor::app
