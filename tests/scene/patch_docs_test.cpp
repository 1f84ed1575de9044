// docs/patch.md cannot drift from the loader: its reference part is patch_reference() (the key table as
// Markdown), every ```toml block in it is a patch that loads, and every key's own example loads in its
// section. To regenerate the reference after changing the key table:
//     VERSOR_UPDATE_DOCS=1 build/tests/scene/scene_tests --gtest_filter='PatchDocs.*'
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <versor/scene/patch.hpp>

#include "patch_keys.hpp"

namespace {

namespace fs = std::filesystem;
using namespace versor::scene;

const fs::path docs = fs::path(VERSOR_SOURCE_DIR) / "docs/patch.md";
const std::string begin_mark = "<!-- reference begin -->\n";
const std::string end_mark = "<!-- reference end -->\n";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string all_errors(const LoadedPatch& p) {
  std::string out;
  for (const Diagnostic& d : p.errors) out += d.to_string() + "\n";
  return out;
}

TEST(PatchDocs, ReferenceIsTheKeyTable) {
  std::string text = read(docs);
  const std::size_t b = text.find(begin_mark), e = text.find(end_mark);
  ASSERT_NE(b, std::string::npos) << "docs/patch.md has no " << begin_mark;
  ASSERT_NE(e, std::string::npos) << "docs/patch.md has no " << end_mark;
  const std::size_t from = b + begin_mark.size();
  const std::string written = text.substr(from, e - from), wanted = patch_reference();
  if (written != wanted && std::getenv("VERSOR_UPDATE_DOCS")) {
    text.replace(from, e - from, wanted);
    std::ofstream(docs, std::ios::binary) << text;
    GTEST_SKIP() << "docs/patch.md rewritten from the key table";
  }
  EXPECT_EQ(written, wanted) << "docs/patch.md's reference is not the key table's: regenerate it with\n"
                                "  VERSOR_UPDATE_DOCS=1 build/tests/scene/scene_tests --gtest_filter='PatchDocs.*'";
}

// Every section and key is documented with a description and an example.
TEST(PatchDocs, EveryKeyHasADescriptionAndAnExample) {
  for (const detail::Section& s : detail::sections()) {
    EXPECT_FALSE(s.description.empty()) << s.id;
    for (const detail::Key& k : s.keys) {
      EXPECT_FALSE(k.description.empty()) << s.id << "." << k.name;
      EXPECT_FALSE(k.example.empty()) << s.id << "." << k.name;
      EXPECT_TRUE(k.example.starts_with(k.name) || k.example.starts_with("[")) << s.id << "." << k.name;
      EXPECT_TRUE(k.type != detail::KeyType::choice || !k.names.empty()) << s.id << "." << k.name;
      EXPECT_TRUE(k.fallback.empty() || !k.required) << s.id << "." << k.name << ": required keys have no default";
    }
  }
}

// The ```toml blocks of docs/patch.md, each with the line it starts on.
std::vector<std::pair<int, std::string>> toml_blocks(const std::string& text) {
  std::vector<std::pair<int, std::string>> out;
  std::istringstream in(text);
  std::string line, block;
  int number = 0, start = 0;
  bool inside = false;
  while (std::getline(in, line)) {
    ++number;
    if (!inside && line == "```toml") {
      inside = true;
      block.clear();
      start = number + 1;
    } else if (inside && line == "```") {
      inside = false;
      out.emplace_back(start, block);
    } else if (inside) {
      block += line + "\n";
    }
  }
  return out;
}

// Blocks that begin "# file: <path>" are written there (so includes between blocks work) in a folder
// with the repository's patches/layouts; every block then loads.
TEST(PatchDocs, EveryExampleBlockLoads) {
  const auto blocks = toml_blocks(read(docs));
  ASSERT_GE(blocks.size(), 5u);
  const fs::path folder = fs::temp_directory_path() / ("versor_patch_docs_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder / "layouts");
  for (const auto& entry : fs::directory_iterator(fs::path(VERSOR_SOURCE_DIR) / "patches/layouts"))
    fs::copy_file(entry.path(), folder / "layouts" / entry.path().filename());
  const std::string mark = "# file: ";
  for (const auto& [line, block] : blocks)
    if (block.starts_with(mark)) {
      const fs::path file = folder / block.substr(mark.size(), block.find('\n') - mark.size());
      fs::create_directories(file.parent_path());
      std::ofstream(file, std::ios::binary) << block;
    }
  for (const auto& [line, block] : blocks) {
    const LoadedPatch p = parse_patch(block, "docs/patch.md:" + std::to_string(line), folder);
    EXPECT_TRUE(p) << "the block at docs/patch.md:" << line << "\n" << block << all_errors(p);
  }
  fs::remove_all(folder);
}

// The TOML that puts a key's example in its section, with the section's required keys around it.
std::string in_section(const detail::Section& s, const detail::Key& k) {
  const std::string example(k.example);
  const auto unless = [&](const char* key, const char* line) {
    return k.name == key ? std::string() : std::string(line) + "\n";
  };
  const std::string id(s.id);
  if (id == "top") return example + "\n";
  if (id == "output" || id == "render" || id == "render.camera" || id == "listener")
    return "[" + id + "]\n" + example + "\n";
  if (id == "voice")
    return "[[voice]]\n" + unless("name", "name = 'v'") + unless("entity", "entity = 'e'") + example + "\n";
  if (id == "mapping")
    return "[[mapping]]\n" + unless("from", "from = 'e.speed'") + unless("to", "to = 'v.gain_db'") +
           unless("out", "out = [1, 2]") + example + "\n";
  if (id == "midi") {
    // gain belongs to notes bindings, on and off to note bindings
    const char* from = k.name == "gain"                    ? "from = 'notes'"
                       : k.name == "on" || k.name == "off" ? "from = 'note 60'"
                                                           : "from = 'cc 1'";
    return "[[midi]]\n" + unless("from", from) + unless("to", "to = 'v.gain_db'") + example + "\n";
  }
  if (id == "entity") {
    // The entity's kind: the first the key applies to (or, for `kind` itself, its example's).
    std::string kind = k.name == "kind" ? "chain" : "frame";
    if (k.kinds == detail::element_bit) kind = "element";
    if (k.kinds == detail::chain_bit) kind = "chain";
    if (k.kinds == detail::field_bits) kind = "fluid";
    if (k.kinds == detail::mesh_bit) kind = "mesh";
    if (k.kinds == detail::sound_field_bit) kind = "field";
    std::string out = "[[entity]]\n" + unless("name", "name = 'e'");
    if (k.name != "kind") out += "kind = '" + kind + "'\n";
    if (kind == "element") out += unless("element", "element = 'point(0, 0, 0)'");
    if (kind == "chain") out += unless("joints", "joints = 3");
    if (kind == "field") out += unless("file", "file = 'sounds/field_ambix.wav'");
    return out + example + "\n";
  }
  if (id == "keyframe")
    return "[[entity]]\nname = 'e'\n[[entity.keyframe]]\n" + unless("time", "time = 0") +
           unless("twist", "twist = 'dll(0, 1, 0, 0, 0, 0)'") + example + "\n";
  if (id == "force") return "[[entity]]\nname = 'e'\nkind = 'fluid'\n[[entity.force]]\n" + example + "\n";
  return "[[entity]]\nname = 'e'\n[entity." + id + "]\n" + example + "\n";  // twist, spin, damping
}

TEST(PatchDocs, EveryKeysExampleLoadsInItsSection) {
  const fs::path folder = fs::path(VERSOR_SCENE_TEST_DIR) / "good_patches";  // where parts/room.toml is
  int count = 0;
  for (const detail::Section& s : detail::sections())
    for (const detail::Key& k : s.keys) {
      // Table keys' examples are their headers: their sections' own keys are tried instead.
      if (k.type == detail::KeyType::table || k.type == detail::KeyType::tables) continue;
      if (s.id == "listener" && !(k.kinds & detail::listener_bit)) continue;
      const std::string text = in_section(s, k);
      const LoadedPatch p = parse_patch(text, "example.toml", folder);
      EXPECT_TRUE(p) << s.id << "." << k.name << ":\n" << text << all_errors(p);
      ++count;
    }
  EXPECT_GE(count, 100);
}

}  // namespace
