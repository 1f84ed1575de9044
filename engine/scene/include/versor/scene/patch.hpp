// A patch: what a patch file (patches/*.toml) says, as plain data, every item with the place it was
// written. load_patch() reads and validates the file (TOML syntax, keys, types, ranges, includes) and
// builds this; Scene::build() then resolves names and expressions against the algebra (unknown
// entities and parameters, expressions that do not parse or have the wrong type) with the same places.
// Nothing runs until both have accepted the whole patch. docs/patch.md documents every key.
//
// Numbers may be written as expressions of the language (docs/expressions.md): `frequency = "220 * 3
// / 2"`, `position = [0, "sqrt(2)", 0]`; such a value keeps its text in `expr` and is evaluated by
// the builder. Geometric values (a twist's dual line, an element) are always expressions.
//
//     auto loaded = versor::scene::load_patch("patches/orbit.toml");
//     if (!loaded) for (const auto& d : loaded.errors) std::cerr << d.to_string() << '\n';
//     const versor::scene::Patch& p = *loaded.patch;    // p.entities[0].name == "orbiter"
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace versor::scene {

// A place in a patch file: 1-based line and column (0 when unknown, e.g. a default).
struct Where {
  std::string file;
  int line = 0;
  int column = 0;
};

// One problem with a patch: "file:line:column: message".
struct Diagnostic {
  Where at;
  std::string message;
  [[nodiscard]] std::string to_string() const;
};

// An expression of the language as written in the patch (at: its first character).
struct Expr {
  std::string text;
  Where at;
  [[nodiscard]] bool empty() const noexcept { return text.empty(); }
};

// A value given in the patch: a literal, or an expression (expr non-empty) that the builder evaluates
// (then `value` holds the default). `given` is false when the key was absent and `value` is the
// documented default (docs/patch.md); `at` is the value's place (the opening quote of an expression),
// `expr.at` the expression's first character. Columns count characters (UTF-8 code points), as toml++.
template <class T>
struct Given {
  T value{};
  Expr expr;
  Where at;
  bool given = false;
};
using Number = Given<double>;
using Triple = std::array<Given<double>, 3>;  // a 3-vector written [x, y, z], each part a number or expression

// --- generators ------------------------------------------------------------------------------------
// Each generator is a rate per second; `line`/`generator` (an expression of the right type) replaces the
// structured form when given.
struct TwistSpec {  // the screw exp(t L): about the line through `through` along `axis`
  Triple axis{}, through{};
  Number speed;  // rad/s about the axis
  Number pitch;  // metres along the axis per radian
  Expr line;     // a Dll (the rate L itself), instead of axis/through/speed/pitch
  bool given = false;
};
struct SpinSpec {  // rotation about the entity's own position
  Triple axis{};
  Number speed;    // rad/s
  Expr generator;  // a Biv rate, instead of axis/speed
  bool given = false;
};
struct KeyframeSpec {
  Number time;  // s
  Expr twist;   // a Dll: the entity's placement is exp(L(t)) M₀, L interpolated between keyframes
  Where at;
};
enum class Interpolation : std::uint8_t { linear, quadric, cubic };

struct GeneratorsSpec {
  TwistSpec twist;
  SpinSpec spin;
  Triple move{};   // velocity, m/s
  Triple boost{};  // the tangent vector t of the transversor rate exp(no∧t) per second (about the origin)
  Number scale;    // factor per second (> 0)
  // Damping: the fraction of each rate left after one second (1 keeps it, 0.1 lets it die away).
  Number twist_damping, spin_damping, move_damping, boost_damping, scale_damping;
  std::vector<KeyframeSpec> keyframes;
  Interpolation interpolation = Interpolation::cubic;
  bool loop = false;
};

// --- entities --------------------------------------------------------------------------------------
// sound_field is written kind = "field": an Ambisonic bed moved by the entity's rotation and a boost.
enum class EntityKind : std::uint8_t { frame, element, chain, fluid, hyper_fluid, mesh, sound_field };
[[nodiscard]] std::string_view name(EntityKind k) noexcept;  // as a patch writes it: "frame", …, "field"
enum class FieldInput : std::uint8_t { file, bus };                           // an AmbiX file, or the engine's bus
enum class FieldWeight : std::uint8_t { dominance, level, diffuse, tensor };  // field_matrix.hpp's weights
enum class MeshShape : std::uint8_t { grid, sphere, torus };

struct ForceSpec {  // a constant (or expression-driven) push on a field: velocity added per second
  Triple position{};
  Triple vector{};
  Expr vector_expr;  // a Vec of the language, evaluated every frame (may use t and entity names)
  Number radius;
  Where at;
};

struct EntitySpec {
  std::string name;
  EntityKind kind = EntityKind::frame;
  Where at, name_at;  // the [[entity]] table; its name
  // placement
  Triple position{};
  Triple axis{};  // orientation as an axis and an angle (rad)
  Number angle;
  Number size;         // the frame's size (1)
  std::string parent;  // carried by that entity's frame
  Where parent_at;
  std::string carrier;  // a fluid or hyper_fluid entity whose flow carries this one's position
  Where carrier_at;
  GeneratorsSpec generators;
  // element
  Expr element;  // a CGA value: the entity's shape, moved by its versor
  // chain
  int joints = 0;
  std::vector<Triple> links;   // one per joint (or one for all)
  std::vector<Number> limits;  // cone half-angles (rad), one per joint or one for all; ≥ π free
  Expr target;                 // a Vec or Pnt (an entity's name, or any expression), re-evaluated every frame
  // fields (fluid, hyper_fluid)
  std::array<int, 3> cells{16, 16, 16};
  Number spacing;
  Triple origin{};
  Number viscosity;
  std::vector<ForceSpec> forces;
  // mesh
  MeshShape shape = MeshShape::grid;
  std::array<int, 2> resolution{16, 16};
  Number radius, minor_radius;
  std::string field;  // the field whose flow warps the mesh (else its own versor moves it)
  Where field_at;
  // sound field (docs/audio.md, Sound fields)
  std::string file;  // the AmbiX file, relative to the patch's folder
  Where file_at;
  std::filesystem::path file_path;  // found by the loader
  FieldInput input = FieldInput::file;
  FieldWeight weight = FieldWeight::dominance;
  Number gain_db;             // dB
  Number rapidity;            // φ of the boost exp(−½ φ t̂∧e−) towards `toward`
  Triple toward{};            // the boost's direction in the field's own axes
  bool repeat = true;         // the file plays in a loop
  bool moves_voices = false;  // the field's map moves the directions of every voice too
  // picture
  std::array<Given<double>, 3> color{};
  Number alpha, line_width;
  bool visible = true;
  Number trail;  // s of path left behind in the picture (0: none)
  // a family: the entity is made `members` times (name_0 …), `lambda` in its expressions taking the
  // values lo + k (hi − lo)/(members − 1) of `family` (the loader expands it; Scene::build sees members)
  int members = 1;
  std::array<Number, 2> family{};
};

// --- voices ----------------------------------------------------------------------------------------
enum class WaveformName : std::uint8_t { sine, saw, square, triangle, white_noise, pink_noise, fm };

struct VoiceSpec {
  std::string name;
  std::string entity;  // the entity it sounds from
  Where at, entity_at, name_at;
  int joint = -1;  // a chain's joint (0 … joints; joints is the end), −1 the entity's own position
  WaveformName waveform = WaveformName::sine;
  Number frequency, gain_db, fm_ratio, fm_index, attack, decay, sustain, release, glide;
  Number spread, directivity;
  bool air_absorption = false;
  std::uint32_t seed = 1;
};

// --- mappings --------------------------------------------------------------------------------------
enum class Curve : std::uint8_t { linear, exponential, db, power };

struct MappingSpec {
  Expr from;       // a feature (`ball.speed`) or any expression over features, entities and t
  std::string to;  // a parameter: `voice.frequency`, `entity.twist.speed`, `output.gain_db`, ...
  Where at, to_at;
  std::array<Number, 2> in{}, out{};
  Curve curve = Curve::linear;
  Number exponent;  // for the power curve
  bool clamp = true;
  Number smooth;  // time constant, s (0: none)
};

// --- output, render, the reserved control tables ----------------------------------------------------
enum class SpatialiserName : std::uint8_t { stereo, vbap, ambisonics, binaural };
[[nodiscard]] std::string_view name(SpatialiserName s) noexcept;  // as a patch writes it: "stereo", …
enum class DistanceLawName : std::uint8_t { none, inverse, inverse_square, linear };

struct OutputSpec {
  SpatialiserName spatialiser = SpatialiserName::stereo;
  Where spatialiser_at;
  int order = 3;       // Ambisonics / binaural order, 1–3
  std::string layout;  // a name in patches/layouts (vbap, or an Ambisonic decode) or a path
  Where layout_at;
  std::filesystem::path layout_file;  // the file `layout` names (found by the loader; empty without one)
  bool decode = false;                // ambisonics: decode to `layout` (else AmbiX B-format out)
  std::string device = "default", host_api;
  int sample_rate = 48000;
  int block_size = 256;
  Number gain_db;
  std::string sofa;                 // binaural: the HRIR set (default: libmysofa's)
  std::filesystem::path sofa_file;  // the file `sofa` names, relative to the patch (empty: the default)
  DistanceLawName distance_law = DistanceLawName::inverse;
  Number reference_distance, maximum_distance, speed_of_sound;
  bool doppler = true;
};

struct CameraSpec {
  Triple position{}, target{};
  Number fov;          // vertical, degrees
  std::string entity;  // ride that entity's frame instead
  Where entity_at;
};

struct RenderSpec {
  std::array<int, 2> size{1280, 720};
  double fps = 60;
  std::array<Given<double>, 3> background{};
  CameraSpec camera;
};

// --- MIDI bindings ---------------------------------------------------------------------------------
// What a [[midi]] binding listens to (docs/midi.md): `from = "cc 7"`, `"cc14 1"` (MSB CC 1 with LSB CC
// 33), `"note 60"`, `"notes"` (any note), `"bend"`, `"aftertouch"` (the channel's), `"poly 60"` (a note's
// aftertouch), `"program"`.
enum class MidiSource : std::uint8_t { cc, cc14, note, notes, bend, aftertouch, poly, program };
// "cc", "cc14", "note", ...: the word of `from`.
[[nodiscard]] std::string_view midi_source_name(MidiSource s) noexcept;
// Whether the source takes a number (cc, cc14, note, poly).
[[nodiscard]] constexpr bool midi_source_numbered(MidiSource s) noexcept {
  return s == MidiSource::cc || s == MidiSource::cc14 || s == MidiSource::note || s == MidiSource::poly;
}

struct MidiSpec {
  MidiSource source = MidiSource::cc;
  int number = -1;  // the controller (cc 0–127, cc14 0–31) or note (0–127); −1 for the others
  Where at, from_at, to_at, gain_at;
  int channel = 0;              // 1–16; 0: any
  std::string port;             // part of an input port's name (any case); empty: any port
  std::string to;               // the parameter it drives (notes: the note's frequency, Hz)
  std::string gain;             // notes: the parameter the velocity drives (empty: none)
  std::array<Number, 2> out{};  // the span the value maps onto; not given: the parameter's range
  Curve curve = Curve::linear;
  Number exponent;  // for the power curve
  Number smooth;    // time constant, s (0: none)
  Number on, off;   // notes: the value set on note on (not given: the velocity's), on note off (not given: none)
};

// [osc]: reserved for the control surface; kept as written (TOML text) for it to read.
struct ReservedSpec {
  std::string toml;
  Where at;
  bool given = false;
};

struct Patch {
  std::filesystem::path file;  // the top-level file
  std::string name, description;
  std::uint64_t seed = 1;
  OutputSpec output;
  RenderSpec render;
  EntitySpec listener;  // a frame entity named "listener"
  std::vector<EntitySpec> entities;
  std::vector<VoiceSpec> voices;
  std::vector<MappingSpec> mappings;
  ReservedSpec osc;
  std::vector<MidiSpec> midi;
  std::vector<std::filesystem::path> files;  // every file read (the top one first), for hot reload
};

// The patch when it is valid (every check passed), else no patch and every error, sorted by place.
struct LoadedPatch {
  std::optional<Patch> patch;
  std::vector<Diagnostic> errors;
  [[nodiscard]] explicit operator bool() const noexcept { return patch.has_value() && errors.empty(); }
};

// Reads and validates a patch file and its includes (which must lie in the patch's folder or below).
[[nodiscard]] LoadedPatch load_patch(const std::filesystem::path& file);
// The same from text (the includes resolved against `folder`); `file` names the text in messages.
[[nodiscard]] LoadedPatch parse_patch(std::string_view text, const std::string& file,
                                      const std::filesystem::path& folder);

// Every section and key a patch may hold (type, default, range, unit, description, example) as Markdown:
// the reference part of docs/patch.md, from the loader's own key table.
[[nodiscard]] std::string patch_reference();

}  // namespace versor::scene
