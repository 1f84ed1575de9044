// The browser surface's files (web_files.hpp).
#include "versor/osc/web_files.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <utility>

namespace versor::osc {
namespace {

namespace fs = std::filesystem;

// The types a page is made of; anything else in the folder (a licence's .txt aside) is not served.
constexpr std::array<std::pair<std::string_view, std::string_view>, 8> types{{
    {".html", "text/html; charset=utf-8"},
    {".css", "text/css; charset=utf-8"},
    {".js", "text/javascript; charset=utf-8"},
    {".json", "application/json"},
    {".svg", "image/svg+xml"},
    {".png", "image/png"},
    {".txt", "text/plain; charset=utf-8"},
    {".ico", "image/x-icon"},
}};

constexpr std::uintmax_t largest = 4 << 20;  // a page's file is far smaller; a bigger one is not a page's

WebFile refused(int status, std::string_view path, const std::string& why) {
  return {status, "application/json",
          nlohmann::ordered_json{{"ERROR", why}, {"PATH", "/web" + std::string(path)}}.dump()};
}

bool plain_name(std::string_view c) {
  if (c.empty() || c.front() == '.') return false;
  for (const char ch : c)
    if (!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '.' ||
          ch == '-' || ch == '_'))
      return false;
  return true;
}

}  // namespace

WebFile web_file(const fs::path& root_in, std::string_view path) {
  std::error_code ec;
  const fs::path root = fs::canonical(root_in, ec);
  if (ec) return refused(404, path, "the browser surface's folder is missing: " + root_in.string());
  fs::path file = root;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '/') {
      ++i;
      continue;
    }
    const std::size_t j = std::min(path.find('/', i), path.size());
    const std::string_view c = path.substr(i, j - i);
    if (!plain_name(c)) return refused(403, path, "not a file name of the page: " + std::string(c));
    file /= std::string(c);
    i = j;
  }
  if (fs::is_directory(file, ec)) file /= "index.html";
  // a symbolic link may point anywhere: the real file must still be inside the folder
  const fs::path real = fs::canonical(file, ec);
  if (ec || !fs::is_regular_file(real, ec)) return refused(404, path, "no such file of the page");
  const fs::path rel = real.lexically_relative(root);
  if (rel.empty() || *rel.begin() == "..") return refused(403, path, "outside the browser surface's folder");
  const std::string ext = real.extension().string();
  const auto* t = std::find_if(types.begin(), types.end(), [&](const auto& p) { return p.first == ext; });
  if (t == types.end()) return refused(403, path, "not a type of file the page is made of: " + ext);
  if (fs::file_size(real, ec) > largest || ec) return refused(403, path, "larger than a page's file (4 MiB)");
  std::ifstream in(real, std::ios::binary);
  std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) return refused(404, path, "cannot be read");
  return {200, std::string(t->second), std::move(body)};
}

}  // namespace versor::osc
