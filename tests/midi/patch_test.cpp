// The patch's [[midi]] table: what the loader reads from it, every kind of error with its place (the
// loader's, and Scene::build's for parameters), and docs/midi.md's patches, which must load and build.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <versor/midi/binding.hpp>
#include <versor/scene/scene.hpp>

namespace {

using namespace versor::scene;

const std::string base = R"P([[entity]]
name = "ball"
[[voice]]
name = "tone"
entity = "ball"
)P";  // five lines: a binding's first line is line 6

std::vector<std::string> errors_of(const std::string& text) {
  const LoadedPatch loaded = parse_patch(text, "test.toml", VERSOR_MIDI_TEST_DIR);
  std::vector<std::string> out;
  for (const auto& d : loaded.errors) out.push_back(d.to_string());
  if (!loaded) return out;
  const Scene::Built built = Scene::build(*loaded.patch);
  for (const auto& d : built.errors) out.push_back(d.to_string());
  return out;
}

TEST(MidiPatch, ReadsEveryKey) {
  const LoadedPatch loaded = parse_patch(base + R"P([[midi]]
from = "notes"
channel = 10
port = "Keystation"
to = "tone.frequency"
gain = "tone.gain_db"
out = [-30, "-6"]
curve = "db"
smooth = 0.02
on = -3
off = -120
[[midi]]
from = "  cc14   31 "
to = "tone.spread"
curve = "power"
exponent = 2
)P",
                                         "test.toml", VERSOR_MIDI_TEST_DIR);
  ASSERT_TRUE(loaded) << loaded.errors[0].to_string();
  ASSERT_EQ(loaded.patch->midi.size(), 2u);
  const MidiSpec& m = loaded.patch->midi[0];
  EXPECT_EQ(m.source, MidiSource::notes);
  EXPECT_EQ(m.number, -1);
  EXPECT_EQ(m.channel, 10);
  EXPECT_EQ(m.port, "Keystation");
  EXPECT_EQ(m.to, "tone.frequency");
  EXPECT_EQ(m.gain, "tone.gain_db");
  EXPECT_EQ(m.out[0].value, -30);
  EXPECT_EQ(m.out[1].expr.text, "-6");
  EXPECT_EQ(m.curve, Curve::db);
  EXPECT_EQ(m.smooth.value, 0.02);
  EXPECT_TRUE(m.on.given);
  EXPECT_EQ(m.off.value, -120);
  EXPECT_EQ(m.at.line, 6);
  EXPECT_EQ(m.to_at.line, 10);
  EXPECT_EQ(m.to_at.column, 6);
  const MidiSpec& w = loaded.patch->midi[1];
  EXPECT_EQ(w.source, MidiSource::cc14);
  EXPECT_EQ(w.number, 31);
  EXPECT_EQ(w.channel, 0);  // any
  EXPECT_FALSE(w.out[0].given);
  EXPECT_FALSE(w.on.given);

  // Scene::build evaluates the numbers into its copy of the patch, and an absent out is the range.
  const Scene::Built built = Scene::build(*loaded.patch);
  ASSERT_TRUE(built) << built.errors[0].to_string();
  const auto& specs = built.scene->patch().midi;
  EXPECT_EQ(specs[0].out[1].value, -6);
  EXPECT_TRUE(specs[0].out[1].expr.empty());
  EXPECT_EQ(specs[1].out[0].value, 0);  // tone.spread: [0, 1]
  EXPECT_EQ(specs[1].out[1].value, 1);
  EXPECT_EQ(specs[1].exponent.value, 2);
}

TEST(MidiPatch, EveryErrorHasItsPlace) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"from = \"bnd\"\nto = \"tone.spread\"",
       "test.toml:7:9: error: unknown MIDI source 'bnd' (did you mean 'bend'?): expected cc N, cc14 N, note N, notes, "
       "bend, aftertouch, poly N or program"},
      {"from = \" \"\nto = \"tone.spread\"",
       "test.toml:7:9: error: 'from' names no MIDI source: expected cc N, cc14 N, note N, notes, bend, aftertouch, "
       "poly N or program"},
      {"from = \"cc 200\"\nto = \"tone.spread\"", "test.toml:7:9: error: controller 200 of 'cc' must be in [0, 127]"},
      {"from = \"cc14 40\"\nto = \"tone.spread\"",
       "test.toml:7:9: error: controller 40 of 'cc14' must be in [0, 31] (the MSB's controller; its LSB is controller "
       "N + 32)"},
      {"from = \"poly x\"\nto = \"tone.spread\"",
       "test.toml:7:9: error: 'poly' needs a note number (a whole number), found 'x'"},
      {"from = \"note\"\nto = \"tone.spread\"", "test.toml:7:9: error: 'note' needs a note number: \"note 60\""},
      {"from = \"bend 3\"\nto = \"tone.spread\"",
       "test.toml:7:9: error: 'bend' takes no number, found 'bend 3' (write \"bend\")"},
      {"from = 7\nto = \"tone.spread\"", "test.toml:7:8: error: 'from' must be a string, found an integer"},
      {"from = \"cc 1\"\nchannel = 17\nto = \"tone.spread\"",
       "test.toml:8:11: error: 'channel' must be in [1, 16], found 17"},
      {"from = \"cc 1\"\nto = \"tone.spread\"\ngain = \"tone.gain_db\"",
       "test.toml:9:8: error: 'gain' is a key of notes bindings (from = \"notes\"): the velocity's parameter"},
      {"from = \"bend\"\nto = \"tone.spread\"\noff = 0",
       "test.toml:9:7: error: 'off' is a key of note bindings (from = \"note N\" or \"notes\")"},
      {"from = \"notes\"\nto = \"tone.frequency\"\non = 0",
       "test.toml:9:6: error: 'on' of a notes binding needs 'gain': the parameter it sets"},
      {"from = \"cc 1\"\nto = \"tone.spread\"\ncurve = \"exponential\"\nout = [0, 1]",
       "test.toml:10:7: error: curve 'exponential' needs 'out' of one sign (equal ratios never reach 0), found [0, 1]"},
      {"from = \"cc 1\"\nto = \"tone.spread\"\nsmoth = 0.1",
       "test.toml:9:1: error: unknown key 'smoth' in [[midi]] (did you mean 'smooth'?)"},
      {"from = \"cc 1\"",
       "test.toml:6:1: error: [[midi]] has no 'to': the parameter it drives (notes: the note's "
       "frequency in Hz, A4 = note 69 = 440 Hz)"},
      // Scene::build: the parameters, with the nearest name.
      {"from = \"cc 1\"\nto = \"tone.frequncy\"",
       "test.toml:8:6: error: MIDI binding 'to': unknown parameter 'tone.frequncy' (did you mean 'tone.frequency'?)"},
      {"from = \"notes\"\nto = \"tone.frequency\"\ngain = \"tone.gain\"",
       "test.toml:9:8: error: MIDI binding 'gain': unknown parameter 'tone.gain' (did you mean 'tone.gain_db'?)"},
      {"from = \"cc 1\"\nto = \"output.gain_db\"\ncurve = \"exponential\"",
       "test.toml:6:1: error: an exponential curve needs an output range of one sign without 0; out = "
       "[-120.000000, 24.000000] (the parameter's range)"},
  };
  for (const auto& [binding, expected] : cases) {
    const auto errors = errors_of(base + "[[midi]]\n" + binding + "\n");
    ASSERT_EQ(errors.size(), 1u) << binding << (errors.size() > 1 ? "\n" + errors[1] : "");
    EXPECT_EQ(errors[0], expected) << binding;
  }
}

// Every ```toml block of docs/midi.md is a whole patch: it loads and builds.
TEST(MidiPatch, TheDocsPatchesBuild) {
  std::ifstream in(std::filesystem::path(VERSOR_SOURCE_DIR) / "docs/midi.md");
  ASSERT_TRUE(in);
  std::string line, block;
  bool inside = false;
  int count = 0, start = 0, number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!inside && line == "```toml") {
      inside = true, block.clear(), start = number;
    } else if (inside && line == "```") {
      inside = false;
      ++count;
      const auto errors = errors_of(block);
      EXPECT_TRUE(errors.empty()) << "docs/midi.md:" << start << ": " << (errors.empty() ? "" : errors[0]);
    } else if (inside) {
      block += line + "\n";
    }
  }
  EXPECT_GE(count, 2);
}

TEST(MidiBinding, ValuesAgainstTheTables) {
  using versor::midi::Event;
  using versor::midi::EventKind;
  using versor::midi::unit_value;
  const auto bend = [](int v) {
    return unit_value(MidiSource::bend, Event{.kind = EventKind::bend, .value = static_cast<std::uint16_t>(v)});
  };
  EXPECT_EQ(bend(0), 0);
  EXPECT_EQ(bend(8192), 0.5);
  EXPECT_EQ(bend(16383), 1);
  EXPECT_EQ(bend(4096), 0.25);
  EXPECT_EQ(unit_value(MidiSource::cc14, Event{.wide = 16383}), 1);
  EXPECT_EQ(unit_value(MidiSource::cc, Event{.value = 127}), 1);
  // Equal temperament, A4 = 440 Hz (the standard table of note frequencies).
  EXPECT_NEAR(versor::midi::note_frequency(60), 261.6255653005986, 1e-9);   // C4
  EXPECT_NEAR(versor::midi::note_frequency(21), 27.5, 1e-12);               // A0
  EXPECT_NEAR(versor::midi::note_frequency(108), 4186.009044809578, 1e-9);  // C8
  EXPECT_EQ(versor::midi::note_frequency(69), 440);
  // cc14 N takes both controllers of its pair, and no others.
  EXPECT_TRUE(versor::midi::takes(MidiSource::cc14, 5, Event{.kind = EventKind::control, .number = 5}));
  EXPECT_TRUE(versor::midi::takes(MidiSource::cc14, 5, Event{.kind = EventKind::control, .number = 37}));
  EXPECT_FALSE(versor::midi::takes(MidiSource::cc14, 5, Event{.kind = EventKind::control, .number = 69}));
  EXPECT_FALSE(versor::midi::takes(MidiSource::cc, 5, Event{.kind = EventKind::note_on, .number = 5}));
}

}  // namespace
