// docs_commands: runs every `versor …` command that README.md and docs/*.md show and checks what it prints
// against what the page says it prints. Three forms are read (markdown.hpp finds the blocks):
//
//   ```sh                                  ```                          ```
//   versor eval '1 + 1'   # Sca: 2         $ versor eval '1 + 1'        a = 1 + 1      # prose
//   ```                                    Sca: 2                       a * 3          # Sca: 6
//                                          ```                          ```
//
// In a `sh` block the comment after a command is its whole output; in a transcript (a block whose lines
// start with `$ versor`) the lines up to the next `$` are, and a comment on the `$` line is prose. In
// both, `...` stands for any text (lines included); a command with no stated output must only succeed.
// The third is a session of the expression language (sessions_of, below), run as `versor eval`.
// What is compared is what a terminal shows: the diagnostics (stderr), then the value (stdout), each
// line's trailing blanks dropped. A command expected to print `error: …` must exit non-zero, any other
// must exit 0. Commands run in a fresh temporary folder holding `patches` (a link to the repository's
// patches/) and `deep.vs` (100,000 nested parentheses, the deep input of docs/expressions.md), so a
// render's `--out out` writes there. A block marked `<!-- not run: why -->` is left out and counted.
//
//   docs_commands --bin <folder of versor> --source <repository> README.md docs/expressions.md ...
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "markdown.hpp"

namespace {

namespace fs = std::filesystem;
using versor::docs::trim;

struct Command {
  std::string page;
  int line = 0;
  std::string text;      // "versor eval '…'"
  bool stated = false;   // whether the page states the output
  std::string expected;  // the output the page states
};

// `pattern` with `...` standing for any text matches the whole of `text` (a glob with one wildcard:
// the leftmost match of each literal piece in turn is the right one).
bool matches(const std::string& pattern, const std::string& text) {
  std::vector<std::string> pieces;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dots = pattern.find("...", start);
    pieces.push_back(pattern.substr(start, dots == std::string::npos ? std::string::npos : dots - start));
    if (dots == std::string::npos) break;
    start = dots + 3;
  }
  if (pieces.size() == 1) return text == pattern;
  if (text.compare(0, pieces.front().size(), pieces.front()) != 0) return false;
  std::size_t at = pieces.front().size();
  for (std::size_t k = 1; k + 1 < pieces.size(); ++k) {
    const std::size_t found = text.find(pieces[k], at);
    if (found == std::string::npos) return false;
    at = found + pieces[k].size();
  }
  const std::string& last = pieces.back();
  return text.size() >= at + last.size() && text.compare(text.size() - last.size(), last.size(), last) == 0;
}

// Each line's trailing blanks dropped, and the trailing blank lines.
std::string tidy(const std::string& s) {
  std::string out;
  for (const auto& line : versor::docs::split_lines(s)) {
    out += std::string(trim(line).empty() ? std::string_view()
                                          : std::string_view(line).substr(0, line.find_last_not_of(" \t\r") + 1));
    out += '\n';
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

// A block of the expression language (no fence info, no `$`): a line whose comment begins with a type
// or a blade set and a colon (`# Pnt: 1 no`, `# {e1,e123}: …`) states the value of the program up to
// and including that line, as `versor eval` prints it (a trailing `(…)` and a leading `≈` of the value
// are prose). Comments of any other form are prose.
void sessions_of(const versor::docs::Block& b, const std::string& name, std::vector<Command>& out) {
  static const std::regex stated(R"(^([A-Z][a-z][a-z]|\{[^}]*\}): (≈ )?(.*?)(\s+\([^()]*\))?$)");
  // The lines are the statements of one session, as typed one after another: each ends a statement.
  std::string program;
  for (std::size_t k = 0; k < b.lines.size(); ++k) {
    const std::string& line = b.lines[k];
    const std::size_t hash = versor::docs::comment_start(line, "#");
    const std::string code(trim(std::string_view(line).substr(0, hash)));
    if (!program.empty() && program.back() != ';') program += ';';
    if (!code.empty()) program += (program.empty() ? "" : "\n") + code;
    if (hash == std::string::npos) continue;
    const std::string comment(trim(std::string_view(line).substr(hash + 1)));
    std::smatch m;
    if (!std::regex_match(comment, m, stated)) continue;
    std::string quoted;
    for (const char c : program) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    Command c;
    c.page = name;
    c.line = b.first_line + static_cast<int>(k);
    c.text = "versor eval '" + quoted + "'";
    c.stated = true;
    c.expected = m[1].str() + ": " + m[3].str();
    out.push_back(c);
  }
}

std::vector<Command> commands_of(const fs::path& file, const std::string& name, int& left_out) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::stringstream text;
  text << in.rdbuf();
  std::vector<Command> out;
  for (const auto& b : versor::docs::fenced_blocks(text.str())) {
    const bool sh = b.info == "sh";
    const bool transcript =
        (b.info.empty() || b.info == "console") &&
        std::any_of(b.lines.begin(), b.lines.end(), [](const std::string& l) { return starts_with(l, "$ versor "); });
    if (!sh && !transcript) {
      if (b.info.empty() && b.not_run.empty()) sessions_of(b, name, out);
      continue;
    }
    if (!b.not_run.empty()) {
      ++left_out;
      continue;
    }
    for (std::size_t k = 0; k < b.lines.size(); ++k) {
      const std::string& line = b.lines[k];
      Command c;
      c.page = name;
      c.line = b.first_line + static_cast<int>(k);
      if (sh) {
        if (!starts_with(line, "versor ")) continue;
        const std::size_t hash = versor::docs::comment_start(line, "#");
        c.text = std::string(trim(std::string_view(line).substr(0, hash)));
        if (hash != std::string::npos) {
          c.stated = true;
          c.expected = std::string(trim(std::string_view(line).substr(hash + 1)));
        }
      } else {
        if (!starts_with(line, "$ ")) continue;
        const std::string_view rest = std::string_view(line).substr(2);
        const std::size_t hash = versor::docs::comment_start(rest, "#");
        c.text = std::string(trim(rest.substr(0, hash)));
        c.stated = true;
        std::string expected;
        while (k + 1 < b.lines.size() && !starts_with(b.lines[k + 1], "$ ")) expected += b.lines[++k] + "\n";
        c.expected = tidy(expected);
      }
      if (!starts_with(c.text, "versor ")) {
        std::cerr << name << ":" << c.line << ": a transcript runs only versor commands: " << c.text << "\n";
        std::exit(1);
      }
      out.push_back(c);
    }
  }
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  fs::path bin, source;
  std::vector<std::string> pages;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--bin" && i + 1 < argc)
      bin = fs::absolute(argv[++i]);
    else if (a == "--source" && i + 1 < argc)
      source = fs::absolute(argv[++i]);
    else
      pages.push_back(a);
  }
  if (bin.empty() || source.empty() || pages.empty()) {
    std::cerr << "usage: docs_commands --bin DIR --source DIR PAGE...\n";
    return 2;
  }
  if (!fs::exists(bin / "versor")) {
    std::cerr << "docs_commands: no versor in " << bin << "\n";
    return 2;
  }

  // One folder for the whole run, removed at the end; each command gets a fresh one inside it.
  std::string pattern = (fs::temp_directory_path() / "versor_docs_XXXXXX").string();
  if (!mkdtemp(pattern.data())) {
    std::cerr << "docs_commands: cannot make a temporary folder\n";
    return 2;
  }
  const fs::path root = pattern;

  int run = 0, failed = 0, left_out = 0;
  for (const auto& page : pages) {
    std::vector<Command> commands;
    try {
      commands = commands_of(source / page, page, left_out);
    } catch (const std::exception& e) {
      std::cerr << "docs_commands: " << e.what() << "\n";
      return 2;
    }
    for (const auto& c : commands) {
      const fs::path dir = root / ("c" + std::to_string(run));
      fs::create_directories(dir);
      fs::create_directory_symlink(source / "patches", dir / "patches");
      {
        std::ofstream deep(dir / "deep.vs", std::ios::binary);
        deep << std::string(100000, '(') << '1' << std::string(100000, ')') << '\n';
      }
      // at most a minute each: a server shown on a page would otherwise hold the test forever
      const std::string shell = "cd '" + dir.string() + "' && PATH='" + bin.string() + "':\"$PATH\" timeout -k 5 60 " +
                                c.text + " >stdout.txt 2>stderr.txt </dev/null";
      const int status = std::system(shell.c_str());
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
      ++run;
      const std::string err = tidy(slurp(dir / "stderr.txt")), out = tidy(slurp(dir / "stdout.txt"));
      const std::string shown = err.empty() ? out : out.empty() ? err : err + "\n" + out;
      const bool error_expected =
          c.stated && (starts_with(c.expected, "error:") || c.expected.find("\nerror:") != std::string::npos);
      std::string why;
      if (code == 124 || code == 137)
        why = "the command did not finish within 60 s (a server? mark its block <!-- not run: why -->)";
      else if (error_expected && code == 0)
        why = "the page shows an error, the command exits 0";
      else if (!error_expected && code != 0)
        why = "the command exits " + std::to_string(code);
      else if (c.stated && !matches(c.expected, shown))
        why = "the output is not the one the page shows";
      if (!why.empty()) {
        ++failed;
        std::cerr << c.page << ":" << c.line << ": " << c.text << "\n  " << why << "\n";
        if (c.stated) std::cerr << "  the page says:\n" << c.expected << "\n";
        std::cerr << "  the command prints:\n" << shown << "\n";
      }
    }
  }
  fs::remove_all(root);
  std::cout << "docs_commands: " << run << " commands run, " << failed << " failed; " << left_out
            << " blocks marked not run\n";
  return failed == 0 && run > 0 ? 0 : 1;
}
