// The browser surface's files (docs/browser.md): a URL path under /web/ mapped to a file of the web folder,
// served as it is. Only the file types a page uses, only names of letters, digits, '.', '-' and '_' (no
// component that starts with a dot, so no "..", no hidden file), and nothing a symbolic link takes outside
// the folder; a folder is its index.html.
//
//     auto f = versor::osc::web_file("/usr/share/versor/web", "/app.js");   // 200, text/javascript
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace versor::osc {

struct WebFile {
  int status = 404;  // 200, 403 (a name or type not served), 404 (no such file)
  std::string type;  // the Content-Type of a 200
  std::string body;  // the file, or a JSON error naming the path and why
};

// `path` is what follows /web ("" or "/" for the index); `root` the folder (made canonical here).
[[nodiscard]] WebFile web_file(const std::filesystem::path& root, std::string_view path);

}  // namespace versor::osc
