// MidiInput without a MIDI system: a fed port (the callback's path, decoder and ring, with the bytes
// given by the test), the errors of ports that cannot open, and the learns that cannot be written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <versor/midi/input.hpp>
#include <versor/scene/reload.hpp>

namespace {

namespace fs = std::filesystem;
using namespace versor;

const std::string base = R"P([[entity]]
name = "ball"
[[voice]]
name = "tone"
entity = "ball"
)P";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MidiInput, AFedPortTakesTheCallbacksPath) {
  const auto loaded = scene::parse_patch(base + "[[midi]]\nfrom = \"cc 7\"\nport = \"b\"\nto = \"tone.spread\"\n",
                                         "test.toml", VERSOR_MIDI_TEST_DIR);
  auto built = scene::Scene::build(*loaded.patch);
  ASSERT_TRUE(built);
  scene::Scene& s = *built.scene;
  midi::MidiInput input;
  const int a = input.open_feed("a").port, b = input.open_feed("B").port;
  input.bind(s);
  const std::uint8_t cc[] = {0xB0, 7, 127};
  input.feed(a, cc);
  input.apply(s);
  EXPECT_EQ(s.params().get(*s.params().find("tone.spread")), 0);  // port "a" is not "b"
  input.feed(b, cc);
  input.apply(s);
  EXPECT_EQ(s.params().get(*s.params().find("tone.spread")), 1);
  const midi::Counts c = input.counts();
  EXPECT_EQ(c.received, 2u);
  EXPECT_EQ(c.applied, 1u);
  EXPECT_EQ(c.unbound, 1u);
  EXPECT_EQ(input.port_name(b), "B");
  EXPECT_EQ(input.port_name(7), "");
}

TEST(MidiInput, PortsThatCannotOpenSayWhy) {
  ::setenv("JACK_DEFAULT_SERVER", "versor_no_such_server", 1);  // no server of that name runs
  ::setenv("JACK_NO_START_SERVER", "1", 1);
  midi::MidiInput input({.api = midi::Api::jack});
  const auto missing = input.open("nanoKONTROL");
  EXPECT_FALSE(missing);
  EXPECT_EQ(missing.error.rfind("no MIDI port named 'nanoKONTROL': there are no MIDI ports", 0), 0u) << missing.error;
  const auto virtual_port = input.open_virtual("control");
  EXPECT_FALSE(virtual_port);
  EXPECT_NE(virtual_port.error.find("cannot open MIDI port 'control'"), std::string::npos) << virtual_port.error;
  EXPECT_FALSE(input.open(3));
  EXPECT_EQ(input.port_count(), 0);
}

TEST(MidiInput, ALearnThatCannotBeWrittenSaysWhyAndStaysLive) {
  const fs::path folder = fs::temp_directory_path() / ("versor_midi_input_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  // A patch whose `midi` is an inline array: a [[midi]] table after it would not be TOML.
  const fs::path file = folder / "inline.toml";
  const std::string text = "midi = []\n" + base;
  std::ofstream(file, std::ios::binary) << text;
  auto loaded = scene::load_scene(file);
  ASSERT_TRUE(loaded) << (loaded.errors.empty() ? "" : loaded.errors[0]);
  scene::Scene& s = *loaded.scene;
  midi::MidiInput input;
  const int port = input.open_feed("fed").port;
  input.bind(s);
  ASSERT_TRUE(input.learn("tone.fm_ratio", s));
  const std::uint8_t bend[] = {0xE3, 0x00, 0x40};
  input.feed(port, bend);
  input.apply(s);
  const auto learned = input.take_learned();
  ASSERT_EQ(learned.size(), 1u);
  EXPECT_EQ(learned[0].file, "");
  EXPECT_EQ(learned[0].error.rfind("the learned binding would make the patch invalid: " + file.string() + ":", 0), 0u)
      << learned[0].error;
  EXPECT_EQ(read(file), text);  // untouched
  EXPECT_EQ(learned[0].toml, "[[midi]]  # learned\nfrom = \"bend\"\nchannel = 4\nto = \"tone.fm_ratio\"\n");
  EXPECT_EQ(s.params().get(*s.params().find("tone.fm_ratio")), 32);  // live: the centre of [0, 64]
  fs::remove_all(folder);

  // A scene whose patch is no file at all.
  auto built = scene::Scene::build(*scene::parse_patch(base, "", ".").patch);
  ASSERT_TRUE(built);
  ASSERT_TRUE(input.learn("tone.spread", *built.scene));
  const std::uint8_t program[] = {0xC0, 5};
  input.feed(port, program);
  input.apply(*built.scene);
  EXPECT_EQ(input.take_learned().at(0).error, "the scene has no patch file");
}

}  // namespace
