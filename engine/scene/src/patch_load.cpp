// load_patch and parse_patch (patch.hpp): the files (the top one and its includes, read first), each
// section read against the key table (patch_keys.hpp) with TableReader (patch_read.hpp), the checks that
// look at several keys or the whole patch, every error collected and sorted by place.
//
// Includes are layers: the entities, voices and mappings of every file in include order (an include
// before the file that includes it), and the sections [output], [render], [render.camera] and
// [listener] read layer over layer, so the including file's keys win, key by key; a key's value (an
// inline table such as twist or damping included) is replaced whole.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <tuple>
#include <versor/runtime/error.hpp>
#include <versor/runtime/evaluator.hpp>

#include "patch_keys.hpp"
#include "patch_read.hpp"
#include "versor/scene/patch.hpp"

namespace versor::scene {
namespace fs = std::filesystem;

namespace detail {
namespace {

const toml::table& nothing() {
  static const toml::table empty;
  return empty;
}

std::string quote(std::string_view s) {
  std::string out;  // (appends: GCC 12's false -Wrestrict on "'" + s + "'", its bug 105651)
  out.append("'").append(s).append("'");
  return out;
}

std::string place(const Where& at) { return at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column); }

bool literal(const Given<double>& g) { return g.expr.empty(); }

// A required key: "[[voice]] has no 'entity': the entity it sounds from" (unless an unknown key of the
// table is its misspelling, which its own message names).
void missing(TableReader& r, std::string_view key) {
  if (r.misspelt(key)) return;
  const Key* k = find_key(r.key_section(), key);
  r.context().error(r.at(), r.title() + " has no " + quote(key) + ": " + std::string(k ? k->description : ""));
}

// --- generators, entities, the listener ------------------------------------------------------------

bool expression_of(Context& c, const toml::node& n, const std::string& what, Expr& out) {
  const std::string& s = n.as_string()->get();
  if (s.find_first_not_of(" \t\r\n") == std::string::npos) {
    c.error(c.where(n), what + " is an empty expression");
    return false;
  }
  out = {s, c.inside_quotes(n)};
  return true;
}

// Given whole and literal, an axis is a direction: not zero.
void check_axis(TableReader& r, const Triple& axis) {
  if (!r.has("axis") || !r.clean("axis")) return;
  if (literal(axis[0]) && literal(axis[1]) && literal(axis[2]) && axis[0].value == 0 && axis[1].value == 0 &&
      axis[2].value == 0)
    r.context().error(r.place("axis"),
                      r.label(*find_key(r.key_section(), "axis")) + " must not be [0, 0, 0]: it is a direction");
}

void read_twist_table(TableReader& r, TwistSpec& t) {
  r.vector("axis", t.axis);
  r.vector("through", t.through);
  r.number("speed", t.speed);
  r.number("pitch", t.pitch);
  check_axis(r, t.axis);
}

void read_spin_table(TableReader& r, SpinSpec& s) {
  r.vector("axis", s.axis);
  r.number("speed", s.speed);
  check_axis(r, s.axis);
}

// twist = { ... } or [entity.twist], or twist = "<expression of the rate>"; a value replaces the whole.
template <class Spec, class ReadTable>
void generator(TableReader& r, std::string_view key, Spec& out, Expr Spec::*expression, ReadTable read_table) {
  const TableReader::Found f = r.get(key);
  if (!f && !r.defaults()) return;
  const toml::table* t = f ? f.node->as_table() : &nothing();
  if (f && !t && !f.node->is_string()) {
    r.context().error(r.context().where(*f.node),
                      quote(key) + " must be a table or an expression, found " + found_text(*f.node));
    return;
  }
  Spec fresh;
  TableReader sub(r.context(), t ? *t : nothing(), section(key), r.sub_title(key, false), true);
  sub.set_prefix(std::string(key) + ".");
  read_table(sub, fresh);
  sub.finish();
  if (f && !t && !expression_of(r.context(), *f.node, quote(key), fresh.*expression)) return;
  fresh.given = f.given;
  out = std::move(fresh);
}

void read_keyframes(TableReader& r, GeneratorsSpec& g) {
  const std::vector<const toml::table*> list = r.tables("keyframe");
  if (!r.has("keyframe")) return;
  g.keyframes.clear();
  for (const toml::table* t : list) {
    TableReader k(r.context(), *t, section("keyframe"), r.sub_title("keyframe", true), true);
    k.set_prefix("keyframe.");
    KeyframeSpec& kf = g.keyframes.emplace_back();
    kf.at = k.at();
    k.number("time", kf.time);
    k.expression("twist", kf.twist);
    if (!kf.time.given) missing(k, "time");
    if (!k.has("twist")) missing(k, "twist");
    k.finish();
  }
  // Literal times must increase (an expression's value is the builder's to check).
  const KeyframeSpec* last = nullptr;
  for (const KeyframeSpec& kf : g.keyframes) {
    if (!kf.time.given || !literal(kf.time)) continue;
    if (last && kf.time.value <= last->time.value)
      r.context().error(kf.time.at, "keyframe times must increase: " + number_to_text(kf.time.value) + " comes after " +
                                        number_to_text(last->time.value));
    last = &kf;
  }
}

void read_forces(TableReader& r, EntitySpec& e) {
  const std::vector<const toml::table*> list = r.tables("force");
  if (!r.has("force")) return;
  e.forces.clear();
  for (const toml::table* t : list) {
    TableReader k(r.context(), *t, section("force"), r.sub_title("force", true), true);
    k.set_prefix("force.");
    ForceSpec& f = e.forces.emplace_back();
    f.at = k.at();
    k.vector("position", f.position);
    k.vector_or_expression("vector", f.vector, f.vector_expr);
    k.number("radius", f.radius);
    k.finish();
  }
}

// The keys of a frame (placement, motion, picture) and of each kind: [[entity]] and [listener].
fs::path folder_of(const Context& c, const Where& at);

void read_entity_keys(TableReader& r, EntitySpec& e) {
  Context& c = r.context();
  r.vector("position", e.position);
  r.vector("axis", e.axis);
  r.number("angle", e.angle);
  r.number("size", e.size);
  check_axis(r, e.axis);
  r.name("parent", e.parent, &e.parent_at);
  r.name("carrier", e.carrier, &e.carrier_at);

  GeneratorsSpec& g = e.generators;
  generator(r, "twist", g.twist, &TwistSpec::line, read_twist_table);
  generator(r, "spin", g.spin, &SpinSpec::generator, read_spin_table);
  r.vector("move", g.move);
  r.vector("boost", g.boost);
  r.number("scale", g.scale);
  if (const toml::table* d = r.table("damping")) {
    TableReader k(c, *d, section("damping"), r.sub_title("damping", false), true);
    k.set_prefix("damping.");
    k.number("twist", g.twist_damping);
    k.number("spin", g.spin_damping);
    k.number("move", g.move_damping);
    k.number("boost", g.boost_damping);
    k.number("scale", g.scale_damping);
    k.finish();
  }
  read_keyframes(r, g);
  r.choice("interpolation", g.interpolation);
  r.boolean("loop", g.loop);

  r.expression("element", e.element);

  r.integer("joints", e.joints);
  r.vectors("links", e.links);
  r.numbers("limits", e.limits);
  r.expression("target", e.target);

  r.integers("cells", e.cells);
  r.number("spacing", e.spacing);
  r.vector("origin", e.origin);
  r.number("viscosity", e.viscosity);
  read_forces(r, e);

  r.choice("shape", e.shape);
  r.integers("resolution", e.resolution);
  r.number("radius", e.radius);
  r.number("minor_radius", e.minor_radius);
  r.name("field", e.field, &e.field_at);

  r.text("file", e.file, &e.file_at);
  r.choice("input", e.input);
  r.choice("weight", e.weight);
  r.number("gain_db", e.gain_db);
  r.number("rapidity", e.rapidity);
  r.vector("toward", e.toward);
  r.boolean("repeat", e.repeat);
  r.boolean("moves_voices", e.moves_voices);

  r.vector("color", e.color);
  r.number("alpha", e.alpha);
  r.number("line_width", e.line_width);
  r.boolean("visible", e.visible);
  r.number("trail", e.trail);
  r.integer("members", e.members);
  r.interval("family", e.family);
}

// --- families: one [[entity]] made `members` times --------------------------------------------------

// `lambda` (a whole identifier) in the text replaced by (value).
void substitute(std::string& text, double value) {
  constexpr std::string_view word = "lambda";
  const auto part = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; };
  char number[40];
  std::snprintf(number, sizeof number, "(%.17g)", value);
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at)) {
    const std::size_t end = at + word.size();
    if ((at > 0 && (part(text[at - 1]) || text[at - 1] == '.')) || (end < text.size() && part(text[end]))) {
      at = end;
      continue;
    }
    text.replace(at, word.size(), number);
    at += std::strlen(number);
  }
}
void substitute(Expr& e, double v) {
  if (!e.empty()) substitute(e.text, v);
}
void substitute(Given<double>& g, double v) { substitute(g.expr, v); }
void substitute(Triple& t, double v) {
  for (auto& g : t) substitute(g, v);
}

// The members of a family, each with its own name and value of lambda in every expression it holds.
std::vector<EntitySpec> members_of(const EntitySpec& e) {
  std::vector<EntitySpec> out;
  const int n = e.members;
  // an end written as an expression (`2 * pi`) is a constant: evaluated here, once
  const auto end = [](const Number& x) {
    if (x.expr.empty()) return x.value;
    runtime::Session session;
    const auto v = session.run(x.expr.text);
    return v && v->is_scalar() ? v->get(0) : x.value;
  };
  const double lo = end(e.family[0]), hi = end(e.family[1]);
  for (int k = 0; k < n; ++k) {
    EntitySpec m = e;
    m.members = 1;
    m.name = e.name + "_" + std::to_string(k);
    const double v = n > 1 ? lo + (hi - lo) * k / (n - 1) : lo;
    substitute(m.element, v);
    substitute(m.target, v);
    substitute(m.position, v);
    substitute(m.axis, v);
    substitute(m.angle, v);
    substitute(m.size, v);
    for (auto& c : m.color) substitute(c, v);
    substitute(m.alpha, v);
    substitute(m.line_width, v);
    auto& g = m.generators;
    substitute(g.twist.axis, v);
    substitute(g.twist.through, v);
    substitute(g.twist.speed, v);
    substitute(g.twist.pitch, v);
    substitute(g.twist.line, v);
    substitute(g.spin.axis, v);
    substitute(g.spin.speed, v);
    substitute(g.spin.generator, v);
    substitute(g.move, v);
    substitute(g.boost, v);
    substitute(g.scale, v);
    for (auto& f : g.keyframes) substitute(f.twist, v);
    out.push_back(std::move(m));
  }
  return out;
}

constexpr std::array<std::string_view, 7> kind_names{"frame",       "element", "chain", "fluid",
                                                     "hyper_fluid", "mesh",    "field"};

EntitySpec read_entity(Context& c, const toml::table& t) {
  EntitySpec e;
  TableReader r(c, t, section("entity"), "[[entity]]", true);
  e.at = r.at();
  r.name("name", e.name, &e.name_at);
  int kind = 0;
  r.choice("kind", kind);
  if (!r.has("kind") && r.has("element")) kind = static_cast<int>(EntityKind::element);
  e.kind = static_cast<EntityKind>(kind);
  const std::string kind_name(kind_names[static_cast<std::size_t>(kind)]);
  r.set_kinds(static_cast<std::uint8_t>(1u << kind));
  r.set_subject((e.name.empty() ? std::string("this entity") : quote(e.name)) + " is a " + kind_name + " (kind = \"" +
                kind_name + "\")");
  read_entity_keys(r, e);

  if (!r.has("name")) missing(r, "name");
  if (e.kind == EntityKind::element && !r.has("element")) missing(r, "element");
  if (e.kind == EntityKind::chain) {
    if (!r.has("joints")) missing(r, "joints");
    const auto count = [&](std::size_t n, std::string_view key) {
      if (!r.has(key) || !r.clean(key) || !r.clean("joints")) return;
      if (e.joints > 0 && n != 1 && n != static_cast<std::size_t>(e.joints))
        c.error(r.place(key), quote(key) + " must give one for all joints or one per joint (" +
                                  std::to_string(e.joints) + "), found " + std::to_string(n));
    };
    count(e.links.size(), "links");
    count(e.limits.size(), "limits");
  }
  if (e.kind == EntityKind::sound_field) {
    if (e.input == FieldInput::file && !r.has("file")) missing(r, "file");
    if (!e.file.empty()) {
      const fs::path p = folder_of(c, e.file_at) / e.file;
      if (fs::exists(p))
        e.file_path = p.lexically_normal();
      else
        c.error(e.file_at, "sound field file '" + e.file + "' not found (a path is relative to the patch's folder)");
    }
  }
  if (e.kind == EntityKind::fluid || e.kind == EntityKind::hyper_fluid) {
    const long long cells = 1LL * e.cells[0] * e.cells[1] * e.cells[2];
    if (cells > 4194304LL && r.clean("cells"))
      c.error(r.place("cells"), "'cells' must hold at most 4194304 cells in all, found " + std::to_string(cells));
  }
  r.finish();
  return e;
}

// --- voices, mappings ------------------------------------------------------------------------------

VoiceSpec read_voice(Context& c, const toml::table& t) {
  VoiceSpec v;
  TableReader r(c, t, section("voice"), "[[voice]]", true);
  v.at = r.at();
  r.name("name", v.name, &v.name_at);
  r.name("entity", v.entity, &v.entity_at);
  r.integer("joint", v.joint);
  r.choice("waveform", v.waveform);
  r.number("frequency", v.frequency);
  r.number("gain_db", v.gain_db);
  r.number("fm_ratio", v.fm_ratio);
  r.number("fm_index", v.fm_index);
  r.number("attack", v.attack);
  r.number("decay", v.decay);
  r.number("sustain", v.sustain);
  r.number("release", v.release);
  r.number("glide", v.glide);
  r.number("spread", v.spread);
  r.number("directivity", v.directivity);
  r.boolean("air_absorption", v.air_absorption);
  r.integer("seed", v.seed);
  if (!r.has("name")) missing(r, "name");
  if (!r.has("entity")) missing(r, "entity");
  r.finish();
  return v;
}

MappingSpec read_mapping(Context& c, const toml::table& t) {
  MappingSpec m;
  TableReader r(c, t, section("mapping"), "[[mapping]]", true);
  m.at = r.at();
  r.expression("from", m.from);
  r.name("to", m.to, &m.to_at);
  r.interval("in", m.in);
  r.interval("out", m.out);
  Where curve_at;
  r.choice("curve", m.curve, &curve_at);
  r.number("exponent", m.exponent);
  r.boolean("clamp", m.clamp);
  r.number("smooth", m.smooth);
  if (!r.has("from")) missing(r, "from");
  if (!r.has("to")) missing(r, "to");
  if (r.clean("in") && literal(m.in[0]) && literal(m.in[1]) && m.in[0].value == m.in[1].value)
    c.error(r.place("in"), "'in' must be two different numbers, found [" + number_to_text(m.in[0].value) + ", " +
                               number_to_text(m.in[1].value) + "]");
  if (m.curve == Curve::exponential && r.clean("out") && literal(m.out[0]) && literal(m.out[1]) &&
      !(m.out[0].value * m.out[1].value > 0))
    c.error(r.has("out") ? r.place("out") : curve_at,
            "curve 'exponential' needs 'out' of one sign (equal ratios never reach 0), found [" +
                number_to_text(m.out[0].value) + ", " + number_to_text(m.out[1].value) + "]");
  r.finish();
  return m;
}

// --- MIDI bindings ---------------------------------------------------------------------------------

constexpr std::array<std::string_view, 8> midi_sources{"cc",   "cc14",       "note", "notes",
                                                       "bend", "aftertouch", "poly", "program"};

// `from`: a word of midi_sources, then a number for cc (0–127), cc14 (0–31), note and poly (0–127).
void read_midi_source(Context& c, const toml::node& node, const std::string& text, MidiSpec& m) {
  const Where at = c.inside_quotes(node);
  std::string_view s(text);
  const auto blank = [](char ch) { return ch == ' ' || ch == '\t'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  std::size_t end = 0;
  while (end < s.size() && !blank(s[end])) ++end;
  const std::string_view word = s.substr(0, end), rest_raw = s.substr(end);
  std::string_view rest = rest_raw;
  while (!rest.empty() && blank(rest.front())) rest.remove_prefix(1);
  if (word.empty()) {
    c.error(at,
            "'from' names no MIDI source: expected cc N, cc14 N, note N, notes, bend, aftertouch, poly N or "
            "program");
    return;
  }
  const auto found = std::find(midi_sources.begin(), midi_sources.end(), word);
  if (found == midi_sources.end()) {
    std::string message = "unknown MIDI source " + quote(word);
    const std::string_view near = runtime::nearest_name(word, midi_sources.data(), midi_sources.size());
    if (!near.empty()) message += " (did you mean " + quote(near) + "?)";
    c.error(at, message + ": expected cc N, cc14 N, note N, notes, bend, aftertouch, poly N or program");
    return;
  }
  const auto source = static_cast<MidiSource>(found - midi_sources.begin());
  const char* what = source == MidiSource::cc || source == MidiSource::cc14 ? "a controller" : "a note";
  if (!midi_source_numbered(source)) {
    if (!rest.empty())
      c.error(at, quote(word) + " takes no number, found " + quote(text) + " (write \"" + std::string(word) + "\")");
    else
      m.source = source;
    return;
  }
  if (rest.empty()) {
    c.error(at, quote(word) + " needs " + what + " number: \"" + std::string(word) + " " +
                    (source == MidiSource::cc14 ? "1"
                     : source == MidiSource::cc ? "7"
                                                : "60") +
                    "\"");
    return;
  }
  int n = 0;
  const auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), n);
  if (ec != std::errc() || ptr != rest.data() + rest.size()) {
    c.error(at, quote(word) + " needs " + what + " number (a whole number), found " + quote(rest));
    return;
  }
  const int top = source == MidiSource::cc14 ? 31 : 127;
  if (n < 0 || n > top) {
    c.error(at, std::string(what).substr(2) + " " + std::to_string(n) + " of " + quote(word) + " must be in [0, " +
                    std::to_string(top) + "]" +
                    (source == MidiSource::cc14 ? " (the MSB's controller; its LSB is controller N + 32)" : ""));
    return;
  }
  m.source = source;
  m.number = n;
}

MidiSpec read_midi(Context& c, const toml::table& t) {
  MidiSpec m;
  TableReader r(c, t, section("midi"), "[[midi]]", true);
  m.at = r.at();
  std::string from;
  const std::size_t errors_before = c.errors.size();
  r.text("from", from, &m.from_at);
  const bool from_read = r.has("from") && c.errors.size() == errors_before;
  if (from_read) read_midi_source(c, *t.get("from"), from, m);
  r.integer("channel", m.channel);
  r.text("port", m.port);
  r.name("to", m.to, &m.to_at);
  r.name("gain", m.gain, &m.gain_at);
  r.interval("out", m.out);
  Where curve_at;
  r.choice("curve", m.curve, &curve_at);
  r.number("exponent", m.exponent);
  r.number("smooth", m.smooth);
  r.number("on", m.on);
  r.number("off", m.off);
  if (!r.has("from")) missing(r, "from");
  if (!r.has("to")) missing(r, "to");
  if (from_read && c.errors.size() == errors_before) {
    const bool notes = m.source == MidiSource::notes, note = notes || m.source == MidiSource::note;
    if (r.has("gain") && !notes)
      c.error(r.place("gain"), "'gain' is a key of notes bindings (from = \"notes\"): the velocity's parameter");
    for (const char* key : {"on", "off"}) {
      if (!r.has(key)) continue;
      if (!note)
        c.error(r.place(key), quote(key) + " is a key of note bindings (from = \"note N\" or \"notes\")");
      else if (notes && !r.has("gain"))
        c.error(r.place(key), quote(key) + " of a notes binding needs 'gain': the parameter it sets");
    }
  }
  if (m.curve == Curve::exponential && r.has("out") && r.clean("out") && literal(m.out[0]) && literal(m.out[1]) &&
      !(m.out[0].value * m.out[1].value > 0))
    c.error(r.place("out"), "curve 'exponential' needs 'out' of one sign (equal ratios never reach 0), found [" +
                                number_to_text(m.out[0].value) + ", " + number_to_text(m.out[1].value) + "]");
  r.finish();
  return m;
}

// --- [output], [render], [listener]: read layer over layer -------------------------------------------

struct OutputPlaces {
  Where decode, sofa;
};

void read_output_keys(TableReader& r, OutputSpec& o, OutputPlaces& at) {
  r.choice("spatialiser", o.spatialiser, &o.spatialiser_at);
  r.integer("order", o.order);
  r.text("layout", o.layout, &o.layout_at);
  if (r.has("decode")) at.decode = r.context().where(*r.get("decode").node);
  r.boolean("decode", o.decode);
  r.text("device", o.device);
  r.text("host_api", o.host_api);
  r.integer("sample_rate", o.sample_rate);
  r.integer("block_size", o.block_size);
  r.number("gain_db", o.gain_db);
  r.text("sofa", o.sofa, &at.sofa);
  r.choice("distance_law", o.distance_law);
  r.number("reference_distance", o.reference_distance);
  r.number("maximum_distance", o.maximum_distance);
  r.number("speed_of_sound", o.speed_of_sound);
  r.boolean("doppler", o.doppler);
}

fs::path folder_of(const Context& c, const Where& at) {
  for (const SourceFile& f : c.files)
    if (f.name == at.file) return f.folder;
  return c.top_folder;
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// A layout name: layouts/<name>.toml or patches/layouts/<name>.toml in the patch's folder or one above it.
// A path (with a / or ending in .toml): relative to the file that names it.
void resolve_layout(Context& c, OutputSpec& o) {
  const fs::path folder = folder_of(c, o.layout_at);
  const bool is_path = o.layout.find('/') != std::string::npos || o.layout.ends_with(".toml");
  if (is_path) {
    const fs::path p = folder / o.layout;
    if (is_file(p))
      o.layout_file = p.lexically_normal();
    else
      c.error(o.layout_at, "layout file '" + o.layout + "' not found (a path is relative to the patch's folder)");
    return;
  }
  fs::path nearest_folder;
  for (fs::path dir = folder;; dir = dir.parent_path()) {
    for (const char* sub : {"layouts", "patches/layouts"}) {
      const fs::path candidate = dir / sub / (o.layout + ".toml");
      if (is_file(candidate)) {
        o.layout_file = candidate.lexically_normal();
        return;
      }
      std::error_code ec;
      if (nearest_folder.empty() && fs::is_directory(dir / sub, ec)) nearest_folder = dir / sub;
    }
    if (dir == dir.parent_path() || dir.empty()) break;
  }
  std::string message = "layout '" + o.layout + "' not found";
  if (!nearest_folder.empty()) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(nearest_folder, ec))
      if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    const std::vector<std::string_view> views(names.begin(), names.end());
    const std::string_view near = runtime::nearest_name(o.layout, views.data(), views.size());
    if (!near.empty()) message += " (did you mean " + quote(near) + "?)";
    message += ": the layouts are " + join(views);
  } else {
    message += ": no layouts/ or patches/layouts/ folder in the patch's folder or above it";
  }
  c.error(o.layout_at, message);
}

void read_output(Context& c, const std::vector<const toml::table*>& layers, OutputSpec& o) {
  OutputPlaces at;
  {
    TableReader r(c, nothing(), section("output"), "[output]", true);
    read_output_keys(r, o, at);
    r.finish();
  }
  for (const toml::table* t : layers) {
    TableReader r(c, *t, section("output"), "[output]", false);
    read_output_keys(r, o, at);
    r.finish();
  }
  using S = SpatialiserName;
  if (o.spatialiser == S::vbap && o.layout.empty())
    c.error(o.spatialiser_at, "spatialiser 'vbap' needs a layout (layout = \"quad\": a name in patches/layouts)");
  if (o.spatialiser == S::ambisonics && o.decode && o.layout.empty())
    c.error(at.decode, "decode = true needs a layout to decode to (layout = \"cube\": a name in patches/layouts)");
  if (!o.layout.empty()) resolve_layout(c, o);
  if (!o.sofa.empty()) {
    const fs::path p = folder_of(c, at.sofa) / o.sofa;
    if (is_file(p))
      o.sofa_file = p.lexically_normal();
    else
      c.error(at.sofa, "SOFA file '" + o.sofa + "' not found (a path is relative to the patch's folder)");
  }
  if (literal(o.reference_distance) && literal(o.maximum_distance) &&
      !(o.maximum_distance.value > o.reference_distance.value))
    c.error(o.maximum_distance.given ? o.maximum_distance.at : o.reference_distance.at,
            "'maximum_distance' must be above 'reference_distance' (" + number_to_text(o.reference_distance.value) +
                " m), found " + number_to_text(o.maximum_distance.value));
}

void read_render_keys(TableReader& r, RenderSpec& s) {
  r.integers("size", s.size);
  r.literal_number("fps", s.fps);
  r.vector("background", s.background);
  if (const toml::table* t = r.table("camera")) {
    TableReader k(r.context(), *t, section("render.camera"), "[render.camera]", r.defaults());
    k.set_prefix("camera.");
    k.vector("position", s.camera.position);
    k.vector("target", s.camera.target);
    k.number("fov", s.camera.fov);
    k.name("entity", s.camera.entity, &s.camera.entity_at);
    k.finish();
  }
}

void read_render(Context& c, const std::vector<const toml::table*>& layers, RenderSpec& s) {
  {
    TableReader r(c, nothing(), section("render"), "[render]", true);
    read_render_keys(r, s);
    r.finish();
  }
  for (const toml::table* t : layers) {
    TableReader r(c, *t, section("render"), "[render]", false);
    read_render_keys(r, s);
    r.finish();
  }
}

void read_listener(Context& c, const std::vector<const toml::table*>& layers, EntitySpec& e) {
  e.name = "listener";
  e.kind = EntityKind::frame;
  {
    TableReader r(c, nothing(), section("listener"), "[listener]", true, listener_bit);
    read_entity_keys(r, e);
    r.finish();
  }
  for (const toml::table* t : layers) {
    TableReader r(c, *t, section("listener"), "[listener]", false, listener_bit);
    e.at = r.at();
    read_entity_keys(r, e);
    r.finish();
  }
}

std::string toml_text(const toml::table& t) {
  std::ostringstream out;
  out << toml::toml_formatter(t);
  return out.str();
}

// --- the top level ---------------------------------------------------------------------------------

struct Layers {
  std::vector<const toml::table*> output, render, listener, osc;
};

void read_top_keys(TableReader& r, Patch& p, Layers& layers) {
  Context& c = r.context();
  r.text("name", p.name);
  r.text("description", p.description);
  r.integer("seed", p.seed);
  (void)r.get("include");  // read before everything else (read_includes)
  const toml::table* t = r.table("output");
  if (t && !r.defaults()) layers.output.push_back(t);
  t = r.table("render");
  if (t && !r.defaults()) layers.render.push_back(t);
  t = r.table("listener");
  if (t && !r.defaults()) layers.listener.push_back(t);
  for (const toml::table* e : r.tables("entity")) {
    EntitySpec spec = read_entity(c, *e);
    if (spec.members <= 1) {
      p.entities.push_back(std::move(spec));
      continue;
    }
    for (auto& m : members_of(spec)) p.entities.push_back(std::move(m));
  }
  for (const toml::table* v : r.tables("voice")) p.voices.push_back(read_voice(c, *v));
  for (const toml::table* m : r.tables("mapping")) p.mappings.push_back(read_mapping(c, *m));
  t = r.table("osc");
  if (t && !r.defaults()) layers.osc.push_back(t);
  for (const toml::table* m : r.tables("midi")) p.midi.push_back(read_midi(c, *m));
}

// Entities and voices share one namespace of identifiers (their parameters are name.parameter); the
// later of two in file order is the one reported.
void check_names(Context& c, const Patch& p) {
  struct Named {
    const std::string* name;
    const Where* at;
    const char* what;
    std::size_t file;
  };
  std::vector<Named> all;
  const auto file_index = [&](const Where& at) {
    for (std::size_t i = 0; i < c.files.size(); ++i)
      if (c.files[i].name == at.file) return i;
    return c.files.size();
  };
  for (const EntitySpec& e : p.entities)
    if (!e.name.empty()) all.push_back({&e.name, &e.name_at, "an entity", file_index(e.name_at)});
  for (const VoiceSpec& v : p.voices)
    if (!v.name.empty()) all.push_back({&v.name, &v.name_at, "a voice", file_index(v.name_at)});
  std::stable_sort(all.begin(), all.end(), [](const Named& a, const Named& b) {
    return std::tie(a.file, a.at->line, a.at->column) < std::tie(b.file, b.at->line, b.at->column);
  });
  std::map<std::string_view, const Named*> seen;
  const auto reserved = reserved_names();
  for (const Named& n : all) {
    if (std::find(reserved.begin(), reserved.end(), *n.name) != reserved.end()) {
      c.error(*n.at, quote(*n.name) + " is a reserved name (" + join(reserved.first(reserved.size() - 1)) + " and " +
                         std::string(reserved.back()) + " are the scene's own)");
      continue;
    }
    const auto [it, fresh] = seen.emplace(*n.name, &n);
    if (!fresh)
      c.error(*n.at, quote(*n.name) + " is already the name of " + it->second->what + " (" + place(*it->second->at) +
                         "): entities and voices share one namespace");
  }
}

// --- files and includes ----------------------------------------------------------------------------

void add_text(SourceFile& f, std::string_view text) {
  f.text.assign(text);
  f.line_starts.assign(1, 0);
  for (std::size_t i = 0; i < f.text.size(); ++i)
    if (f.text[i] == '\n') f.line_starts.push_back(i + 1);
}

void parse(Context& c, SourceFile& f) {
  try {
    f.root = toml::parse(std::string_view(f.text), std::string_view(f.name));
    f.parsed = true;
  } catch (const toml::parse_error& e) {
    const Where at{f.name, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column)};
    c.error(at, "not valid TOML: " + std::string(e.description()));
  }
}

bool inside(const fs::path& folder, const fs::path& p) {
  const fs::path rel = p.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != ".." && !rel.is_absolute();
}

// The include strings of a file, with their nodes.
std::vector<std::pair<std::string, const toml::node*>> include_list(Context& c, const toml::table& root) {
  std::vector<std::pair<std::string, const toml::node*>> out;
  const toml::node* n = root.get("include");
  if (!n) return out;
  if (const auto* s = n->as_string()) {
    out.emplace_back(s->get(), n);
  } else if (const toml::array* a = n->as_array()) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (const auto* item = a->get(i)->as_string())
        out.emplace_back(item->get(), a->get(i));
      else
        c.error(c.where(*a->get(i)),
                "'include' item " + std::to_string(i + 1) + " must be a string, found " + found_text(*a->get(i)));
    }
  } else {
    c.error(c.where(*n), "'include' must be a string or a list of strings, found " + found_text(*n));
  }
  return out;
}

// Depth first: every include's layers, then the file's own (`order`: indices into c.files).
void read_includes(Context& c, std::size_t index, std::vector<std::size_t>& stack, std::vector<std::size_t>& order) {
  stack.push_back(index);
  const auto includes = include_list(c, c.files[index].root);  // c.files grows below: a deque keeps them in place
  for (const auto& [written, node] : includes) {
    const SourceFile& from = c.files[index];
    const Where at = c.inside_quotes(*node);
    std::error_code ec;
    const fs::path wanted = from.folder / fs::path(written);
    fs::path real = fs::weakly_canonical(wanted, ec);
    if (ec) real = wanted.lexically_normal();
    if (written.empty()) {
      c.error(at, "'include' names no file (an empty string)");
      continue;
    }
    if (!inside(c.top_folder, real)) {
      c.error(at, "include '" + written + "' lies outside the patch's folder (includes must be in it or below it)");
      continue;
    }
    const auto on_stack =
        std::find_if(stack.begin(), stack.end(), [&](std::size_t i) { return c.files[i].real == real; });
    if (on_stack != stack.end()) {
      std::string cycle;
      for (auto i = on_stack; i != stack.end(); ++i) cycle.append(c.files[*i].name).append(" → ");
      c.error(at, "include cycle: " + cycle + c.files[*on_stack].name);
      continue;
    }
    if (std::any_of(c.files.begin(), c.files.end(), [&](const SourceFile& f) { return f.real == real; }))
      continue;  // already read by another include: its entities once
    std::ifstream in(real, std::ios::binary);
    if (!is_file(real) || !in) {
      c.error(at, "include '" + written + "' not found (a path is relative to the including file's folder)");
      continue;
    }
    std::ostringstream text;
    text << in.rdbuf();
    SourceFile& f = c.files.emplace_back();
    f.name = (fs::path(from.name).parent_path() / fs::path(written)).lexically_normal().generic_string();
    f.real = real;
    f.folder = real.parent_path();
    add_text(f, text.str());
    const std::size_t added = c.files.size() - 1;
    parse(c, f);
    if (c.files[added].parsed) read_includes(c, added, stack, order);
  }
  stack.pop_back();
  order.push_back(index);
}

LoadedPatch run(Context& c, const fs::path& top_file) {
  parse(c, c.files[0]);
  std::vector<std::size_t> order, stack;
  if (c.files[0].parsed) read_includes(c, 0, stack, order);

  Patch p;
  p.file = top_file;
  Layers layers;
  {
    TableReader r(c, nothing(), section("top"), "the top level", true);
    read_top_keys(r, p, layers);
    r.finish();
  }
  for (std::size_t i : order) {
    TableReader r(c, c.files[i].root, section("top"), "the top level", false);
    read_top_keys(r, p, layers);
    r.finish();
  }
  if (p.name.empty()) p.name = top_file.stem().string();
  read_output(c, layers.output, p.output);
  read_render(c, layers.render, p.render);
  read_listener(c, layers.listener, p.listener);
  if (!layers.osc.empty()) {
    toml::table merged;
    for (const toml::table* t : layers.osc)
      for (auto&& [k, v] : *t) merged.insert_or_assign(k, v);
    p.osc = {toml_text(merged), c.where(*layers.osc.back()), true};
  }
  check_names(c, p);
  for (const SourceFile& f : c.files) p.files.push_back(f.real);

  // Every error, in file order (the top file first, then the includes as they were found).
  std::map<std::string, std::size_t> rank;
  for (std::size_t i = 0; i < c.files.size(); ++i) rank.emplace(c.files[i].name, i);
  std::stable_sort(c.errors.begin(), c.errors.end(), [&](const Diagnostic& a, const Diagnostic& b) {
    const auto ia = rank.find(a.at.file), ib = rank.find(b.at.file);
    const std::size_t ra = ia == rank.end() ? 0 : ia->second, rb = ib == rank.end() ? 0 : ib->second;
    return std::tie(ra, a.at.line, a.at.column) < std::tie(rb, b.at.line, b.at.column);
  });
  LoadedPatch out;
  out.errors = std::move(c.errors);
  if (out.errors.empty()) out.patch = std::move(p);
  return out;
}

}  // namespace
}  // namespace detail

std::string_view midi_source_name(MidiSource s) noexcept { return detail::midi_sources[static_cast<std::size_t>(s)]; }

LoadedPatch parse_patch(std::string_view text, const std::string& file, const fs::path& folder) {
  detail::Context c;
  std::error_code ec;
  const fs::path base = folder.empty() ? fs::path(".") : folder;
  c.top_folder = fs::weakly_canonical(base, ec);
  if (ec) c.top_folder = fs::absolute(base, ec).lexically_normal();
  detail::SourceFile& top = c.files.emplace_back();
  top.name = file;
  top.folder = c.top_folder;
  top.real = c.top_folder / fs::path(file).filename();
  detail::add_text(top, text);
  return detail::run(c, fs::path(file));
}

LoadedPatch load_patch(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  if (!in || !fs::is_regular_file(file, ec)) {
    LoadedPatch out;
    Diagnostic& d = out.errors.emplace_back();
    d.at.file = file.string();
    d.message = "cannot read the patch file";
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_patch(text.str(), file.string(), file.parent_path());
}

}  // namespace versor::scene
