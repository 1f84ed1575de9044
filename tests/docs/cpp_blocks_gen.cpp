// cpp_blocks_gen: one Markdown page's ```cpp blocks as a C++ source file of the docs_cpp program
// (tests/docs/CMakeLists.txt runs it at build time). Each block becomes a function that docs_cpp runs:
//   - its #include lines are moved to the top of the file;
//   - a block with `int main(` is a whole program, kept at namespace scope, its main renamed;
//   - any other block is statements, the body of a function in which `using namespace versor::cga;`
//     holds (with <versor/cga.hpp> and the page's part headers included);
//   - a line declaring a variable whose comment states a value (doc_check.hpp) is followed by the check;
//   - `#line` keeps every line where the page has it, so errors point into the Markdown.
// A block marked `<!-- not compiled: why -->` is left out (the count is printed by docs_cpp).
//
//   cpp_blocks_gen --page /src/docs/geometry.md --name docs/geometry.md --out geometry.cpp
//                  [--headers versor/sim=/src/engine/sim/include/versor/sim] [--skip "why"]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "markdown.hpp"

namespace {

using versor::docs::trim;

// ---- the values a comment may state -------------------------------------------------------------

// A UTF-8 reader over a comment's value text.
struct Reader {
  std::string_view s;
  std::size_t i = 0;
  void space() {
    while (i < s.size() && s[i] == ' ') ++i;
  }
  bool eat(std::string_view t) {
    space();
    if (s.substr(i, t.size()) != t) return false;
    i += t.size();
    return true;
  }
  [[nodiscard]] bool done() {
    space();
    return i == s.size();
  }
};

// number := ['-' | '−'] atom { ('/' | '·' | '*') atom } ; atom := digits['.'digits] | 'π' | '√' atom | '½'
// | digits 'π'. decimals: the digits after the point of a single literal (for ≈), −1 otherwise.
std::optional<double> parse_atom(Reader& r, int& decimals) {
  r.space();
  if (r.eat("π")) return std::acos(-1.0);
  if (r.eat("½")) return 0.5;
  if (r.eat("√")) {
    int ignored = -1;
    const auto x = parse_atom(r, ignored);
    decimals = -1;
    if (!x) return std::nullopt;
    return std::sqrt(*x);
  }
  const std::size_t start = r.i;
  while (r.i < r.s.size() && std::isdigit(static_cast<unsigned char>(r.s[r.i]))) ++r.i;
  if (r.i == start) return std::nullopt;
  int d = 0;
  if (r.i < r.s.size() && r.s[r.i] == '.') {
    ++r.i;
    while (r.i < r.s.size() && std::isdigit(static_cast<unsigned char>(r.s[r.i]))) ++r.i, ++d;
  }
  double v = std::stod(std::string(r.s.substr(start, r.i - start)));
  decimals = d;
  if (r.s.substr(r.i, std::string_view("π").size()) == "π") {
    r.i += std::string_view("π").size();
    v *= std::acos(-1.0);
    decimals = -1;
  }
  return v;
}

std::optional<double> parse_number(Reader& r, int& decimals) {
  double sign = 1;
  if (r.eat("-") || r.eat("−")) sign = -1;
  auto v = parse_atom(r, decimals);
  if (!v) return std::nullopt;
  double x = sign * *v;
  for (;;) {
    int ignored = -1;
    if (r.eat("/")) {
      const auto d = parse_atom(r, ignored);
      if (!d) return std::nullopt;
      x /= *d;
    } else if (r.eat("·") || r.eat("*")) {
      const auto m = parse_atom(r, ignored);
      if (!m) return std::nullopt;
      x *= *m;
    } else {
      break;
    }
    decimals = -1;
  }
  return x;
}

std::string literal(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

struct Value {
  std::string cpp;       // the expected value as a C++ expression
  double tolerance = 0;  // 0: the default of doc_check.hpp
};

// One value: a number, point(x, y, z), [c] e1 | e2 | e3, nullopt.
std::optional<Value> parse_value(Reader& r, bool approximate) {
  r.space();
  const std::size_t mark = r.i;
  if (r.eat("nullopt")) return Value{"::versor::docs::Nullopt{}", 0};
  if (r.eat("point(")) {
    std::string args;
    for (int k = 0; k < 3; ++k) {
      int d = -1;
      const auto x = parse_number(r, d);
      if (!x || !r.eat(k < 2 ? "," : ")")) return std::nullopt;
      args += (k ? ", " : "") + literal(*x);
    }
    return Value{"::versor::cga::point(" + args + ")", 0};
  }
  // [c] eK
  double coefficient = 1;
  int d = -1;
  Reader probe = r;
  if (probe.eat("-") || probe.eat("−")) {
    coefficient = -1;
    r = probe;
  }
  Reader number = r;
  if (const auto c = parse_number(number, d); c && number.s.substr(number.i, 2) == " e") {
    coefficient *= *c;
    r = number;
  }
  r.space();
  if (r.s.substr(r.i, 1) == "e" && r.i + 1 < r.s.size() && r.s[r.i + 1] >= '1' && r.s[r.i + 1] <= '3' &&
      (r.i + 2 == r.s.size() || !std::isalnum(static_cast<unsigned char>(r.s[r.i + 2])))) {
    const int k = r.s[r.i + 1] - '1';
    r.i += 2;
    std::string args;
    for (int j = 0; j < 3; ++j) args += (j ? ", " : "") + literal(j == k ? coefficient : 0.0);
    return Value{"::versor::cga::Vec(" + args + ")", 0};
  }
  r.i = mark;
  d = -1;
  const auto x = parse_number(r, d);
  if (!x) return std::nullopt;
  Value v{literal(*x), 0};
  if (approximate) v.tolerance = d >= 0 ? 0.5 * std::pow(10.0, -d) : 1e-6 * std::max(1.0, std::abs(*x));
  return v;
}

struct Stated {
  std::vector<Value> values;  // one per declared name
  bool approximate = false;
};

// The value(s) a comment states: the whole comment, or what follows its last " = " or "≈".
std::optional<Stated> stated(std::string_view comment, std::size_t names) {
  std::vector<std::pair<std::string_view, bool>> candidates{{comment, false}};
  if (const auto eq = comment.rfind(" = "); eq != std::string_view::npos)
    candidates.emplace_back(comment.substr(eq + 3), false);
  if (const auto ap = comment.rfind("≈"); ap != std::string_view::npos)
    candidates.emplace_back(comment.substr(ap + std::string_view("≈").size()), true);
  for (auto [text, approximate] : candidates) {
    text = trim(text);
    if (text.substr(0, std::string_view("≈").size()) == "≈") {
      text.remove_prefix(std::string_view("≈").size());
      approximate = true;
    }
    Reader r{text};
    Stated s;
    s.approximate = approximate;
    bool ok = true;
    for (std::size_t k = 0; k < names && ok; ++k) {
      if (k > 0 && !r.eat(",") && !r.eat("and")) ok = false;
      if (!ok) break;
      const auto v = parse_value(r, approximate);
      if (!v)
        ok = false;
      else
        s.values.push_back(*v);
    }
    if (ok && r.done()) return s;
  }
  return std::nullopt;
}

// The names a line of code declares: `Type name = …;`, `Type name(…);`, `auto [a, b] = …;`.
std::vector<std::string> declared(std::string_view code) {
  static const std::regex binding(R"(^auto\s*(?:const\s*)?&?\s*\[\s*(\w+)\s*,\s*(\w+)\s*\]\s*=)");
  static const std::regex plain(
      R"(^(?:(?:const|constexpr|static)\s+)*([A-Za-z_][\w:]*(?:<[^=;]*>)?[&*]?)\s+([A-Za-z_]\w*)\s*(?:=|\(|\{))");
  const std::string s(code);
  std::smatch m;
  if (std::regex_search(s, m, binding)) return {m[1], m[2]};
  if (std::regex_search(s, m, plain)) {
    static const std::vector<std::string> keywords{"return",    "else",  "if",     "for", "while", "using",
                                                   "namespace", "throw", "delete", "new", "case",  "goto"};
    if (std::find(keywords.begin(), keywords.end(), m[1].str()) == keywords.end()) return {m[2]};
  }
  return {};
}

std::string escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '\\' || c == '"') out += '\\';
    out += c;
  }
  return out;
}

int generate(const std::filesystem::path& page, const std::string& name, const std::filesystem::path& out_path,
             const std::vector<std::pair<std::string, std::filesystem::path>>& header_dirs, const std::string& skip) {
  std::ifstream in(page, std::ios::binary);
  if (!in) {
    std::cerr << "cpp_blocks_gen: cannot read " << page << "\n";
    return 1;
  }
  std::stringstream text;
  text << in.rdbuf();
  const auto blocks = versor::docs::fenced_blocks(text.str());

  std::string id = "page_";
  for (const char c : name) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';

  std::ostringstream head, body;
  head << "// Generated from " << name << " by tests/docs/cpp_blocks_gen.cpp: edit the page, not this file.\n"
       << "#include <array>\n#include <cmath>\n#include <iostream>\n#include <span>\n#include <string>\n"
       << "#include <string_view>\n#include <vector>\n\n#include \"doc_check.hpp\"\n";
  std::vector<std::string> registered;
  int left_out = 0, checks = 0;
  const bool any = std::any_of(blocks.begin(), blocks.end(), [](const auto& b) { return b.info == "cpp"; });
  if (!skip.empty()) {
    body << "// " << name << ": not compiled in this build (" << skip << ")\n";
  } else if (any) {
    head << "#include <versor/cga.hpp>\n";
    for (const auto& [prefix, dir] : header_dirs) {
      std::vector<std::string> headers;
      for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.is_regular_file() && entry.path().extension() == ".hpp")
          headers.push_back(prefix + "/" + entry.path().filename().string());
      std::sort(headers.begin(), headers.end());
      for (const auto& h : headers) head << "#include <" << h << ">\n";
    }
  }
  int index = 0;
  for (const auto& b : blocks) {
    if (b.info != "cpp" || !skip.empty()) continue;
    ++index;
    if (!b.not_compiled.empty()) {
      ++left_out;
      body << "// " << name << ":" << b.first_line << ": not compiled: " << b.not_compiled << "\n";
      continue;
    }
    const bool program = std::any_of(b.lines.begin(), b.lines.end(),
                                     [](const std::string& l) { return l.find("int main(") != std::string::npos; });
    const std::string fn = "block_" + std::to_string(index);
    if (program)
      body << "namespace " << id << "_" << fn << " {\n#define main doc_main\n";
    else
      body << "void " << id << "_" << fn << "() {\n  using namespace versor::cga;\n";
    bool line_valid = false;
    for (std::size_t k = 0; k < b.lines.size(); ++k) {
      const std::string& line = b.lines[k];
      const int number = b.first_line + static_cast<int>(k);
      if (std::regex_search(line, std::regex(R"(^\s*#\s*include\s*[<"])"))) {
        head << "#line " << number << " \"" << name << "\"\n" << line << "\n";
        line_valid = false;
        continue;
      }
      if (!line_valid) body << "#line " << number << " \"" << name << "\"\n";
      body << line << "\n";
      line_valid = true;
      if (program) continue;
      const std::size_t slash = versor::docs::comment_start(line, "//");
      if (slash == std::string::npos) continue;
      const std::string_view code = trim(std::string_view(line).substr(0, slash));
      const std::string_view comment = trim(std::string_view(line).substr(slash + 2));
      if (code.empty() || code.back() != ';') continue;
      const auto names = declared(code);
      if (names.empty()) continue;
      const auto s = stated(comment, names.size());
      if (!s) continue;
      for (std::size_t j = 0; j < names.size(); ++j) {
        body << "  ::versor::docs::check(" << names[j] << ", " << s->values[j].cpp << ", "
             << literal(s->values[j].tolerance) << ", " << (s->approximate ? "true" : "false") << ", \"" << name
             << "\", " << number << ", \"" << escape(comment) << "\");\n";
        ++checks;
      }
      line_valid = false;
    }
    if (program)
      body << "#undef main\n}  // namespace\n";
    else
      body << "}\n";
    registered.push_back("{\"" + name + "\", " + std::to_string(b.first_line) + ", &" +
                         (program ? id + "_" + fn + "::doc_main_entry" : id + "_" + fn) + "}");
    if (program)
      body << "namespace " << id << "_" << fn
           << " {\nvoid doc_main_entry() {\n  if (::versor::docs::run_main(&doc_main) != 0) "
           << "::versor::docs::fail(\"" << name << "\", " << b.first_line
           << ", \"the program's main returned non-zero\");\n}\n}  // namespace\n";
  }
  body << "namespace {\n[[maybe_unused]] const int " << id << "_blocks = ::versor::docs::register_blocks({";
  for (std::size_t k = 0; k < registered.size(); ++k) body << (k ? ", " : "") << registered[k];
  body << "});\n[[maybe_unused]] const int " << id << "_left_out = ::versor::docs::left_out(" << left_out
       << ");\n}  // namespace\n";

  const std::string content = head.str() + body.str();
  // Written only when it changes, so that an edit of another part of the page rebuilds nothing.
  std::ifstream old(out_path, std::ios::binary);
  std::stringstream previous;
  if (old) previous << old.rdbuf();
  if (!old || previous.str() != content) {
    std::ofstream out(out_path, std::ios::binary);
    out << content;
    if (!out) {
      std::cerr << "cpp_blocks_gen: cannot write " << out_path << "\n";
      return 1;
    }
  }
  std::cout << name << ": " << registered.size() << " C++ blocks, " << checks << " value comments, " << left_out
            << " marked not compiled\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path page, out;
  std::string name, skip;
  std::vector<std::pair<std::string, std::filesystem::path>> headers;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--page") {
      page = value;
    } else if (key == "--name") {
      name = value;
    } else if (key == "--out") {
      out = value;
    } else if (key == "--skip") {
      skip = value;
    } else if (key == "--headers") {
      const auto eq = value.find('=');
      if (eq == std::string::npos) {
        std::cerr << "cpp_blocks_gen: --headers takes prefix=folder, got '" << value << "'\n";
        return 2;
      }
      headers.emplace_back(value.substr(0, eq), value.substr(eq + 1));
    } else {
      std::cerr << "cpp_blocks_gen: unknown option '" << key << "'\n";
      return 2;
    }
  }
  if (page.empty() || out.empty() || name.empty()) {
    std::cerr << "usage: cpp_blocks_gen --page FILE --name NAME --out FILE [--headers PREFIX=DIR]... [--skip WHY]\n";
    return 2;
  }
  return generate(page, name, out, headers, skip);
}
