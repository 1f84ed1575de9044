// Good patches (tests/scene/good_patches) load to the values they write, the documented defaults and
// the places of their expressions; includes merge as docs/patch.md says.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <versor/audio/distance.hpp>
#include <versor/audio/engine.hpp>
#include <versor/audio/voice.hpp>
#include <versor/scene/patch.hpp>

namespace {

namespace fs = std::filesystem;
using namespace versor::scene;

const fs::path good = fs::path(VERSOR_SCENE_TEST_DIR) / "good_patches";

std::string all_errors(const LoadedPatch& p) {
  std::string out;
  for (const Diagnostic& d : p.errors) out += d.to_string() + "\n";
  return out;
}

Patch load(const std::string& name) {
  LoadedPatch p = load_patch(good / name);
  EXPECT_TRUE(p) << all_errors(p);
  return p ? *p.patch : Patch{};
}

const EntitySpec& entity(const Patch& p, const std::string& name) {
  for (const EntitySpec& e : p.entities)
    if (e.name == name) return e;
  ADD_FAILURE() << "no entity " << name;
  static const EntitySpec none;
  return none;
}

void expect_place(const Where& at, const std::string& file, int line, int column) {
  EXPECT_EQ(fs::path(at.file).filename().string(), file);
  EXPECT_EQ(at.line, line);
  EXPECT_EQ(at.column, column);
}

void expect_literal(const Number& n, double value) {
  EXPECT_TRUE(n.given);
  EXPECT_TRUE(n.expr.empty()) << n.expr.text;
  EXPECT_DOUBLE_EQ(n.value, value);
}

void expect_default(const Number& n, double value) {
  EXPECT_FALSE(n.given);
  EXPECT_TRUE(n.expr.empty());
  EXPECT_DOUBLE_EQ(n.value, value);
  EXPECT_EQ(n.at.line, 0);
}

TEST(PatchGood, EveryGoodPatchLoads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(good)) {
    if (entry.path().extension() != ".toml") continue;
    const LoadedPatch p = load_patch(entry.path());
    EXPECT_TRUE(p) << entry.path() << "\n" << all_errors(p);
    ++count;
  }
  EXPECT_GE(count, 3);
}

TEST(PatchGood, TopLevelOutputRender) {
  const Patch p = load("orbits.toml");
  EXPECT_EQ(p.name, "Orbits");
  EXPECT_EQ(p.description, "Three voices circling the listener");
  EXPECT_EQ(p.seed, 7u);
  EXPECT_EQ(p.output.spatialiser, SpatialiserName::vbap);
  expect_place(p.output.spatialiser_at, "orbits.toml", 8, 15);
  EXPECT_EQ(p.output.layout, "quad");
  EXPECT_EQ(p.output.layout_file, (fs::path(VERSOR_SOURCE_DIR) / "patches/layouts/quad.toml").lexically_normal());
  EXPECT_EQ(p.output.sample_rate, 96000);
  EXPECT_EQ(p.output.block_size, 128);
  expect_literal(p.output.gain_db, -3);
  EXPECT_EQ(p.output.distance_law, DistanceLawName::inverse_square);
  expect_literal(p.output.reference_distance, 2);
  // An expression: its text, the place of the quote and of its first character.
  EXPECT_TRUE(p.output.maximum_distance.given);
  EXPECT_EQ(p.output.maximum_distance.expr.text, "10 * 5");
  expect_place(p.output.maximum_distance.at, "orbits.toml", 15, 20);
  expect_place(p.output.maximum_distance.expr.at, "orbits.toml", 15, 21);
  EXPECT_FALSE(p.output.doppler);
  EXPECT_EQ(p.output.device, "default");  // not given: the default

  EXPECT_EQ(p.render.size, (std::array<int, 2>{1920, 1080}));
  EXPECT_EQ(p.render.fps, 30);
  expect_literal(p.render.background[2], 0.15);
  expect_literal(p.render.camera.position[1], 2);
  expect_literal(p.render.camera.fov, 45);
  expect_default(p.render.camera.target[0], 0);

  ASSERT_TRUE(p.osc.given);
  EXPECT_NE(p.osc.toml.find("port = 9000"), std::string::npos) << p.osc.toml;
  ASSERT_EQ(p.midi.size(), 1u);
  EXPECT_EQ(p.midi[0].source, MidiSource::cc);
  EXPECT_EQ(p.midi[0].number, 7);
  EXPECT_EQ(p.midi[0].port, "nanoKONTROL");
  EXPECT_EQ(p.midi[0].channel, 0);  // not given: any
  EXPECT_EQ(p.midi[0].curve, Curve::exponential);
  EXPECT_FALSE(p.midi[0].out[0].given);  // the parameter's range, filled in by Scene::build
  expect_place(p.midi[0].at, "orbits.toml", 109, 1);
  expect_place(p.midi[0].to_at, "orbits.toml", 112, 6);
}

TEST(PatchGood, Entities) {
  const Patch p = load("orbits.toml");
  ASSERT_EQ(p.entities.size(), 6u);
  EXPECT_EQ(p.entities[0].name, "ball");  // in file order
  EXPECT_EQ(p.entities[5].name, "rider");

  const EntitySpec& ball = entity(p, "ball");
  EXPECT_EQ(ball.kind, EntityKind::frame);
  expect_place(ball.at, "orbits.toml", 31, 1);
  expect_place(ball.name_at, "orbits.toml", 32, 8);
  expect_literal(ball.position[0], 2);
  EXPECT_EQ(ball.position[2].expr.text, "-sqrt(2)");
  expect_place(ball.position[2].expr.at, "orbits.toml", 33, 20);
  const TwistSpec& tw = ball.generators.twist;
  EXPECT_TRUE(tw.given);
  EXPECT_TRUE(tw.line.empty());
  expect_literal(tw.axis[1], 1);
  expect_literal(tw.through[0], 2);
  expect_literal(tw.speed, 0.5);
  expect_literal(tw.pitch, 0.25);
  expect_literal(ball.generators.spin_damping, 0.5);
  expect_default(ball.generators.twist_damping, 1);
  EXPECT_FALSE(ball.generators.spin.given);
  expect_literal(ball.color[1], 0.5);

  const EntitySpec& ring = entity(p, "ring");
  EXPECT_EQ(ring.kind, EntityKind::element);  // implied by `element`
  EXPECT_EQ(ring.element.text, "point(1,0,0) ^ point(0,1,0) ^ point(-1,0,0)");
  expect_place(ring.element.at, "orbits.toml", 40, 12);
  EXPECT_TRUE(ring.generators.twist.given);
  EXPECT_EQ(ring.generators.twist.line.text, "dll(0, 1, 0, 0, 0, 0) * 0.25");
  expect_place(ring.generators.twist.line.at, "orbits.toml", 41, 10);
  expect_default(ring.generators.twist.speed, 0);

  const EntitySpec& arm = entity(p, "arm");
  EXPECT_EQ(arm.kind, EntityKind::chain);
  EXPECT_EQ(arm.joints, 3);
  ASSERT_EQ(arm.links.size(), 3u);
  expect_literal(arm.links[1][0], 0.8);
  ASSERT_EQ(arm.limits.size(), 1u);  // one for all
  EXPECT_EQ(arm.limits[0].expr.text, "pi / 3");
  EXPECT_EQ(arm.target.text, "ball");

  const EntitySpec& water = entity(p, "water");
  EXPECT_EQ(water.kind, EntityKind::fluid);
  EXPECT_EQ(water.cells, (std::array<int, 3>{32, 32, 1}));
  expect_literal(water.spacing, 0.1);
  expect_literal(water.viscosity, 0.001);
  ASSERT_EQ(water.forces.size(), 1u);
  expect_literal(water.forces[0].position[0], 1);
  EXPECT_EQ(water.forces[0].vector_expr.text, "vec(0, sin(t), 0)");
  expect_literal(water.forces[0].radius, 0.5);
  expect_place(water.forces[0].at, "orbits.toml", 58, 1);

  const EntitySpec& sheet = entity(p, "sheet");
  EXPECT_EQ(sheet.shape, MeshShape::torus);
  EXPECT_EQ(sheet.resolution, (std::array<int, 2>{64, 32}));
  expect_literal(sheet.radius, 2);
  expect_literal(sheet.minor_radius, 0.5);
  EXPECT_EQ(sheet.field, "water");
  expect_place(sheet.field_at, "orbits.toml", 70, 9);

  const EntitySpec& rider = entity(p, "rider");
  ASSERT_EQ(rider.generators.keyframes.size(), 2u);
  expect_literal(rider.generators.keyframes[1].time, 2.5);
  // A multi-line string: the newline after """ is not part of it, so the text starts on the next line.
  EXPECT_EQ(rider.generators.keyframes[1].twist.text, "dll(0, 1, 0, 0, 0, 0) * pi / 2");
  expect_place(rider.generators.keyframes[1].twist.at, "orbits.toml", 77, 1);
  expect_place(rider.generators.keyframes[0].twist.at, "orbits.toml", 75, 24);
  EXPECT_EQ(rider.generators.interpolation, Interpolation::linear);
  EXPECT_TRUE(rider.generators.loop);

  EXPECT_EQ(p.listener.name, "listener");
  expect_literal(p.listener.position[1], 1.7);
  EXPECT_TRUE(p.listener.generators.spin.given);
  expect_literal(p.listener.generators.spin.speed, 0.1);
}

TEST(PatchGood, VoicesAndMappings) {
  const Patch p = load("orbits.toml");
  ASSERT_EQ(p.voices.size(), 2u);
  const VoiceSpec& hum = p.voices[0];
  EXPECT_EQ(hum.name, "hum");
  EXPECT_EQ(hum.entity, "ball");
  expect_place(hum.entity_at, "orbits.toml", 84, 10);
  EXPECT_EQ(hum.waveform, WaveformName::fm);
  EXPECT_EQ(hum.frequency.expr.text, "220 * 3 / 2");
  expect_place(hum.frequency.expr.at, "orbits.toml", 86, 14);
  expect_literal(hum.fm_ratio, 1.5);
  expect_literal(hum.fm_index, 2);
  expect_literal(hum.gain_db, -18);
  const VoiceSpec& tip = p.voices[1];
  EXPECT_EQ(tip.joint, 3);
  EXPECT_EQ(tip.waveform, WaveformName::pink_noise);
  EXPECT_EQ(tip.seed, 42u);

  ASSERT_EQ(p.mappings.size(), 1u);
  const MappingSpec& m = p.mappings[0];
  EXPECT_EQ(m.from.text, "ball.speed");
  expect_place(m.from.at, "orbits.toml", 99, 9);
  EXPECT_EQ(m.to, "hum.frequency");
  expect_literal(m.in[1], 5);
  expect_literal(m.out[0], 220);
  EXPECT_EQ(m.curve, Curve::exponential);
  expect_literal(m.smooth, 0.05);
  EXPECT_TRUE(m.clamp);
}

// The defaults of docs/patch.md, against the audio engine's own where it has them.
TEST(PatchGood, DefaultsAreTheEnginesAndTheDocumented) {
  const Patch p = load("minimal.toml");
  EXPECT_EQ(p.name, "minimal");  // the file's name
  EXPECT_EQ(p.seed, 1u);
  ASSERT_EQ(p.voices.size(), 1u);
  const VoiceSpec& v = p.voices[0];
  const versor::audio::VoiceParams engine;
  EXPECT_EQ(v.waveform, WaveformName::sine);
  EXPECT_EQ(static_cast<float>(v.frequency.value), engine.frequency);
  EXPECT_EQ(static_cast<float>(v.gain_db.value), engine.gain_db);
  EXPECT_EQ(static_cast<float>(v.fm_ratio.value), engine.fm_ratio);
  EXPECT_EQ(static_cast<float>(v.fm_index.value), engine.fm_index);
  EXPECT_EQ(static_cast<float>(v.attack.value), engine.attack);
  EXPECT_EQ(static_cast<float>(v.decay.value), engine.decay);
  EXPECT_EQ(static_cast<float>(v.sustain.value), engine.sustain);
  EXPECT_EQ(static_cast<float>(v.release.value), engine.release);
  EXPECT_EQ(static_cast<float>(v.glide.value), engine.glide);
  EXPECT_EQ(v.seed, engine.seed);
  EXPECT_FALSE(v.frequency.given);
  EXPECT_EQ(v.joint, -1);

  const versor::audio::DistanceModel distance;
  EXPECT_EQ(p.output.distance_law, DistanceLawName::inverse);
  EXPECT_EQ(distance.law, versor::audio::DistanceLaw::inverse);
  EXPECT_EQ(static_cast<float>(p.output.reference_distance.value), distance.reference);
  EXPECT_EQ(static_cast<float>(p.output.maximum_distance.value), distance.maximum);
  EXPECT_EQ(static_cast<float>(p.output.speed_of_sound.value), versor::audio::EngineConfig{}.speed_of_sound);
  EXPECT_EQ(p.output.spatialiser, SpatialiserName::stereo);
  expect_default(p.output.gain_db, 0);
  EXPECT_TRUE(p.output.layout_file.empty());

  expect_default(p.render.camera.position[2], 5);
  expect_default(p.render.camera.fov, 60);

  const EntitySpec& a = entity(p, "a");
  EXPECT_EQ(a.kind, EntityKind::frame);
  expect_default(a.size, 1);
  expect_default(a.axis[2], 1);
  expect_default(a.generators.scale, 1);
  expect_default(a.generators.twist.axis[1], 1);  // an absent twist still has the documented defaults
  EXPECT_FALSE(a.generators.twist.given);
  expect_default(a.generators.move_damping, 1);
  expect_default(a.alpha, 1);
  expect_default(a.color[0], 1);
  const EntitySpec& c = entity(p, "c");
  ASSERT_EQ(c.links.size(), 1u);
  expect_default(c.links[0][0], 1);
  ASSERT_EQ(c.limits.size(), 1u);
  EXPECT_DOUBLE_EQ(c.limits[0].value, 3.141592653589793);  // π: free
  EXPECT_EQ(entity(p, "d").kind, EntityKind::hyper_fluid);
  expect_default(entity(p, "d").spacing, 0.25);
  expect_default(entity(p, "e").minor_radius, 0.25);

  ASSERT_EQ(p.mappings.size(), 1u);
  expect_default(p.mappings[0].in[1], 1);
  expect_default(p.mappings[0].exponent, 1);
  EXPECT_EQ(p.mappings[0].curve, Curve::linear);
  EXPECT_FALSE(p.osc.given);
}

// What the loader fills without a key is what a spec built in code starts with (patch.hpp's own
// initialisers), so a Scene made from code and one made from a patch agree.
TEST(PatchGood, DefaultsAgreeWithTheStructs) {
  const Patch p = load("minimal.toml");
  const Patch blank;
  EXPECT_EQ(p.seed, blank.seed);
  const OutputSpec o;
  EXPECT_EQ(p.output.spatialiser, o.spatialiser);
  EXPECT_EQ(p.output.order, o.order);
  EXPECT_EQ(p.output.decode, o.decode);
  EXPECT_EQ(p.output.device, o.device);
  EXPECT_EQ(p.output.host_api, o.host_api);
  EXPECT_EQ(p.output.sample_rate, o.sample_rate);
  EXPECT_EQ(p.output.block_size, o.block_size);
  EXPECT_EQ(p.output.distance_law, o.distance_law);
  EXPECT_EQ(p.output.doppler, o.doppler);
  const RenderSpec r;
  EXPECT_EQ(p.render.size, r.size);
  EXPECT_EQ(p.render.fps, r.fps);
  const EntitySpec e;
  const EntitySpec& a = entity(p, "a");
  EXPECT_EQ(a.cells, e.cells);
  EXPECT_EQ(a.resolution, e.resolution);
  EXPECT_EQ(a.shape, e.shape);
  EXPECT_EQ(a.visible, e.visible);
  EXPECT_EQ(a.generators.interpolation, e.generators.interpolation);
  EXPECT_EQ(a.generators.loop, e.generators.loop);
  const VoiceSpec v;
  EXPECT_EQ(p.voices[0].joint, v.joint);
  EXPECT_EQ(p.voices[0].waveform, v.waveform);
  EXPECT_EQ(p.voices[0].air_absorption, v.air_absorption);
  EXPECT_EQ(p.voices[0].seed, v.seed);
  const MappingSpec m;
  EXPECT_EQ(p.mappings[0].curve, m.curve);
  EXPECT_EQ(p.mappings[0].clamp, m.clamp);
}

TEST(PatchGood, IncludesComeFirstAndTheIncludingFileWins) {
  const Patch p = load("with_includes.toml");
  // shared.toml (through room.toml, and only once), room.toml, then this file.
  ASSERT_EQ(p.entities.size(), 3u);
  EXPECT_EQ(p.entities[0].name, "floor");
  EXPECT_EQ(p.entities[1].name, "wall");
  EXPECT_EQ(p.entities[2].name, "main");
  EXPECT_EQ(fs::path(p.entities[0].at.file), good / "parts/shared.toml");  // named from the top file as given
  ASSERT_EQ(p.voices.size(), 1u);
  EXPECT_EQ(p.voices[0].entity, "wall");
  // [output]: room.toml's keys, this file's gain_db over room's.
  EXPECT_EQ(p.output.spatialiser, SpatialiserName::binaural);
  EXPECT_EQ(p.output.order, 1);
  expect_literal(p.output.gain_db, -3);
  EXPECT_EQ(fs::path(p.output.gain_db.at.file), good / "with_includes.toml");
  // [render.camera], a section under [render]: merged the same way.
  expect_literal(p.render.camera.position[2], 9);
  expect_literal(p.render.camera.fov, 40);
  // [listener]: room's position stays; this file's twist replaces room's whole (a string for a table).
  expect_literal(p.listener.position[1], 1.7);
  EXPECT_EQ(p.listener.generators.twist.line.text, "dll(0, 1, 0, 0, 0, 0) * 0.1");
  expect_default(p.listener.generators.twist.speed, 0);
  expect_default(p.listener.generators.twist.axis[2], 0);
  // Every file, the top one first, for hot reload.
  ASSERT_EQ(p.files.size(), 4u);
  EXPECT_EQ(p.files[0], fs::weakly_canonical(good / "with_includes.toml"));
  EXPECT_EQ(p.files[1], fs::weakly_canonical(good / "parts/room.toml"));
  EXPECT_EQ(p.files[2], fs::weakly_canonical(good / "parts/shared.toml"));
  EXPECT_EQ(p.files[3], fs::weakly_canonical(good / "parts/voices.toml"));
}

TEST(PatchGood, ParseFromTextResolvesAgainstTheFolder) {
  const LoadedPatch p =
      parse_patch("include = 'parts/shared.toml'\n[[voice]]\nname = 'v'\nentity = 'floor'\n", "live.toml", good);
  ASSERT_TRUE(p) << all_errors(p);
  ASSERT_EQ(p.patch->entities.size(), 1u);
  EXPECT_EQ(p.patch->entities[0].name, "floor");
  EXPECT_EQ(p.patch->name, "live");
}

// Text outside ASCII: toml++ 3.3's whitespace test has an unreachable branch for U+00A1-U+0499 (its
// issue 190), reached after a line-ending backslash in a multi-line string; the library gives the
// string. Places count code points.
TEST(PatchGood, TextOutsideAscii) {
  const LoadedPatch p = parse_patch(
      "description = \"\"\"\\\n\u00a7 \u00e9t\u00e9\"\"\"\nname = \"\u00c9t\u00e9\"\n[[voice]]\nname = 'v'\n"
      "entity = 'e'\nfrequency = \"220 * 2\" # \u00e9\n",
      "utf8.toml", good);
  ASSERT_TRUE(p) << all_errors(p);
  EXPECT_EQ(p.patch->description, "\u00a7 \u00e9t\u00e9");
  EXPECT_EQ(p.patch->name, "\u00c9t\u00e9");
  const LoadedPatch q = parse_patch("[[voice]]\nname = '\u00e9t\u00e9'\nentity = 'e'\n", "utf8.toml", good);
  ASSERT_EQ(q.errors.size(), 1u);
  EXPECT_EQ(
      q.errors[0].to_string(),
      "utf8.toml:2:8: error: 'name' must be a name (a letter, then letters, digits or _), found \"\u00e9t\u00e9\"");
  // The second expression starts at code point 19 of its line (byte 20: é is two bytes).
  const LoadedPatch r =
      parse_patch("[[entity]]\nname = 'e'\nposition = [\"\u00e9\", \"sqrt(2)\", 0]\n", "utf8.toml", good);
  ASSERT_TRUE(r) << all_errors(r);
  EXPECT_EQ(r.patch->entities[0].position[1].expr.text, "sqrt(2)");
  expect_place(r.patch->entities[0].position[1].expr.at, "utf8.toml", 3, 19);
}

TEST(PatchGood, ChoicesMapToTheirEnumerators) {
  const auto waveform = [](const std::string& name) {
    const LoadedPatch p =
        parse_patch("[[voice]]\nname = 'v'\nentity = 'e'\nwaveform = '" + name + "'\n", "w.toml", good);
    EXPECT_TRUE(p) << all_errors(p);
    return p ? p.patch->voices[0].waveform : WaveformName::sine;
  };
  EXPECT_EQ(waveform("sine"), WaveformName::sine);
  EXPECT_EQ(waveform("saw"), WaveformName::saw);
  EXPECT_EQ(waveform("square"), WaveformName::square);
  EXPECT_EQ(waveform("triangle"), WaveformName::triangle);
  EXPECT_EQ(waveform("white_noise"), WaveformName::white_noise);
  EXPECT_EQ(waveform("pink_noise"), WaveformName::pink_noise);
  EXPECT_EQ(waveform("fm"), WaveformName::fm);
  const auto output = [](const std::string& text) {
    const LoadedPatch p = parse_patch("[output]\n" + text + "\n", "o.toml", good);
    EXPECT_TRUE(p) << all_errors(p);
    return p ? p.patch->output : OutputSpec{};
  };
  EXPECT_EQ(output("spatialiser = 'ambisonics'").spatialiser, SpatialiserName::ambisonics);
  EXPECT_EQ(output("spatialiser = 'binaural'").spatialiser, SpatialiserName::binaural);
  EXPECT_EQ(output("distance_law = 'none'").distance_law, DistanceLawName::none);
  EXPECT_EQ(output("distance_law = 'linear'").distance_law, DistanceLawName::linear);
  const auto entity_of = [](const std::string& text) {
    const LoadedPatch p = parse_patch("[[entity]]\nname = 'e'\n" + text + "\n", "e.toml", good);
    EXPECT_TRUE(p) << all_errors(p);
    return p ? p.patch->entities[0] : EntitySpec{};
  };
  EXPECT_EQ(entity_of("kind = 'mesh'\nshape = 'sphere'").shape, MeshShape::sphere);
  EXPECT_EQ(entity_of("kind = 'fluid'").kind, EntityKind::fluid);
  EXPECT_EQ(entity_of("interpolation = 'quadric'").generators.interpolation, Interpolation::quadric);
  const auto curve = [](const std::string& name) {
    const LoadedPatch p =
        parse_patch("[[mapping]]\nfrom = 't'\nto = 'v.gain_db'\ncurve = '" + name + "'\n", "m.toml", good);
    EXPECT_TRUE(p) << all_errors(p);
    return p ? p.patch->mappings[0].curve : Curve::linear;
  };
  EXPECT_EQ(curve("db"), Curve::db);
  EXPECT_EQ(curve("power"), Curve::power);
}

}  // namespace
