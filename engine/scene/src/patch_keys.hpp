// The patch's key table: every section and key a patch file may hold, with its type, default, range (or
// allowed names), unit, a one-line description and an example. It is the one place these are written:
// the loader's checks and defaults (patch_read.cpp), its "did you mean" suggestions and docs/patch.md
// (patch_markdown(), checked by tests/scene/patch_docs_test.cpp) all come from it.
//
// A default is TOML text (`440`, `[0, 0, 1]`, `"sine"`), read by the loader exactly as if the patch had
// written it, so the defaults pass the same checks as the patch does.
//
//     const Section& voice = section("voice");
//     const Key* k = find_key(voice, "frequency");   // k->fallback == "440", k->unit == "Hz"
//     std::string why = range_problem(*k, 30000);    // "must be in (0, 24000] Hz"
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>

namespace versor::scene::detail {

enum class KeyType : std::uint8_t {
  number,                // a number or an expression (Given<double>)
  literal_number,        // a number as written (it fixes the clock: no expression)
  integer,               // a whole number (counts and sizes: they fix the structure before anything runs)
  boolean,               // true or false
  text,                  // any string
  name,                  // an identifier: a letter, then letters, digits or _
  reference,             // the name of an entity
  parameter,             // a parameter: name.parameter[.part]
  choice,                // one of `names`
  vector,                // [x, y, z], each part a number or an expression (range: of each part)
  vector_or_expression,  // [x, y, z], or an expression of the language for the whole vector
  integers,              // [a, b] or [a, b, c] (`parts`) whole numbers
  interval,              // [lo, hi], numbers or expressions
  numbers,               // a number, or a list of numbers (one per joint)
  vectors,               // a vector, or a list of vectors (one per joint)
  expression,            // always an expression of the language (Expr)
  generator,             // a table (the section `section`) or an expression of the rate
  table,                 // a table: the section `section`
  tables,                // an array of tables ([[entity.force]]): the section `section`
  texts,                 // a string or a list of strings
  reserved               // a table kept as TOML text for a later reader ([osc])
};

// The values a number may take: [lo, hi], either end open or infinite.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool power_of_two = false;  // integers: 16, 32, 64, ...
  [[nodiscard]] bool contains(double v) const noexcept;
  [[nodiscard]] bool bounded() const noexcept;
};

// The kinds of entity a key applies to (EntityKind's order), and the listener.
enum KindBit : std::uint8_t {
  frame_bit = 1,
  element_bit = 2,
  chain_bit = 4,
  fluid_bit = 8,
  hyper_fluid_bit = 16,
  mesh_bit = 32,
  sound_field_bit = 64,
  listener_bit = 128,
  every_entity = 127,
  every_frame = 255,  // every entity, and the listener
  field_bits = fluid_bit | hyper_fluid_bit
};

struct Key {
  std::string_view name{};
  KeyType type = KeyType::number;
  std::string_view fallback{};  // the default as TOML; empty: none (absent stays absent)
  Range range{};
  std::string_view unit{};
  std::string_view description{};
  std::string_view example{};                 // TOML: `key = value` (a table key: its header)
  std::span<const std::string_view> names{};  // choice: the allowed names, in the enumeration's order
  std::string_view section{};                 // generator, table(s): the section of its table
  std::uint8_t kinds = every_frame;           // [[entity]] and [listener]: where it applies
  bool required = false;
  std::string_view alias{};          // a second spelling (keyframes for keyframe)
  std::string_view shown_default{};  // the default in words, when the TOML text is not the whole story
  int parts = 3;                     // integers: how many
};

struct Section {
  std::string_view id;     // "voice", "render.camera", "twist": what find_key and section() take
  std::string_view title;  // "[[voice]]": how it is written (and named in messages)
  std::string_view description;
  std::span<const Key> keys;
};

// Every section, in the order docs/patch.md gives them.
[[nodiscard]] std::span<const Section> sections() noexcept;
// The section with this id (std::logic_error if none: a misspelt id is a bug of the loader).
[[nodiscard]] const Section& section(std::string_view id);
// The key of this name (or alias) in the section, or nullptr.
[[nodiscard]] const Key* find_key(const Section& s, std::string_view name) noexcept;
// Where the key sits in its section.
[[nodiscard]] std::size_t key_index(const Section& s, const Key& k) noexcept;

// "in [0, 1]", "> 0 m", "a power of two in [16, 2048] samples": what the range allows.
[[nodiscard]] std::string range_text(const Key& k);
// Empty when v is allowed; else "must be in [0, 1]" (with the unit).
[[nodiscard]] std::string range_problem(const Key& k, double v);
// "a number or an expression", "[x, y, z]", "one of sine, saw, ...": the key's type in words.
[[nodiscard]] std::string type_text(const Key& k);
// "frame, chain": the kinds of entity a key applies to.
[[nodiscard]] std::string kinds_text(std::uint8_t kinds);
// Names joined with ", ".
[[nodiscard]] std::string join(std::span<const std::string_view> names);

// The reserved names: entities and voices may not take them.
[[nodiscard]] std::span<const std::string_view> reserved_names() noexcept;

}  // namespace versor::scene::detail
