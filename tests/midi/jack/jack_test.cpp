// MIDI through JACK, with no hardware: midi_jack.sh starts a JACK server on the dummy back-end; the test
// is the controller (an RtMidiOut on JACK, RtMidi's own code) connected to the MidiInput's port, and sends
// controllers, 14-bit pairs, notes, bend, SysEx and clock. The parameters must take the values the
// bindings' curves give, computed here from the formulas of docs/midi.md (not through the library's
// Transfer), and the smoothing must close on its target as exp(−t/τ).
#include <RtMidi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <versor/audio/rt_guard.hpp>
#include <versor/midi/input.hpp>
#include <versor/scene/reload.hpp>

namespace {

namespace fs = std::filesystem;
using namespace versor;
using Bytes = std::vector<unsigned char>;

// The patch of most tests: one voice and a twisting entity, every binding in the file.
const std::string base = R"P(
[render]
fps = 60

[[entity]]
name = "ball"
twist = { axis = [0, 1, 0], speed = 0.5 }

[[voice]]
name = "tone"
entity = "ball"
frequency = 220
gain_db = -12
)P";

std::unique_ptr<scene::Scene> build(const std::string& text) {
  const auto loaded = scene::parse_patch(text, "test.toml", VERSOR_MIDI_TEST_DIR);
  std::string all;
  for (const auto& d : loaded.errors) all += d.to_string() + "\n";
  EXPECT_TRUE(loaded) << all;
  if (!loaded) return nullptr;
  auto built = scene::Scene::build(*loaded.patch);
  for (const auto& d : built.errors) all += d.to_string() + "\n";
  EXPECT_TRUE(built) << all;
  return std::move(built.scene);
}

double param(const scene::Scene& s, std::string_view name) {
  const auto i = s.params().find(name);
  EXPECT_TRUE(i) << name;
  return i ? s.params().get(*i) : std::nan("");
}

// RtMidi 5.0's ~MidiOutJack frees its ring buffer while JACK's process callback may still be reading it
// (the tests crashed now and then in jack_ringbuffer_peek). With the port closed first, the callback
// returns at once; a few JACK cycles later (2.7 ms each) nothing reads the buffer any more.
void close_then_wait(RtMidiOut& out) {
  out.closePort();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

// The controller: an RtMidiOut on JACK connected to one of our ports.
class Controller {
 public:
  explicit Controller(const std::string& port) : out_(RtMidi::UNIX_JACK, "controller") {
    for (unsigned i = 0; i < out_.getPortCount(); ++i)
      if (out_.getPortName(i).find(port) != std::string::npos) {
        out_.openPort(i, "out");
        break;
      }
    EXPECT_TRUE(out_.isPortOpen()) << "no JACK MIDI port named " << port;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the connection is made in JACK's next cycle
  }
  ~Controller() { close_then_wait(out_); }
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  void send(Bytes b) { out_.sendMessage(&b); }

 private:
  RtMidiOut out_;
};

// Waits until the input has decoded `messages` channel messages in all (JACK delivers in its next cycle).
bool wait_for(const midi::MidiInput& in, std::uint64_t messages) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (in.counts().received < messages)
    if (std::chrono::steady_clock::now() > until)
      return false;
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return true;
}

struct Rig {
  midi::MidiInput input{{.api = midi::Api::jack, .client = "versor"}};
  std::unique_ptr<scene::Scene> scene;
  std::unique_ptr<Controller> controller;
  std::uint64_t sent = 0;

  explicit Rig(const std::string& bindings, const std::string& port = "control") {
    const auto opened = input.open_virtual(port);
    EXPECT_TRUE(opened) << opened.error;
    scene = build(base + bindings);
    if (scene) input.bind(*scene);
    controller = std::make_unique<Controller>("versor:" + port);
  }
  // Sends the messages and applies them (one frame).
  void play(std::initializer_list<Bytes> messages) {
    for (const Bytes& m : messages) controller->send(m);
    sent += messages.size();
    ASSERT_TRUE(wait_for(input, sent)) << "received " << input.counts().received << " of " << sent;
    input.apply(*scene);
  }
};

TEST(MidiJack, ControllerLinear) {
  Rig rig(R"P(
[[midi]]
from = "cc 7"
to = "tone.fm_index"
out = [0, 10]
)P");
  rig.play({{0xB0, 7, 64}});
  EXPECT_NEAR(param(*rig.scene, "tone.fm_index"), 64.0 / 127.0 * 10.0, 1e-12);
  rig.play({{0xB0, 7, 127}});
  EXPECT_EQ(param(*rig.scene, "tone.fm_index"), 10);
  rig.play({{0xB0, 7, 0}});
  EXPECT_EQ(param(*rig.scene, "tone.fm_index"), 0);
  const midi::Counts c = rig.input.counts();
  EXPECT_EQ(c.received, 3u);
  EXPECT_EQ(c.applied, 3u);
  EXPECT_EQ(c.unbound, 0u);
}

TEST(MidiJack, ControllerExponentialAndDefaultRange) {
  Rig rig(R"P(
[[midi]]
from = "cc 1"
to = "tone.frequency"
out = [110, 880]
curve = "exponential"

[[midi]]
from = "cc 2"
to = "tone.spread"
)P");
  rig.play({{0xB0, 1, 127}});
  EXPECT_DOUBLE_EQ(param(*rig.scene, "tone.frequency"), 880);
  rig.play({{0xB0, 1, 0}});
  EXPECT_DOUBLE_EQ(param(*rig.scene, "tone.frequency"), 110);
  rig.play({{0xB0, 1, 64}});
  EXPECT_NEAR(param(*rig.scene, "tone.frequency"), 110 * std::pow(8.0, 64.0 / 127.0), 1e-9);  // three octaves
  // No `out`: the parameter's own range, [0, 1] for a spread.
  rig.play({{0xB0, 2, 32}});
  EXPECT_NEAR(param(*rig.scene, "tone.spread"), 32.0 / 127.0, 1e-12);
}

TEST(MidiJack, FourteenBitPair) {
  Rig rig(R"P(
[[midi]]
from = "cc14 1"
to = "tone.fm_ratio"
out = [0, 8]
)P");
  rig.play({{0xB0, 1, 0x40}, {0xB0, 33, 0x00}});  // 0x2000: the middle of 0 … 16383, to 3e-5
  EXPECT_NEAR(param(*rig.scene, "tone.fm_ratio"), 8.0 * 0x2000 / 16383.0, 1e-12);
  EXPECT_NEAR(param(*rig.scene, "tone.fm_ratio"), 4.0, 8.0 / 16383);
  rig.play({{0xB0, 33, 0x7F}});  // the LSB alone: a fine step
  EXPECT_NEAR(param(*rig.scene, "tone.fm_ratio"), 8.0 * 0x207F / 16383.0, 1e-12);
  rig.play({{0xB0, 1, 0x7F}, {0xB0, 33, 0x7F}});
  EXPECT_EQ(param(*rig.scene, "tone.fm_ratio"), 8);
}

TEST(MidiJack, BendIsCentred) {
  Rig rig(R"P(
[[midi]]
from = "bend"
to = "ball.twist.speed"
out = [-2, 2]
)P");
  rig.play({{0xE0, 0x00, 0x40}});
  EXPECT_EQ(param(*rig.scene, "ball.twist.speed"), 0);  // 8192: the centre, exactly
  rig.play({{0xE0, 0x7F, 0x7F}});
  EXPECT_EQ(param(*rig.scene, "ball.twist.speed"), 2);
  rig.play({{0xE0, 0x00, 0x00}});
  EXPECT_EQ(param(*rig.scene, "ball.twist.speed"), -2);
  rig.play({{0xE0, 0x00, 0x20}});  // 4096: half-way down
  EXPECT_NEAR(param(*rig.scene, "ball.twist.speed"), -1, 1e-12);
}

TEST(MidiJack, NotesPlayMonophonically) {
  Rig rig(R"P(
[[midi]]
from = "notes"
to = "tone.frequency"
gain = "tone.gain_db"
out = [-40, 0]
off = -120
)P");
  rig.play({{0x90, 69, 127}});
  EXPECT_NEAR(param(*rig.scene, "tone.frequency"), 440, 1e-9);
  EXPECT_EQ(param(*rig.scene, "tone.gain_db"), 0);
  rig.play({{0x90, 72, 64}});  // C5, three semitones up: 440 · 2^(3/12)
  EXPECT_NEAR(param(*rig.scene, "tone.frequency"), 523.2511306011972, 1e-9);
  EXPECT_NEAR(param(*rig.scene, "tone.gain_db"), -40 + 40 * 64.0 / 127.0, 1e-12);
  rig.play({{0x80, 72, 0}});  // the held A returns
  EXPECT_NEAR(param(*rig.scene, "tone.frequency"), 440, 1e-9);
  EXPECT_NEAR(param(*rig.scene, "tone.gain_db"), -40 + 40 * 64.0 / 127.0, 1e-12);
  rig.play({{0x90, 69, 0}});  // note on with velocity 0: the last note ends
  EXPECT_EQ(param(*rig.scene, "tone.gain_db"), -120);
  rig.play({{0x90, 45, 100}});  // A2
  EXPECT_NEAR(param(*rig.scene, "tone.frequency"), 110, 1e-9);
}

TEST(MidiJack, NoteSetsOnAndOffValues) {
  Rig rig(R"P(
[[midi]]
from = "note 36"
to = "ball.twist.speed"
on = 3
off = 0.25

[[midi]]
from = "note 38"
to = "tone.fm_index"
out = [0, 127]
)P");
  rig.play({{0x99, 36, 10}});
  EXPECT_EQ(param(*rig.scene, "ball.twist.speed"), 3);
  rig.play({{0x89, 36, 10}});
  EXPECT_EQ(param(*rig.scene, "ball.twist.speed"), 0.25);
  rig.play({{0x99, 38, 93}});                                // no `on`: the velocity, through out
  EXPECT_DOUBLE_EQ(param(*rig.scene, "tone.fm_index"), 64);  // clamped into the parameter's [0, 64]
  rig.play({{0x99, 38, 50}, {0x89, 38, 0}});                 // no `off`: the value stays
  EXPECT_DOUBLE_EQ(param(*rig.scene, "tone.fm_index"), 50);
  rig.play({{0x99, 37, 100}});  // a note nothing takes
  EXPECT_EQ(rig.input.counts().unbound, 1u);
}

TEST(MidiJack, ChannelAndPortFilters) {
  Rig rig(R"P(
[[midi]]
from = "cc 10"
channel = 2
to = "tone.spread"

[[midi]]
from = "cc 10"
port = "KEYS"
to = "tone.directivity"
)P");
  const auto keys = rig.input.open_virtual("keys");
  ASSERT_TRUE(keys) << keys.error;
  Controller second(":keys");   // each port is a JACK client of its own: versor-01:keys
  rig.play({{0xB0, 10, 127}});  // channel 1, port control: neither
  EXPECT_EQ(param(*rig.scene, "tone.spread"), 0);
  EXPECT_EQ(param(*rig.scene, "tone.directivity"), 0);
  EXPECT_EQ(rig.input.counts().unbound, 1u);
  rig.play({{0xB1, 10, 127}});  // channel 2
  EXPECT_EQ(param(*rig.scene, "tone.spread"), 1);
  EXPECT_EQ(param(*rig.scene, "tone.directivity"), 0);
  second.send({0xB5, 10, 127});  // port keys (any case), channel 6
  ++rig.sent;
  ASSERT_TRUE(wait_for(rig.input, rig.sent));
  rig.input.apply(*rig.scene);
  EXPECT_EQ(param(*rig.scene, "tone.directivity"), 1);
}

TEST(MidiJack, SmoothingClosesAsExpMinusTOverTau) {
  Rig rig(R"P(
[[midi]]
from = "cc 7"
to = "tone.fm_index"
out = [0, 10]
smooth = 0.1
)P");
  // From the parameter's value (0) towards 10: after k frames of 1/60 s, 10 (1 − e^(−k/(60 · 0.1))).
  rig.play({{0xB0, 7, 127}});
  EXPECT_NEAR(param(*rig.scene, "tone.fm_index"), 10 * (1 - std::exp(-1.0 / 6)), 1e-12);
  for (int k = 2; k <= 30; ++k) {
    rig.input.apply(*rig.scene);
    rig.scene->step();
    EXPECT_NEAR(param(*rig.scene, "tone.fm_index"), 10 * (1 - std::exp(-k / 6.0)), 1e-12) << k;
  }
  // A new value sets off from where the smoother is.
  const double from = param(*rig.scene, "tone.fm_index");
  rig.play({{0xB0, 7, 0}});
  EXPECT_NEAR(param(*rig.scene, "tone.fm_index"), from * std::exp(-1.0 / 6), 1e-12);
  // And it comes to rest on the value.
  for (int k = 0; k < 600; ++k) rig.input.apply(*rig.scene);
  EXPECT_EQ(param(*rig.scene, "tone.fm_index"), 0);
}

TEST(MidiJack, WhatIsIgnoredIsCounted) {
  Rig rig(R"P(
[[midi]]
from = "aftertouch"
to = "tone.spread"

[[midi]]
from = "poly 60"
to = "tone.directivity"

[[midi]]
from = "program"
to = "tone.fm_ratio"
out = [0, 127]
)P");
  rig.controller->send({0xF0, 0x7E, 0x7F, 0x06, 0x01, 0xF7});  // an identity request
  rig.controller->send({0xF8});
  rig.controller->send({0xF8});
  rig.controller->send({0xFA});
  rig.play({{0xD0, 127}, {0xA0, 60, 64}, {0xA0, 61, 64}, {0xC0, 42}});
  EXPECT_EQ(param(*rig.scene, "tone.spread"), 1);
  EXPECT_NEAR(param(*rig.scene, "tone.directivity"), 64.0 / 127, 1e-12);
  EXPECT_EQ(param(*rig.scene, "tone.fm_ratio"), 42);
  const midi::Counts c = rig.input.counts();
  EXPECT_EQ(c.received, 4u);
  EXPECT_EQ(c.applied, 3u);
  EXPECT_EQ(c.unbound, 1u);  // poly aftertouch of note 61
  EXPECT_EQ(c.sysex, 1u);
  EXPECT_EQ(c.realtime, 3u);
  EXPECT_EQ(c.dropped, 0u);
}

TEST(MidiJack, AFullQueueDropsAndCounts) {
  midi::MidiInput input({.api = midi::Api::jack, .client = "versor", .queue = 16});
  ASSERT_TRUE(input.open_virtual("small"));
  auto s = build(base + "[[midi]]\nfrom = \"cc 7\"\nto = \"tone.fm_index\"\nout = [0, 127]\n");
  input.bind(*s);
  Controller c("versor:small");
  for (int k = 0; k < 100; ++k) c.send({0xB0, 7, static_cast<unsigned char>(k)});
  ASSERT_TRUE(wait_for(input, 100));
  input.apply(*s);
  const midi::Counts n = input.counts();
  EXPECT_EQ(n.dropped, 84u);  // the ring holds 16
  EXPECT_EQ(n.applied, 16u);
  EXPECT_NEAR(param(*s, "tone.fm_index"), 15, 1e-12);  // the sixteenth value: the ring kept the first 16
}

TEST(MidiJack, TheDrainAllocatesNothing) {
  Rig rig(R"P(
[[midi]]
from = "notes"
to = "tone.frequency"
gain = "tone.gain_db"
smooth = 0.05

[[midi]]
from = "cc14 3"
to = "tone.fm_ratio"
smooth = 0.02
)P");
  rig.input.apply(*rig.scene);  // a first frame outside the trap
  for (int round = 0; round < 3; ++round) {
    for (int k = 0; k < 20; ++k) {
      rig.controller->send({0x90, static_cast<unsigned char>(40 + k), 100});
      rig.controller->send({0xB0, 3, static_cast<unsigned char>(k)});
      rig.controller->send({0xB0, 35, static_cast<unsigned char>(k)});
      rig.controller->send({0x80, static_cast<unsigned char>(40 + k), 0});
    }
    rig.sent += 80;
    ASSERT_TRUE(wait_for(rig.input, rig.sent));
    {
      audio::rt::AudioCallbackScope trap;  // from here, an allocation aborts
      for (int f = 0; f < 10; ++f) rig.input.apply(*rig.scene);
    }
  }
  EXPECT_EQ(rig.input.counts().applied, 240u);
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MidiJack, LearnBindsWritesAndReloads) {
  const fs::path folder = fs::temp_directory_path() / ("versor_midi_learn_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const fs::path file = folder / "piece.toml";
  const std::string original = base + "\n[[midi]]\nfrom = \"cc 7\"\nto = \"tone.fm_index\"  # no newline at the end";
  std::ofstream(file, std::ios::binary) << original;

  midi::MidiInput input({.api = midi::Api::jack, .client = "versor"});
  ASSERT_TRUE(input.open_virtual("control"));
  auto loaded = scene::load_scene(file);
  ASSERT_TRUE(loaded) << (loaded.errors.empty() ? "" : loaded.errors[0]);
  std::unique_ptr<scene::Scene> s = std::move(loaded.scene);
  input.bind(*s);
  Controller c("versor:control");

  std::string error;
  EXPECT_FALSE(input.learn("tone.frequncy", *s, &error));
  EXPECT_EQ(error, "unknown parameter 'tone.frequncy' (did you mean 'tone.frequency'?)");
  ASSERT_TRUE(input.learn("tone.frequency", *s));
  EXPECT_TRUE(input.learning());
  c.send({0x82, 21, 127});  // a note off is not learnt: it is no gesture
  c.send({0xB2, 21, 127});  // CC 21 on channel 3: learnt, and applied at once
  ASSERT_TRUE(wait_for(input, 2));
  input.apply(*s);
  EXPECT_FALSE(input.learning());
  EXPECT_EQ(param(*s, "tone.frequency"), 20000);  // the parameter's range, [1, 20000]
  const auto learned = input.take_learned();
  ASSERT_EQ(learned.size(), 1u);
  EXPECT_EQ(learned[0].error, "");
  EXPECT_EQ(learned[0].file, file.string());
  EXPECT_EQ(learned[0].toml,
            "[[midi]]  # learned\nfrom = \"cc 21\"\nchannel = 3\nto = \"tone.frequency\"\ncurve = \"exponential\"\n");
  // The file: the rest byte for byte, then the table.
  const std::string now = read(file);
  ASSERT_EQ(now.substr(0, original.size()), original);
  EXPECT_EQ(now.substr(original.size()), "\n\n" + learned[0].toml);

  // Live at once: the next CC 21 drives it, exponentially over [1, 20000].
  c.send({0xB2, 21, 64});
  ASSERT_TRUE(wait_for(input, 3));
  input.apply(*s);
  EXPECT_NEAR(param(*s, "tone.frequency"), std::pow(20000.0, 64.0 / 127), 1e-9);

  // The hot reload that follows: the file's binding, the same as the live one.
  auto again = scene::load_scene(file);
  ASSERT_TRUE(again) << (again.errors.empty() ? "" : again.errors[0]);
  const auto& specs = again.scene->patch().midi;
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[1].source, scene::MidiSource::cc);
  EXPECT_EQ(specs[1].number, 21);
  EXPECT_EQ(specs[1].channel, 3);
  EXPECT_EQ(specs[1].to, "tone.frequency");
  EXPECT_EQ(specs[1].curve, scene::Curve::exponential);
  EXPECT_EQ(specs[1].out[0].value, 1);
  EXPECT_EQ(specs[1].out[1].value, 20000);
  const midi::Binding live = input.binding(input.binding_count() - 1);
  EXPECT_EQ(live.spec.source, specs[1].source);
  EXPECT_EQ(live.spec.number, specs[1].number);
  EXPECT_EQ(live.spec.channel, specs[1].channel);
  EXPECT_EQ(live.transfer.out, (std::array<double, 2>{specs[1].out[0].value, specs[1].out[1].value}));
  s = std::move(again.scene);
  input.bind(*s);
  EXPECT_EQ(input.binding_count(), 2);
  c.send({0xB2, 21, 0});
  ASSERT_TRUE(wait_for(input, 4));
  input.apply(*s);
  EXPECT_EQ(param(*s, "tone.frequency"), 1);

  // A 14-bit pair is learnt as cc14: MSB CC 5 then LSB CC 37 in one frame.
  ASSERT_TRUE(input.learn("tone.spread", *s));
  c.send({0xB0, 5, 0x40});
  c.send({0xB0, 37, 0});
  ASSERT_TRUE(wait_for(input, 6));
  input.apply(*s);
  const auto pair = input.take_learned();
  ASSERT_EQ(pair.size(), 1u);
  EXPECT_NE(pair[0].toml.find("from = \"cc14 5\"\nchannel = 1\nto = \"tone.spread\"\n"), std::string::npos)
      << pair[0].toml;
  EXPECT_NEAR(param(*s, "tone.spread"), 8192.0 / 16383, 1e-12);
  EXPECT_TRUE(scene::load_scene(file));
  EXPECT_EQ(input.counts().learned, 2u);
  fs::remove_all(folder);
}

TEST(MidiJack, RunningStatusAsRtMidiDeliversIt) {
  Rig rig(R"P(
[[midi]]
from = "cc 7"
to = "tone.fm_index"
out = [0, 127]
)P");
  // JACK passes the bytes of an event as they were written: a message of data bytes alone repeats the
  // status of the one before it.
  rig.play({{0xB0, 7, 10}, {7, 20}});
  EXPECT_NEAR(param(*rig.scene, "tone.fm_index"), 20, 1e-12);
  EXPECT_EQ(rig.input.counts().received, 2u);
}

TEST(MidiJack, HotReloadRebuildsTheBindings) {
  using namespace std::chrono_literals;
  const fs::path folder = fs::temp_directory_path() / ("versor_midi_reload_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const fs::path file = folder / "piece.toml";
  const auto patch = [&](const std::string& to, const std::string& out) {
    return base + "\n[[midi]]\nfrom = \"cc 7\"\nto = \"" + to + "\"\nout = " + out + "\nsmooth = 0.1\n";
  };
  // Whole files only (written aside, then renamed over): the watcher never sees one half written.
  const auto write = [&](const std::string& text) {
    std::ofstream(folder / "next", std::ios::binary) << text;
    fs::rename(folder / "next", file);
  };
  write(patch("tone.fm_index", "[0, 10]"));
  scene::PatchSource source(file, 10ms);
  auto first = source.load();
  ASSERT_TRUE(first) << (first.errors.empty() ? "" : first.errors[0]);
  std::unique_ptr<scene::Scene> s = std::move(first.scene);
  midi::MidiInput input({.api = midi::Api::jack});
  ASSERT_TRUE(input.open_virtual("control"));
  input.bind(*s);
  Controller c("versor:control");
  c.send({0xB0, 7, 127});
  ASSERT_TRUE(wait_for(input, 1));
  input.apply(*s);
  const double a = 1 - std::exp(-1.0 / 6);  // one frame's step at 60 fps, τ = 0.1 s
  const double s1 = 10 * a;
  EXPECT_NEAR(param(*s, "tone.fm_index"), s1, 1e-12);

  // An edit elsewhere in the binding: rebuilt from the new patch, its smoothing goes on where it was.
  const auto next_scene = [&]() -> std::unique_ptr<scene::Scene> {
    for (int i = 0; i < 500; ++i) {
      if (auto n = source.take()) return n;
      std::this_thread::sleep_for(10ms);
    }
    return nullptr;
  };
  write(patch("tone.fm_index", "[0, 20]") + "\n# an edit\n");
  std::unique_ptr<scene::Scene> next = next_scene();
  ASSERT_NE(next, nullptr);
  next->adopt(*s);  // what swap_in does, without the sound
  s = std::move(next);
  input.bind(*s);
  ASSERT_EQ(input.binding_count(), 1);
  EXPECT_EQ(input.binding(0).transfer.out[1], 20);
  EXPECT_NEAR(param(*s, "tone.fm_index"), s1, 1e-12);  // a value set live survives
  input.apply(*s);
  const double s2 = s1 + a * (10 - s1);  // still towards the value the message gave
  EXPECT_NEAR(param(*s, "tone.fm_index"), s2, 1e-12);
  c.send({0xB0, 7, 127});
  ASSERT_TRUE(wait_for(input, 2));
  input.apply(*s);
  EXPECT_NEAR(param(*s, "tone.fm_index"), s2 + a * (20 - s2), 1e-12);

  // A bad binding is a patch error with its place; the old scene and its bindings go on.
  const std::string bad = patch("tone.fm_indx", "[0, 20]");
  write(bad);
  const int line = 1 + static_cast<int>(std::count(bad.begin(), bad.begin() + bad.find("to = \"tone.fm_indx"), '\n'));
  std::vector<std::string> errors;
  for (int i = 0; i < 500 && errors.empty(); ++i) {
    errors = source.take_errors();
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file.string() + ":" + std::to_string(line) +
                           ":6: error: MIDI binding 'to': unknown parameter 'tone.fm_indx' (did you mean "
                           "'tone.fm_index'?)");
  EXPECT_EQ(source.take(), nullptr);
  c.send({0xB0, 7, 0});
  ASSERT_TRUE(wait_for(input, 3));
  for (int k = 0; k < 600; ++k) input.apply(*s);
  EXPECT_EQ(param(*s, "tone.fm_index"), 0);
  fs::remove_all(folder);
}

// The example patch, played: A4 at full velocity, the fader at the top, the bend wheel centred.
TEST(MidiJack, TheExamplePatchPlays) {
  auto loaded = scene::load_scene(fs::path(VERSOR_SOURCE_DIR) / "patches/midi_keys.toml");
  ASSERT_TRUE(loaded) << (loaded.errors.empty() ? "" : loaded.errors[0]);
  scene::Scene& s = *loaded.scene;
  midi::MidiInput input({.api = midi::Api::jack});
  ASSERT_TRUE(input.open_virtual("control"));
  input.bind(s);
  EXPECT_EQ(input.binding_count(), 4);
  Controller c("versor:control");
  c.send({0x90, 69, 127});
  c.send({0xB0, 7, 127});
  c.send({0xE0, 0x00, 0x40});
  ASSERT_TRUE(wait_for(input, 3));
  for (int k = 0; k < 600; ++k) {  // ten seconds: every smoother at rest
    input.apply(s);
    s.step();
  }
  EXPECT_EQ(param(s, "keys.frequency"), 440);
  EXPECT_EQ(param(s, "keys.gain_db"), -6);
  EXPECT_EQ(param(s, "orbit.twist.speed"), 6);
  EXPECT_EQ(param(s, "orbit.twist.pitch"), 0);
  c.send({0x80, 69, 0});
  ASSERT_TRUE(wait_for(input, 4));
  for (int k = 0; k < 600; ++k) input.apply(s);
  EXPECT_EQ(param(s, "keys.gain_db"), -120);
}

TEST(MidiJack, ListsAndOpensPortsByName) {
  RtMidiOut source(RtMidi::UNIX_JACK, "nanoKONTROL2");
  source.openVirtualPort("nanoKONTROL2 MIDI 1");
  std::string error;
  const auto ports = midi::list_ports(midi::Api::jack, &error);
  bool listed = false;
  for (const auto& p : ports) listed = listed || p.name == "nanoKONTROL2:nanoKONTROL2 MIDI 1";
  EXPECT_TRUE(listed) << error;
  midi::MidiInput input({.api = midi::Api::jack});
  const auto opened = input.open("nanokontrol");  // any case, part of the name
  ASSERT_TRUE(opened) << opened.error;
  EXPECT_EQ(opened.name, "nanoKONTROL2:nanoKONTROL2 MIDI 1");
  const auto missing = input.open("no such device");
  EXPECT_FALSE(missing);
  EXPECT_NE(missing.error.find("no MIDI port named 'no such device': the ports are "), std::string::npos)
      << missing.error;
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  Bytes m{0xB0, 7, 99};
  source.sendMessage(&m);
  EXPECT_TRUE(wait_for(input, 1));
  close_then_wait(source);
}

}  // namespace
