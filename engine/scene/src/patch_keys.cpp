// The key table of patch files (patch_keys.hpp): every section and key, once.
#include "patch_keys.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <versor/scene/patch.hpp>

namespace versor::scene::detail {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

constexpr Range between(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range above(double lo) { return {lo, inf, true, false}; }
constexpr Range at_least(double lo) { return {lo, inf, false, false}; }
constexpr Range above_to(double lo, double hi) { return {lo, hi, true, false}; }
constexpr Range open_between(double lo, double hi) { return {lo, hi, true, true}; }

// The allowed names of each choice, in the order of patch.hpp's enumerations.
constexpr std::array<std::string_view, 4> spatialisers{"stereo", "vbap", "ambisonics", "binaural"};
constexpr std::array<std::string_view, 4> distance_laws{"none", "inverse", "inverse_square", "linear"};
constexpr std::array<std::string_view, 7> kinds{"frame", "element", "chain", "fluid", "hyper_fluid", "mesh", "field"};
constexpr std::array<std::string_view, 2> field_inputs{"file", "bus"};
constexpr std::array<std::string_view, 4> field_weights{"dominance", "level", "diffuse", "tensor"};
constexpr std::array<std::string_view, 3> interpolations{"linear", "quadric", "cubic"};
constexpr std::array<std::string_view, 3> shapes{"grid", "sphere", "torus"};
constexpr std::array<std::string_view, 7> waveforms{"sine",        "saw",        "square", "triangle",
                                                    "white_noise", "pink_noise", "fm"};
constexpr std::array<std::string_view, 4> curves{"linear", "exponential", "db", "power"};
constexpr std::array<std::string_view, 4> sample_rates{"44100", "48000", "88200", "96000"};
constexpr std::array<std::string_view, 4> reserved{"listener", "output", "render", "t"};

constexpr auto E = every_entity;

const std::array top_keys{
    Key{.name = "name",
        .type = KeyType::text,
        .description = "the piece's title",
        .example = R"~(name = "Orbits")~",
        .shown_default = "the file's name without .toml"},
    Key{.name = "description",
        .type = KeyType::text,
        .fallback = R"~("")~",
        .description = "what the piece is, for the performer and the control surface",
        .example = R"~(description = "Three voices circling the listener")~"},
    Key{.name = "seed",
        .type = KeyType::integer,
        .fallback = "1",
        .range = at_least(0),
        .description = "the seed of the piece's random numbers: the same seed, the same piece",
        .example = "seed = 7"},
    Key{.name = "include",
        .type = KeyType::texts,
        .fallback = "[]",
        .description = "patches read first, relative to this file and inside the patch's folder: their entities, "
                       "voices and mappings come first, this file's keys win in [output], [render], [listener]",
        .example = R"~(include = ["parts/room.toml"])~"},
    Key{.name = "output",
        .type = KeyType::table,
        .description = "the sound: spatialiser, layout, device, distance",
        .example = "[output]",
        .section = "output"},
    Key{.name = "render",
        .type = KeyType::table,
        .description = "the picture: size, frame rate, camera",
        .example = "[render]",
        .section = "render"},
    Key{.name = "listener",
        .type = KeyType::table,
        .description = "the listener: a frame (every key of a frame entity but name and kind)",
        .example = "[listener]",
        .section = "listener"},
    Key{.name = "entity",
        .type = KeyType::tables,
        .description = "the things of the piece: frames, elements, chains, fluids, meshes, sound fields",
        .example = "[[entity]]",
        .section = "entity"},
    Key{.name = "voice",
        .type = KeyType::tables,
        .description = "the sounds, each riding an entity",
        .example = "[[voice]]",
        .section = "voice"},
    Key{.name = "mapping",
        .type = KeyType::tables,
        .description = "features of the scene driving parameters",
        .example = "[[mapping]]",
        .section = "mapping"},
    Key{.name = "osc",
        .type = KeyType::reserved,
        .description = "reserved for the control surface (OSC): kept as written, checked by the control surface",
        .example = "[osc]"},
    Key{.name = "midi",
        .type = KeyType::tables,
        .description = "MIDI bindings: controllers, notes, bend and aftertouch driving parameters (docs/midi.md)",
        .example = "[[midi]]",
        .section = "midi"},
};

const std::array output_keys{
    Key{.name = "spatialiser",
        .type = KeyType::choice,
        .fallback = R"~("stereo")~",
        .description = "how voices are placed in the speakers (docs/audio.md)",
        .example = R"~(spatialiser = "binaural")~",
        .names = spatialisers},
    Key{.name = "order",
        .type = KeyType::integer,
        .fallback = "3",
        .range = between(1, 3),
        .description = "the Ambisonic order (ambisonics, binaural)",
        .example = "order = 1"},
    Key{.name = "layout",
        .type = KeyType::text,
        .fallback = R"~("")~",
        .description = "the speakers: a name in patches/layouts (quad, 5.1, 7.1.4, ...) or a .toml file relative "
                       "to the patch; vbap, and ambisonics with decode, need one",
        .example = R"~(layout = "quad")~"},
    Key{.name = "decode",
        .type = KeyType::boolean,
        .fallback = "false",
        .description = "ambisonics: decode to the layout's speakers (false: AmbiX B-format channels out)",
        .example = "decode = true"},
    Key{.name = "device",
        .type = KeyType::text,
        .fallback = R"~("default")~",
        .description = "the output device: a name, or part of one, as `versor devices` lists them",
        .example = R"~(device = "pulse")~"},
    Key{.name = "host_api",
        .type = KeyType::text,
        .fallback = R"~("")~",
        .description = "the PortAudio host API (ALSA, JACK, ...); empty: the system's default",
        .example = R"~(host_api = "JACK")~"},
    Key{.name = "sample_rate",
        .type = KeyType::integer,
        .fallback = "48000",
        .unit = "Hz",
        .description = "samples per second",
        .example = "sample_rate = 96000",
        .names = sample_rates},
    Key{.name = "block_size",
        .type = KeyType::integer,
        .fallback = "256",
        .range = {16, 2048, false, false, true},
        .unit = "samples",
        .description = "samples per audio callback",
        .example = "block_size = 128"},
    Key{.name = "gain_db",
        .type = KeyType::number,
        .fallback = "0",
        .range = between(-120, 24),
        .unit = "dB",
        .description = "the master gain",
        .example = "gain_db = -6"},
    Key{.name = "sofa",
        .type = KeyType::text,
        .fallback = R"~("")~",
        .description = "binaural: a SOFA file of head-related impulse responses, relative to the patch (empty: "
                       "libmysofa's default set)",
        .example = R"~(sofa = "/usr/share/libmysofa/default.sofa")~"},
    Key{.name = "distance_law",
        .type = KeyType::choice,
        .fallback = R"~("inverse")~",
        .description = "gain by distance d: none 1, inverse r/d, inverse_square (r/d)², linear 1 − (d − r)/(max − r)",
        .example = R"~(distance_law = "inverse_square")~",
        .names = distance_laws},
    Key{.name = "reference_distance",
        .type = KeyType::number,
        .fallback = "1",
        .range = above(0),
        .unit = "m",
        .description = "r: full level inside this distance",
        .example = "reference_distance = 2"},
    Key{.name = "maximum_distance",
        .type = KeyType::number,
        .fallback = "100",
        .range = above(0),
        .unit = "m",
        .description = "no further change beyond this distance (silence, for the linear law); above "
                       "reference_distance",
        .example = "maximum_distance = 50"},
    Key{.name = "speed_of_sound",
        .type = KeyType::number,
        .fallback = "343",
        .range = above(0),
        .unit = "m/s",
        .description = "for the propagation delay and so the Doppler shift",
        .example = "speed_of_sound = 340"},
    Key{.name = "doppler",
        .type = KeyType::boolean,
        .fallback = "true",
        .description = "delay each voice by its distance (and so shift its pitch as it moves)",
        .example = "doppler = false"},
};

const std::array render_keys{
    Key{.name = "size",
        .type = KeyType::integers,
        .fallback = "[1280, 720]",
        .range = between(16, 16384),
        .unit = "px",
        .description = "width and height of the picture",
        .example = "size = [1920, 1080]",
        .parts = 2},
    Key{.name = "fps",
        .type = KeyType::literal_number,
        .fallback = "60",
        .range = above_to(0, 240),
        .unit = "frames/s",
        .description = "pictures per second; offline, the scene steps by 1/fps",
        .example = "fps = 30"},
    Key{.name = "background",
        .type = KeyType::vector,
        .fallback = "[0, 0, 0]",
        .range = between(0, 1),
        .description = "the colour behind everything: red, green, blue",
        .example = "background = [0.1, 0.1, 0.15]"},
    Key{.name = "camera",
        .type = KeyType::table,
        .description = "where the picture is seen from",
        .example = "[render.camera]",
        .section = "render.camera"},
};

const std::array camera_keys{
    Key{.name = "position",
        .type = KeyType::vector,
        .fallback = "[0, 0, 5]",
        .unit = "m",
        .description = "where the camera is",
        .example = "position = [0, 2, 8]"},
    Key{.name = "target",
        .type = KeyType::vector,
        .fallback = "[0, 0, 0]",
        .unit = "m",
        .description = "the point it looks at",
        .example = "target = [0, 1, 0]"},
    Key{.name = "fov",
        .type = KeyType::number,
        .fallback = "60",
        .range = open_between(0, 180),
        .unit = "°",
        .description = "the vertical field of view",
        .example = "fov = 45"},
    Key{.name = "entity",
        .type = KeyType::reference,
        .description = "ride this entity's frame (looking along its −z) instead of position and target",
        .example = R"~(entity = "rider")~"},
};

// [[entity]] and [listener]: the frame's keys (placement, motion, picture), then each kind's own.
const std::array entity_keys{
    Key{.name = "name",
        .type = KeyType::name,
        .description = "the entity's name, unique among entities and voices (its parameters are name.parameter)",
        .example = R"~(name = "ball")~",
        .kinds = E,
        .required = true},
    Key{.name = "kind",
        .type = KeyType::choice,
        .fallback = R"~("frame")~",
        .description =
            "what it is: a frame, a CGA element, a chain of joints, a fluid, a mesh, a sound field (an Ambisonic bed)",
        .example = R"~(kind = "chain")~",
        .names = kinds,
        .kinds = E,
        .shown_default = R"~("frame" ("element" when element is given))~"},
    Key{.name = "position",
        .type = KeyType::vector,
        .fallback = "[0, 0, 0]",
        .unit = "m",
        .description = "where it starts (x right, y up, z toward the viewer)",
        .example = R"~(position = [2, 0, "-sqrt(2)"])~"},
    Key{.name = "axis",
        .type = KeyType::vector,
        .fallback = "[0, 0, 1]",
        .description = "its starting orientation: turned by angle about this axis",
        .example = "axis = [0, 1, 0]"},
    Key{.name = "angle",
        .type = KeyType::number,
        .fallback = "0",
        .unit = "rad",
        .description = "the turn about axis (right-handed)",
        .example = R"~(angle = "pi / 4")~"},
    Key{.name = "size",
        .type = KeyType::number,
        .fallback = "1",
        .range = above(0),
        .description = "the frame's size: scales what it carries",
        .example = "size = 0.5"},
    Key{.name = "parent",
        .type = KeyType::reference,
        .description = "carried by that entity's frame: placement and motion are relative to it",
        .example = R"~(parent = "arm")~"},
    Key{.name = "carrier",
        .type = KeyType::reference,
        .description = "a fluid or hyper_fluid entity whose flow carries this one's position",
        .example = R"~(carrier = "water")~"},
    Key{.name = "twist",
        .type = KeyType::generator,
        .description = "a screw motion per second: a table, or an expression of its rate (a Dll)",
        .example = "twist = { axis = [0, 1, 0], through = [2, 0, 0], speed = 0.5 }",
        .section = "twist"},
    Key{.name = "spin",
        .type = KeyType::generator,
        .description = "a turn about its own position per second: a table, or an expression of its rate (a Biv)",
        .example = "spin = { axis = [0, 0, 1], speed = 1.5 }",
        .section = "spin"},
    Key{.name = "move",
        .type = KeyType::vector,
        .fallback = "[0, 0, 0]",
        .unit = "m/s",
        .description = "a velocity",
        .example = "move = [0, 0.1, 0]"},
    Key{.name = "boost",
        .type = KeyType::vector,
        .fallback = "[0, 0, 0]",
        .unit = "1/(m·s)",
        .description = "the tangent t of the transversor exp(no∧t) applied per second, about the origin",
        .example = "boost = [0.2, 0, 0]"},
    Key{.name = "scale",
        .type = KeyType::number,
        .fallback = "1",
        .range = above(0),
        .unit = "×/s",
        .description = "the factor it grows by per second, about the origin",
        .example = "scale = 1.05"},
    Key{.name = "damping",
        .type = KeyType::table,
        .description = "how fast each motion dies away",
        .example = "damping = { spin = 0.5 }",
        .section = "damping"},
    Key{.name = "keyframe",
        .type = KeyType::tables,
        .description = "placements at given times, interpolated ([[entity.keyframe]], or keyframes = [{ ... }])",
        .example = "[[entity.keyframe]]",
        .section = "keyframe",
        .alias = "keyframes"},
    Key{.name = "interpolation",
        .type = KeyType::choice,
        .fallback = R"~("cubic")~",
        .description = "between keyframes: linear, quadric (a B-spline) or cubic (through every keyframe); "
                       "docs/geometry.md",
        .example = R"~(interpolation = "linear")~",
        .names = interpolations},
    Key{.name = "loop",
        .type = KeyType::boolean,
        .fallback = "false",
        .description = "the keyframes repeat, the last blending into the first",
        .example = "loop = true"},
    Key{.name = "element",
        .type = KeyType::expression,
        .description = "the entity's shape: a CGA value, moved by the entity's versor",
        .example = R"~(element = "point(1,0,0) ^ point(0,1,0) ^ point(-1,0,0)")~",
        .kinds = element_bit,
        .required = true},
    Key{.name = "joints",
        .type = KeyType::integer,
        .range = between(1, 64),
        .description = "how many joints",
        .example = "joints = 3",
        .kinds = chain_bit,
        .required = true},
    Key{.name = "links",
        .type = KeyType::vectors,
        .fallback = "[1, 0, 0]",
        .unit = "m",
        .description = "each joint's link to the next, in its own axes: one for all, or one per joint",
        .example = "links = [[1, 0, 0], [0.8, 0, 0], [0.5, 0, 0]]",
        .kinds = chain_bit},
    Key{.name = "limits",
        .type = KeyType::numbers,
        .fallback = "3.141592653589793",
        .range = at_least(0),
        .unit = "rad",
        .description = "each joint's cone: the largest angle from its rest direction; one for all, or one per "
                       "joint; π or more is free",
        .example = R"~(limits = ["pi / 3", "pi / 4", "pi / 4"])~",
        .kinds = chain_bit,
        .shown_default = "π (free)"},
    Key{.name = "target",
        .type = KeyType::expression,
        .description = "what the chain's end reaches for: an entity's name or an expression of a Vec or Pnt, "
                       "evaluated every frame",
        .example = R"~(target = "ball")~",
        .kinds = chain_bit},
    Key{.name = "cells",
        .type = KeyType::integers,
        .fallback = "[16, 16, 16]",
        .range = between(1, 256),
        .description = "the grid's cells along x, y, z (at most 4 194 304 in all)",
        .example = "cells = [32, 32, 1]",
        .kinds = field_bits},
    Key{.name = "spacing",
        .type = KeyType::number,
        .fallback = "0.25",
        .range = above(0),
        .unit = "m",
        .description = "the side of a cell",
        .example = "spacing = 0.1",
        .kinds = field_bits},
    Key{.name = "origin",
        .type = KeyType::vector,
        .fallback = "[0, 0, 0]",
        .unit = "m",
        .description = "where cell (0, 0, 0) sits",
        .example = "origin = [-2, -2, 0]",
        .kinds = field_bits},
    Key{.name = "viscosity",
        .type = KeyType::number,
        .fallback = "0",
        .range = at_least(0),
        .unit = "m²/s",
        .description = "how fast the flow spreads into its neighbours",
        .example = "viscosity = 0.001",
        .kinds = field_bits},
    Key{.name = "force",
        .type = KeyType::tables,
        .description = "pushes on the flow ([[entity.force]])",
        .example = "[[entity.force]]",
        .section = "force",
        .kinds = field_bits},
    Key{.name = "shape",
        .type = KeyType::choice,
        .fallback = R"~("grid")~",
        .description = "the mesh: a square grid, a sphere or a torus",
        .example = R"~(shape = "torus")~",
        .names = shapes,
        .kinds = mesh_bit},
    Key{.name = "resolution",
        .type = KeyType::integers,
        .fallback = "[16, 16]",
        .range = between(2, 1024),
        .description = "vertices along its two directions",
        .example = "resolution = [64, 32]",
        .kinds = mesh_bit,
        .parts = 2},
    Key{.name = "radius",
        .type = KeyType::number,
        .fallback = "1",
        .range = above(0),
        .unit = "m",
        .description = "sphere: its radius; torus: the radius of its ring; grid: half its side",
        .example = "radius = 2",
        .kinds = mesh_bit},
    Key{.name = "minor_radius",
        .type = KeyType::number,
        .fallback = "0.25",
        .range = above(0),
        .unit = "m",
        .description = "torus: the radius of its tube",
        .example = "minor_radius = 0.5",
        .kinds = mesh_bit},
    Key{.name = "field",
        .type = KeyType::reference,
        .description = "a fluid whose flow warps the mesh (otherwise the mesh's own versor moves it)",
        .example = R"~(field = "water")~",
        .kinds = mesh_bit},
    Key{.name = "file",
        .type = KeyType::text,
        .description = "the AmbiX file a sound field plays (ACN, SN3D, 4, 9 or 16 channels, the output's rate), "
                       "relative to the patch's folder; needed when input = \"file\"",
        .example = R"~(file = "sounds/field_ambix.wav")~",
        .kinds = sound_field_bit},
    Key{.name = "input",
        .type = KeyType::choice,
        .fallback = R"~("file")~",
        .description = "what the field plays: its file, or the engine's own Ambisonic bus (the voices' mix, moved "
                       "in place; needs ambisonics or binaural output)",
        .example = R"~(input = "bus")~",
        .names = field_inputs,
        .kinds = sound_field_bit},
    Key{.name = "gain_db",
        .type = KeyType::number,
        .fallback = "0",
        .range = between(-120, 24),
        .unit = "dB",
        .description = "the field's level (parameter <field>.gain_db)",
        .example = "gain_db = -6",
        .kinds = sound_field_bit},
    Key{.name = "rapidity",
        .type = KeyType::number,
        .fallback = "0",
        .range = between(-10, 10),
        .description = "φ of the sphere's boost exp(−½ φ t̂∧e−): directions pulled towards `toward` as a Lorentz "
                       "boost pulls the sky (parameter <field>.rapidity; 0: none)",
        .example = "rapidity = 0.5",
        .kinds = sound_field_bit},
    Key{.name = "toward",
        .type = KeyType::vector,
        .fallback = "[0, 0, -1]",
        .description = "the boost's direction, in the field's own axes (engine axes: −z ahead of an unturned field)",
        .example = "toward = [-1, 0, 0]",
        .kinds = sound_field_bit},
    Key{.name = "weight",
        .type = KeyType::choice,
        .fallback = R"~("dominance")~",
        .description = "the gain of a boosted plane wave: D (Gerzon's dominance at order 1), 1 (each keeps its level), "
                       "1/D (a diffuse field stays diffuse), D^N (exact at every order)",
        .example = R"~(weight = "level")~",
        .names = field_weights,
        .kinds = sound_field_bit},
    Key{.name = "repeat",
        .type = KeyType::boolean,
        .fallback = "true",
        .description = "the file plays in a loop (else once, then silence)",
        .example = "repeat = false",
        .kinds = sound_field_bit},
    Key{.name = "moves_voices",
        .type = KeyType::boolean,
        .fallback = "false",
        .description = "the field's map moves every voice's direction too (their distance kept, their gain the "
                       "weight's), so the scene's sources and the field move together",
        .example = "moves_voices = true",
        .kinds = sound_field_bit},
    Key{.name = "color",
        .type = KeyType::vector,
        .fallback = "[1, 1, 1]",
        .range = between(0, 1),
        .description = "how it is drawn: red, green, blue",
        .example = "color = [1, 0.5, 0]"},
    Key{.name = "alpha",
        .type = KeyType::number,
        .fallback = "1",
        .range = between(0, 1),
        .description = "opacity (0 invisible, 1 opaque)",
        .example = "alpha = 0.5"},
    Key{.name = "line_width",
        .type = KeyType::number,
        .fallback = "1",
        .range = above_to(0, 64),
        .unit = "px",
        .description = "the width of its lines",
        .example = "line_width = 2"},
    Key{.name = "visible",
        .type = KeyType::boolean,
        .fallback = "true",
        .description = "whether it is drawn at all",
        .example = "visible = false"},
    Key{.name = "members",
        .type = KeyType::integer,
        .fallback = "1",
        .range = between(1, 1000),
        .description = "a family: the entity made this many times, name_0 … name_{n−1}, `lambda` in its expressions "
                       "taking each member's value (see family)",
        .example = "members = 8"},
    Key{.name = "family",
        .type = KeyType::interval,
        .fallback = "[0, 1]",
        .description = "the span of `lambda` over a family's members, evenly: λ_k = lo + k (hi − lo)/(n − 1)",
        .example = "family = [0.25, 2]"},
    Key{.name = "trail",
        .type = KeyType::number,
        .fallback = "0",
        .range = between(0, 600),
        .unit = "s",
        .description = "how long a path it leaves behind in the picture (0: none)",
        .example = "trail = 2"},
};

const std::array twist_keys{
    Key{.name = "axis",
        .type = KeyType::vector,
        .fallback = "[0, 1, 0]",
        .description = "the direction of the screw's line",
        .example = "axis = [0, 0, 1]"},
    Key{.name = "through",
        .type = KeyType::vector,
        .fallback = "[0, 0, 0]",
        .unit = "m",
        .description = "a point of the line",
        .example = "through = [2, 0, 0]"},
    Key{.name = "speed",
        .type = KeyType::number,
        .fallback = "0",
        .unit = "rad/s",
        .description = "the turn about the line per second",
        .example = "speed = 0.5"},
    Key{.name = "pitch",
        .type = KeyType::number,
        .fallback = "0",
        .unit = "m/rad",
        .description = "the advance along the line per radian (0: a pure rotation)",
        .example = "pitch = 0.1"},
};

const std::array spin_keys{
    Key{.name = "axis",
        .type = KeyType::vector,
        .fallback = "[0, 1, 0]",
        .description = "the axis it turns about, through its own position",
        .example = "axis = [1, 0, 0]"},
    Key{.name = "speed",
        .type = KeyType::number,
        .fallback = "0",
        .unit = "rad/s",
        .description = "the turn per second",
        .example = R"~(speed = "2 * pi")~"},
};

const std::array damping_keys{
    Key{.name = "twist",
        .type = KeyType::number,
        .fallback = "1",
        .range = between(0, 1),
        .description = "the fraction of the twist left after one second (1 keeps it)",
        .example = "twist = 0.9"},
    Key{.name = "spin",
        .type = KeyType::number,
        .fallback = "1",
        .range = between(0, 1),
        .description = "the same for the spin",
        .example = "spin = 0.5"},
    Key{.name = "move",
        .type = KeyType::number,
        .fallback = "1",
        .range = between(0, 1),
        .description = "the same for the move",
        .example = "move = 0.1"},
    Key{.name = "boost",
        .type = KeyType::number,
        .fallback = "1",
        .range = between(0, 1),
        .description = "the same for the boost",
        .example = "boost = 0.95"},
    Key{.name = "scale",
        .type = KeyType::number,
        .fallback = "1",
        .range = between(0, 1),
        .description = "the same for the scale",
        .example = "scale = 0.8"},
};

const std::array keyframe_keys{
    Key{.name = "time",
        .type = KeyType::number,
        .range = at_least(0),
        .unit = "s",
        .description = "when the entity is there; keyframes in increasing time",
        .example = "time = 2.5",
        .required = true},
    Key{.name = "twist",
        .type = KeyType::expression,
        .description = "the placement then, as exp(L) M₀ of a Dll L (M₀ the starting placement)",
        .example = R"~(twist = "dll(0, 1, 0, 0, 0, 0) * pi / 2")~",
        .required = true},
};

const std::array force_keys{
    Key{.name = "position",
        .type = KeyType::vector,
        .fallback = "[0, 0, 0]",
        .unit = "m",
        .description = "where it pushes",
        .example = "position = [1, 0, 0]"},
    Key{.name = "vector",
        .type = KeyType::vector_or_expression,
        .fallback = "[0, 0, 0]",
        .unit = "m/s²",
        .description = "the velocity it adds per second; an expression of a Vec is evaluated every frame",
        .example = R"~(vector = "vec(0, sin(t), 0)")~"},
    Key{.name = "radius",
        .type = KeyType::number,
        .fallback = "1",
        .range = above(0),
        .unit = "m",
        .description = "its reach: the push fades to nothing at this distance",
        .example = "radius = 0.5"},
};

const std::array voice_keys{
    Key{.name = "name",
        .type = KeyType::name,
        .description = "the voice's name, unique among entities and voices (its parameters are name.parameter)",
        .example = R"~(name = "hum")~",
        .required = true},
    Key{.name = "entity",
        .type = KeyType::reference,
        .description = "the entity it sounds from",
        .example = R"~(entity = "ball")~",
        .required = true},
    Key{.name = "joint",
        .type = KeyType::integer,
        .fallback = "-1",
        .range = between(-1, 64),
        .description = "a chain's joint it sounds from (0 … joints; joints is the end); −1: the entity's position",
        .example = "joint = 3"},
    Key{.name = "waveform",
        .type = KeyType::choice,
        .fallback = R"~("sine")~",
        .description = "the oscillator (fm: two operators, fm_ratio and fm_index)",
        .example = R"~(waveform = "saw")~",
        .names = waveforms},
    Key{.name = "frequency",
        .type = KeyType::number,
        .fallback = "440",
        .range = above_to(0, 24000),
        .unit = "Hz",
        .description = "the pitch",
        .example = R"~(frequency = "220 * 3 / 2")~"},
    Key{.name = "gain_db",
        .type = KeyType::number,
        .fallback = "-12",
        .range = between(-120, 24),
        .unit = "dB",
        .description = "the level",
        .example = "gain_db = -18"},
    Key{.name = "fm_ratio",
        .type = KeyType::number,
        .fallback = "1",
        .range = above_to(0, 64),
        .description = "fm: the modulator's frequency over the carrier's",
        .example = "fm_ratio = 1.5"},
    Key{.name = "fm_index",
        .type = KeyType::number,
        .fallback = "0",
        .range = between(0, 100),
        .unit = "rad",
        .description = "fm: the modulator's phase deviation",
        .example = "fm_index = 2"},
    Key{.name = "attack",
        .type = KeyType::number,
        .fallback = "0.005",
        .range = at_least(0),
        .unit = "s",
        .description = "the envelope's rise",
        .example = "attack = 0.5"},
    Key{.name = "decay",
        .type = KeyType::number,
        .fallback = "0.05",
        .range = at_least(0),
        .unit = "s",
        .description = "its fall to the sustain level",
        .example = "decay = 0.2"},
    Key{.name = "sustain",
        .type = KeyType::number,
        .fallback = "1",
        .range = between(0, 1),
        .description = "the level held while the voice sounds",
        .example = "sustain = 0.7"},
    Key{.name = "release",
        .type = KeyType::number,
        .fallback = "0.05",
        .range = at_least(0),
        .unit = "s",
        .description = "its fall to silence when the voice stops",
        .example = "release = 2"},
    Key{.name = "glide",
        .type = KeyType::number,
        .fallback = "0",
        .range = at_least(0),
        .unit = "s",
        .description = "how long a change of frequency takes (in pitch)",
        .example = "glide = 0.1"},
    Key{.name = "spread",
        .type = KeyType::number,
        .fallback = "0",
        .range = between(0, 1),
        .description = "0 a point source … 1 everywhere",
        .example = "spread = 0.3"},
    Key{.name = "directivity",
        .type = KeyType::number,
        .fallback = "0",
        .range = between(0, 1),
        .description = "(1 − a) + a cos θ about the entity's +z: 0 everywhere alike, 0.5 cardioid, 1 figure-of-eight",
        .example = "directivity = 0.5"},
    Key{.name = "air_absorption",
        .type = KeyType::boolean,
        .fallback = "false",
        .description = "high frequencies fade with distance, as in air",
        .example = "air_absorption = true"},
    Key{.name = "seed",
        .type = KeyType::integer,
        .fallback = "1",
        .range = between(0, 4294967295.0),
        .description = "the noise waveforms' seed",
        .example = "seed = 42"},
};

const std::array mapping_keys{
    Key{.name = "from",
        .type = KeyType::expression,
        .description = "a feature (ball.speed, ball.azimuth, ring.size, ...) or any expression of features, "
                       "entities and t",
        .example = R"~(from = "ball.speed")~",
        .required = true},
    Key{.name = "to",
        .type = KeyType::parameter,
        .description = "the parameter it drives: voice.frequency, entity.twist.speed, output.gain_db, ...",
        .example = R"~(to = "hum.frequency")~",
        .required = true},
    Key{.name = "in",
        .type = KeyType::interval,
        .fallback = "[0, 1]",
        .description = "the span of `from` that maps onto out (two different numbers)",
        .example = "in = [0, 5]"},
    Key{.name = "out",
        .type = KeyType::interval,
        .fallback = "[0, 1]",
        .description = "the span of the parameter it maps to",
        .example = "out = [220, 880]"},
    Key{.name = "curve",
        .type = KeyType::choice,
        .fallback = R"~("linear")~",
        .description = "from in to out: linear, exponential (equal ratios: out of one sign), db (equal "
                       "decibels), power (u^exponent)",
        .example = R"~(curve = "exponential")~",
        .names = curves},
    Key{.name = "exponent",
        .type = KeyType::number,
        .fallback = "1",
        .range = above(0),
        .description = "the power curve's exponent",
        .example = "exponent = 2"},
    Key{.name = "clamp",
        .type = KeyType::boolean,
        .fallback = "true",
        .description = "hold `from` inside in (false: extrapolate)",
        .example = "clamp = false"},
    Key{.name = "smooth",
        .type = KeyType::number,
        .fallback = "0",
        .range = at_least(0),
        .unit = "s",
        .description = "the time constant of a smoother on the result (0: none)",
        .example = "smooth = 0.05"},
};

const std::array midi_keys{
    Key{.name = "from",
        .type = KeyType::text,
        .description = "what it listens to: \"cc N\" (a controller, 0–127), \"cc14 N\" (14 bits: MSB CC N and LSB "
                       "CC N+32, N 0–31), \"note N\", \"notes\" (any note), \"bend\", \"aftertouch\" (the "
                       "channel's), \"poly N\" (note N's aftertouch), \"program\"",
        .example = R"~(from = "cc 7")~",
        .required = true},
    Key{.name = "channel",
        .type = KeyType::integer,
        .range = between(1, 16),
        .description = "the MIDI channel it listens on",
        .example = "channel = 10",
        .shown_default = "any"},
    Key{.name = "port",
        .type = KeyType::text,
        .fallback = R"~("")~",
        .description = "part of the input port's name, in any case (empty: any port)",
        .example = R"~(port = "nanoKONTROL")~"},
    Key{.name = "to",
        .type = KeyType::parameter,
        .description = "the parameter it drives (notes: the note's frequency in Hz, A4 = note 69 = 440 Hz)",
        .example = R"~(to = "hum.frequency")~",
        .required = true},
    Key{.name = "gain",
        .type = KeyType::parameter,
        .description = "notes: the parameter the velocity drives (through out and curve)",
        .example = R"~(gain = "hum.gain_db")~",
        .shown_default = "none"},
    Key{.name = "out",
        .type = KeyType::interval,
        .description = "the span the value maps onto (the controller's 0 to lo, its top to hi; bend's centre to the "
                       "middle)",
        .example = "out = [220, 880]",
        .shown_default = "the parameter's range"},
    Key{.name = "curve",
        .type = KeyType::choice,
        .fallback = R"~("linear")~",
        .description = "onto out: linear, exponential (equal ratios: out of one sign), db (equal decibels), power "
                       "(u^exponent)",
        .example = R"~(curve = "exponential")~",
        .names = curves},
    Key{.name = "exponent",
        .type = KeyType::number,
        .fallback = "1",
        .range = above(0),
        .description = "the power curve's exponent",
        .example = "exponent = 2"},
    Key{.name = "smooth",
        .type = KeyType::number,
        .fallback = "0",
        .range = at_least(0),
        .unit = "s",
        .description = "the time constant of a smoother on the value, stepped once a frame (0: none)",
        .example = "smooth = 0.05"},
    Key{.name = "on",
        .type = KeyType::number,
        .description = "note, notes: the value set on note on, instead of the velocity's",
        .example = "on = 2",
        .shown_default = "the velocity's"},
    Key{.name = "off",
        .type = KeyType::number,
        .description = "note, notes: the value set on note off (notes: when the last held note ends)",
        .example = "off = 0",
        .shown_default = "none: the value stays"},
};

const std::array all_sections{
    Section{"top", "the top level", "A patch file's own keys, and its sections.", top_keys},
    Section{"output", "[output]", "The sound of the piece.", output_keys},
    Section{"render", "[render]", "The picture of the piece.", render_keys},
    Section{"render.camera", "[render.camera]", "The camera.", camera_keys},
    Section{"listener", "[listener]",
            "The listener is a frame entity named `listener`: it takes every key of [[entity]] marked for frames "
            "but name and kind, and voices are heard from it.",
            entity_keys},
    Section{"entity", "[[entity]]",
            "An entity: a frame moved by its generators, which may carry a CGA element, a chain, a fluid, a "
            "mesh or a sound field (an Ambisonic bed its rotation turns and its rapidity boosts: docs/audio.md). "
            "The keys marked for a kind are that kind's alone.",
            entity_keys},
    Section{"twist", "twist",
            "A twist (in [[entity]] or [listener]): the screw exp(t L) about a line, as a table, or `twist = "
            "\"...\"`, an expression of the rate L itself (a Dll).",
            twist_keys},
    Section{"spin", "spin",
            "A spin: a turn about the entity's own position, as a table, or `spin = \"...\"`, an expression of "
            "the rate (a Biv).",
            spin_keys},
    Section{"damping", "damping",
            "Damping: the fraction of each rate left after one second (1 keeps the motion, 0.1 lets it die away).",
            damping_keys},
    Section{"keyframe", "[[entity.keyframe]]",
            "A keyframe: where the entity is at a time. Between keyframes the entity follows the interpolation "
            "of their twists.",
            keyframe_keys},
    Section{"force", "[[entity.force]]", "A push on a fluid's flow.", force_keys},
    Section{"voice", "[[voice]]", "A voice: an oscillator with an envelope, sounding from an entity.", voice_keys},
    Section{"mapping", "[[mapping]]",
            "A mapping: every frame, `from` is evaluated, mapped from `in` onto `out` along the curve, and sent "
            "to the parameter `to`.",
            mapping_keys},
    Section{"midi", "[[midi]]",
            "A MIDI binding: once a frame, before the Scene steps, the MIDI input applies the messages that came "
            "in; a message a binding listens to is mapped onto `out` along the curve and sent to the parameter "
            "`to` (docs/midi.md).",
            midi_keys},
};

}  // namespace

bool Range::contains(double v) const noexcept {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  if (power_of_two) {
    const double l = std::log2(v);
    if (l != std::floor(l)) return false;
  }
  return true;
}

bool Range::bounded() const noexcept { return std::isfinite(lo) || std::isfinite(hi) || power_of_two; }

std::span<const Section> sections() noexcept { return all_sections; }

const Section& section(std::string_view id) {
  for (const Section& s : all_sections)
    if (s.id == id) return s;
  throw std::logic_error("patch key table: no section '" + std::string(id) + "'");
}

const Key* find_key(const Section& s, std::string_view name) noexcept {
  for (const Key& k : s.keys)
    if (k.name == name || (!k.alias.empty() && k.alias == name)) return &k;
  return nullptr;
}

std::size_t key_index(const Section& s, const Key& k) noexcept { return static_cast<std::size_t>(&k - s.keys.data()); }

namespace {
std::string number_text(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  std::string s = std::to_string(v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  return s;
}
}  // namespace

std::string range_text(const Key& k) {
  const Range& r = k.range;
  std::string out;
  if (!k.names.empty() && k.type == KeyType::integer) {
    out = "one of " + join(k.names);
  } else if (!r.bounded()) {
    return {};
  } else if (std::isfinite(r.lo) && std::isfinite(r.hi)) {
    out = std::string(r.lo_open ? "(" : "[") + number_text(r.lo) + ", " + number_text(r.hi) + (r.hi_open ? ")" : "]");
    out = (r.power_of_two ? "a power of two in " : "in ") + out;
  } else if (std::isfinite(r.lo)) {
    out = std::string(r.lo_open ? "> " : "≥ ") + number_text(r.lo);
  } else {
    out = std::string(r.hi_open ? "< " : "≤ ") + number_text(r.hi);
  }
  if (!k.unit.empty()) out.append(" ").append(k.unit);
  return out;
}

std::string range_problem(const Key& k, double v) {
  if (!k.names.empty() && k.type == KeyType::integer) {
    for (std::string_view n : k.names)
      if (number_text(v) == n) return {};
    return "must be " + range_text(k);
  }
  if (k.range.contains(v)) return {};
  return "must be " + range_text(k);
}

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

std::string type_text(const Key& k) {
  switch (k.type) {
    case KeyType::number:
      return "a number or an expression";
    case KeyType::literal_number:
      return "a number";
    case KeyType::integer:
      return "a whole number";
    case KeyType::boolean:
      return "true or false";
    case KeyType::text:
      return "a string";
    case KeyType::name:
      return "a name (a letter, then letters, digits or _)";
    case KeyType::reference:
      return "an entity's name";
    case KeyType::parameter:
      return "a parameter (name.parameter)";
    case KeyType::choice:
      return "one of " + join(k.names);
    case KeyType::vector:
      return "[x, y, z] of numbers or expressions";
    case KeyType::vector_or_expression:
      return "[x, y, z] of numbers or expressions, or an expression of a Vec";
    case KeyType::integers:
      return k.parts == 2 ? "[a, b] of whole numbers" : "[a, b, c] of whole numbers";
    case KeyType::interval:
      return "[lo, hi] of numbers or expressions";
    case KeyType::numbers:
      return "a number or expression, or a list of them";
    case KeyType::vectors:
      return "[x, y, z], or a list of them";
    case KeyType::expression:
      return "an expression";
    case KeyType::generator:
      return "a table or an expression";
    case KeyType::table:
      return "a table";
    case KeyType::tables:
      return "an array of tables";
    case KeyType::texts:
      return "a string or a list of strings";
    case KeyType::reserved:
      return "a table";
  }
  return {};
}

std::string kinds_text(std::uint8_t bits) {
  if ((bits & every_entity) == every_entity) return "all";
  std::string out;
  for (std::size_t i = 0; i < kinds.size(); ++i)
    if (bits & (1u << i)) {
      if (!out.empty()) out += ", ";
      out += kinds[i];
    }
  return out;
}

std::span<const std::string_view> reserved_names() noexcept { return reserved; }

}  // namespace versor::scene::detail

namespace versor::scene {

std::string_view name(EntityKind k) noexcept { return detail::kinds[static_cast<std::size_t>(k)]; }
std::string_view name(SpatialiserName s) noexcept { return detail::spatialisers[static_cast<std::size_t>(s)]; }

}  // namespace versor::scene
