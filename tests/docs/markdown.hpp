// The fenced blocks of a Markdown page, as the docs tests read them (docs/../CONTRIBUTING.md, "Docs
// that are run"): a fence is a line of three backticks at the start of a line (after at most three
// spaces), its info string the rest of that line; the block ends at the next such line. The nearest
// non-blank line before a fence may be an HTML comment marking the block
// `<!-- not compiled: why -->` (a C++ block left out of the compiled docs) or `<!-- not run: why -->`
// (commands left out of the run).
//
//     for (const auto& b : versor::docs::fenced_blocks(text))
//       if (b.info == "cpp") use(b.first_line, b.lines);   // first_line: 1-based line of lines[0]
#pragma once

#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace versor::docs {

struct Block {
  std::string info;                // "cpp", "sh", "" ...
  std::vector<std::string> lines;  // the block's lines, without the fences
  int first_line = 0;              // 1-based line number of lines[0] in the page
  std::string not_compiled;        // the reason of a `<!-- not compiled: ... -->` marker, or empty
  std::string not_run;             // the reason of a `<!-- not run: ... -->` marker, or empty
};

[[nodiscard]] inline std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

[[nodiscard]] inline std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      if (start < text.size()) lines.emplace_back(text.substr(start));
      break;
    }
    lines.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

// The text of `<!-- key: reason -->` when `line` is that comment, else empty.
[[nodiscard]] inline std::string marker_reason(std::string_view line, std::string_view key) {
  line = trim(line);
  const std::string open = "<!-- " + std::string(key) + ":";
  if (line.substr(0, open.size()) != open || line.size() < open.size() + 3 || line.substr(line.size() - 3) != "-->")
    return {};
  const std::string reason(trim(line.substr(open.size(), line.size() - 3 - open.size())));
  return reason.empty() ? std::string("(no reason given)") : reason;
}

[[nodiscard]] inline bool is_fence(std::string_view line, std::string* info = nullptr) {
  std::size_t indent = 0;
  while (indent < line.size() && indent < 3 && line[indent] == ' ') ++indent;
  if (line.substr(indent, 3) != "```") return false;
  if (info) *info = std::string(trim(line.substr(indent + 3)));
  return true;
}

[[nodiscard]] inline std::vector<Block> fenced_blocks(std::string_view text) {
  const auto lines = split_lines(text);
  std::vector<Block> blocks;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string info;
    if (!is_fence(lines[i], &info)) continue;
    Block b;
    b.info = info;
    b.first_line = static_cast<int>(i) + 2;
    for (std::size_t k = i; k-- > 0;) {  // the nearest non-blank line above the fence
      if (trim(lines[k]).empty()) continue;
      b.not_compiled = marker_reason(lines[k], "not compiled");
      b.not_run = marker_reason(lines[k], "not run");
      break;
    }
    std::size_t j = i + 1;
    while (j < lines.size() && !is_fence(lines[j])) b.lines.push_back(lines[j++]);
    blocks.push_back(std::move(b));
    i = j;  // past the closing fence
  }
  return blocks;
}

// The position of the first `marker` (e.g. "//" or "#") of `line` outside quotes, or npos. A shell
// comment starts a word, so for "#" the character before it must be a space (or the line's start).
[[nodiscard]] inline std::size_t comment_start(std::string_view line, std::string_view marker) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == '\\' && quote == '"' && i + 1 < line.size())
        ++i;
      else if (c == quote)
        quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') {
      // a C++ digit separator or a quote inside a word is not a string
      if (c == '\'' && marker == "//" && i > 0 && std::isalnum(static_cast<unsigned char>(line[i - 1]))) continue;
      quote = c;
      continue;
    }
    if (line.substr(i, marker.size()) == marker && (marker != "#" || i == 0 || line[i - 1] == ' ')) return i;
  }
  return std::string_view::npos;
}

}  // namespace versor::docs
