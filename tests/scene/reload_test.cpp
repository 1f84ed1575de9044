// Hot reload: a patch changed on disk (or a reload asked for) is built off the caller's thread and
// swapped in at a frame boundary; entities that keep their names keep their state; a broken patch leaves
// the old one; the sound across a swap has no step larger than the signals' own slope allows.
#include <gtest/gtest.h>
#include <unistd.h>  // getpid: a file of its own per test process

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <thread>
#include <versor/audio/offline.hpp>
#include <versor/scene/reload.hpp>

namespace {

namespace fs = std::filesystem;
namespace vs = versor::scene;
using namespace std::chrono_literals;

struct Folder {
  fs::path path;
  explicit Folder(const std::string& name)
      : path(fs::temp_directory_path() / ("versor_reload_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
  fs::path write(const std::string& file, const std::string& text) const {
    std::ofstream(path / file) << text;
    return path / file;
  }
};

// Waits (at most 5 s) for the source to hand over a scene.
std::unique_ptr<vs::Scene> wait_for(vs::PatchSource& source) {
  for (int i = 0; i < 250; ++i) {
    if (auto s = source.take()) return s;
    std::this_thread::sleep_for(20ms);
  }
  return nullptr;
}

double feature(const vs::Scene& s, const std::string& name) { return s.feature(*s.find_feature(name)); }

const std::string orbit = R"P(
[[entity]]
name = "ball"
position = [2, 0, 0]
twist = { axis = [0, 1, 0], speed = 0.5 }

[[voice]]
name = "tone"
entity = "ball"
frequency = 330
)P";

const std::string orbit_changed = R"P(
[[entity]]
name = "ball"
position = [2, 0, 0]
twist = { axis = [0, 1, 0], speed = 1.5 }

[[entity]]
name = "moon"
position = [0, 1, -2]

[[voice]]
name = "tone"
entity = "ball"
frequency = 440
)P";

TEST(Reload, EntitiesThatKeepTheirNamesKeepTheirState) {
  Folder dir("state");
  const fs::path file = dir.write("piece.toml", orbit);
  vs::PatchSource source(file);
  vs::SceneLoad first = source.load();
  ASSERT_TRUE(first) << (first.errors.empty() ? "" : first.errors[0]);
  std::unique_ptr<vs::Scene> scene = std::move(first.scene);
  auto engine = vs::make_engine(scene->patch());
  vs::SceneSound sound(*engine);
  sound.start(*scene, 0);
  for (int i = 0; i < 90; ++i) scene->step();
  const double x = feature(*scene, "ball.x"), z = feature(*scene, "ball.z");
  dir.write("piece.toml", orbit_changed);
  source.request();
  auto next = wait_for(source);
  ASSERT_NE(next, nullptr);
  vs::swap_in(scene, std::move(next), sound, 90 * 800);
  // the ball is where it was, and turns at its new speed from there; the new entity at its rest place
  EXPECT_NEAR(feature(*scene, "ball.x"), x, 1e-12);
  EXPECT_NEAR(feature(*scene, "ball.z"), z, 1e-12);
  EXPECT_NEAR(feature(*scene, "moon.y"), 1, 1e-12);
  EXPECT_EQ(scene->frame(), 90);
  const double before = std::atan2(-z, x);
  scene->step();
  const double after = std::atan2(-feature(*scene, "ball.z"), feature(*scene, "ball.x"));
  EXPECT_NEAR(after - before, 1.5 / 60, 1e-12);
  // the speed edited in the patch is the patch's new one
  EXPECT_NEAR(scene->params().get(*scene->params().find("ball.twist.speed")), 1.5, 1e-12);
}

TEST(Reload, ABrokenPatchLeavesTheOldOne) {
  Folder dir("broken");
  const fs::path file = dir.write("piece.toml", orbit);
  vs::PatchSource source(file);
  ASSERT_TRUE(source.load());
  dir.write("piece.toml", "[[entity]]\nname = \"ball\"\nfrequncy = 3\n");
  const auto tried = source.attempts();
  source.request();
  for (int i = 0; i < 250 && source.attempts() == tried; ++i) std::this_thread::sleep_for(20ms);
  ASSERT_GT(source.attempts(), tried);
  EXPECT_EQ(source.take(), nullptr);
  const auto errors = source.take_errors();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("piece.toml:3:1: error: unknown key 'frequncy'"), std::string::npos) << errors[0];
  EXPECT_TRUE(source.take_errors().empty()) << "reported once";
}

TEST(Reload, AChangedFileIsPickedUp) {
  Folder dir("watch");
  dir.write("part.toml", "[[entity]]\nname = \"a\"\n");
  const fs::path file = dir.write("piece.toml", "include = [\"part.toml\"]\n");
  vs::PatchSource source(file, 20ms);
  ASSERT_TRUE(source.load());
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(source.take(), nullptr) << "nothing changed: nothing reloaded";
  dir.write("part.toml", "[[entity]]\nname = \"a\"\n[[entity]]\nname = \"b\"\n");  // an included file
  auto next = wait_for(source);
  ASSERT_NE(next, nullptr);
  EXPECT_TRUE(next->find_entity("b").has_value());
}

// The adjust given to a PatchSource (a command line's override) is applied to the first load and to a
// reload alike, whatever the file says: the patch asks for stereo, then binaural; both loads are hoa2.
TEST(Reload, TheAdjustIsAppliedToEveryLoad) {
  Folder dir("adjust");
  const fs::path file = dir.write("piece.toml", "[[entity]]\nname = \"a\"\n");
  vs::PatchSource source(file, 20ms, [](vs::Patch& p) {
    p.output.spatialiser = vs::SpatialiserName::ambisonics;
    p.output.order = 2;
  });
  auto first = source.load();
  ASSERT_TRUE(first);
  EXPECT_EQ(first.scene->patch().output.spatialiser, vs::SpatialiserName::ambisonics);
  dir.write("piece.toml", "[output]\nspatialiser = \"binaural\"\norder = 1\n[[entity]]\nname = \"b\"\n");
  auto next = wait_for(source);
  ASSERT_NE(next, nullptr);
  ASSERT_TRUE(next->find_entity("b").has_value()) << "the edited file is the one loaded";
  EXPECT_EQ(next->patch().output.spatialiser, vs::SpatialiserName::ambisonics);
  EXPECT_EQ(next->patch().output.order, 2);
  EXPECT_EQ(vs::load_scene(file).scene->patch().output.spatialiser, vs::SpatialiserName::binaural)
      << "without the adjust, the file's own";
}

// A render across a swap in which one voice keeps its name and sound (it glides to 440 Hz), one is
// replaced by another of a different waveform (crossfaded), and one is removed (released): the largest
// sample-to-sample step near the swap stays within what the voices' own slopes give elsewhere.
TEST(Reload, TheSoundHasNoClickAcrossASwap) {
  const std::string a = R"P(
[[entity]]
name = "left"
position = [-1, 0, -1]
[[entity]]
name = "right"
position = [1, 0, -1]
[[voice]]
name = "keep"
entity = "left"
frequency = 330
gain_db = -12
[[voice]]
name = "change"
entity = "right"
frequency = 220
gain_db = -12
[[voice]]
name = "gone"
entity = "right"
frequency = 550
gain_db = -18
)P";
  const std::string b = R"P(
[[entity]]
name = "left"
position = [-1, 0, -1]
[[entity]]
name = "right"
position = [1, 0, -1]
[[voice]]
name = "keep"
entity = "left"
frequency = 440
gain_db = -12
glide = 0.05
[[voice]]
name = "change"
entity = "right"
waveform = "triangle"
frequency = 220
gain_db = -12
)P";
  Folder dir("sound");
  auto first = vs::load_scene(dir.write("a.toml", a));
  auto second = vs::load_scene(dir.write("b.toml", b));
  ASSERT_TRUE(first && second);
  std::unique_ptr<vs::Scene> scene = std::move(first.scene);
  auto engine = vs::make_engine(scene->patch());
  vs::SceneSound sound(*engine);
  versor::audio::OfflineRenderer renderer(*engine, scene->fps());
  sound.start(*scene, 0);
  std::vector<float> left, right;
  std::int64_t start = 0;
  const std::int64_t swap_frame = 60;
  renderer.render(
      96000,
      [&](std::int64_t frame, std::int64_t end) {
        if (frame == swap_frame) vs::swap_in(scene, std::move(second.scene), sound, start);
        scene->step();
        sound.publish(*scene, end);
        start = end;
      },
      [&](const float* const* out, int n) {
        left.insert(left.end(), out[0], out[0] + n);
        right.insert(right.end(), out[1], out[1] + n);
      });
  const std::size_t at = 60 * 800;  // the swap's sample: frame 60 of 1/60 s at 48 kHz
  const auto largest_step = [](const std::vector<float>& x, std::size_t from, std::size_t to) {
    float m = 0;
    for (std::size_t i = from + 1; i < to; ++i) m = std::max(m, std::abs(x[i] - x[i - 1]));
    return m;
  };
  for (const auto* channel : {&left, &right}) {
    // steady before, and after the crossfade is over: the sines' own slope 2π f A / fs
    const float steady = std::max(largest_step(*channel, 12000, at - 4800), largest_step(*channel, at + 9600, 96000));
    const float around = largest_step(*channel, at - 480, at + 4800);
    EXPECT_GT(steady, 0.005f);
    EXPECT_LE(around, 1.25f * steady) << "a step of " << around << " near the swap against " << steady << " elsewhere";
  }
}

// A voice on the far left replaced by one on the far right: each channel hears one of them, and across
// the swap the two amplitudes follow the equal-power law — cos² + sin² = 1 at every moment — and the new
// one rises as sin(π/2 u) with u running through the 50 ms crossfade.
TEST(Reload, TheCrossfadeIsEqualPower) {
  const auto piece = [](const char* voice, const char* entity) {
    return std::string(R"P(
[output]
distance_law = "none"
[[entity]]
name = "left"
position = [-2, 0, 0]
[[entity]]
name = "right"
position = [2, 0, 0]
[[voice]]
name = ")P") +
           voice + R"P("
entity = ")P" +
           entity + R"P("
frequency = 500
gain_db = -6
)P";
  };
  Folder dir("fade");
  auto first = vs::load_scene(dir.write("a.toml", piece("old", "left")));
  auto second = vs::load_scene(dir.write("b.toml", piece("new", "right")));
  ASSERT_TRUE(first && second);
  std::unique_ptr<vs::Scene> scene = std::move(first.scene);
  auto engine = vs::make_engine(scene->patch());
  vs::SceneSound sound(*engine);
  versor::audio::OfflineRenderer renderer(*engine, scene->fps());
  sound.start(*scene, 0);
  std::vector<float> left, right;
  std::int64_t start = 0;
  renderer.render(
      96000,
      [&](std::int64_t frame, std::int64_t end) {
        if (frame == 60) vs::swap_in(scene, std::move(second.scene), sound, start);
        scene->step();
        sound.publish(*scene, end);
        start = end;
      },
      [&](const float* const* out, int n) {
        left.insert(left.end(), out[0], out[0] + n);
        right.insert(right.end(), out[1], out[1] + n);
      });
  // the amplitude of the 500 Hz tone over one period (96 samples) centred on n: a least-squares fit
  const auto amplitude = [](const std::vector<float>& x, std::size_t n) {
    double ss = 0, sc = 0;
    for (std::size_t i = n - 48; i < n + 48; ++i) {
      const double w = 2 * std::numbers::pi * 500.0 * static_cast<double>(i) / 48000.0;
      ss += x[i] * std::sin(w), sc += x[i] * std::cos(w);
    }
    return 2 * std::hypot(ss, sc) / 96;
  };
  const double full_left = amplitude(left, 30000), full_right = amplitude(right, 80000);
  ASSERT_GT(full_left, 0.1);
  EXPECT_NEAR(full_right, full_left, 0.01 * full_left);
  EXPECT_LT(amplitude(right, 30000), 1e-6 * full_left);  // each side hears one voice
  EXPECT_LT(amplitude(left, 80000), 1e-6 * full_left);
  std::size_t rise10 = 0, rise90 = 0;
  for (std::size_t n = 46000; n < 56000; n += 24) {
    const double a = amplitude(left, n) / full_left, b = amplitude(right, n) / full_right;
    EXPECT_NEAR(a * a + b * b, 1, 0.02) << "at sample " << n;
    if (!rise10 && b >= 0.1) rise10 = n;
    if (!rise90 && b >= 0.9) rise90 = n;
  }
  ASSERT_GT(rise90, rise10);
  // u = (2/π) asin(b) runs linearly through the fade: its slope is 1/(50 ms), fitted where 0.2 < b < 0.95
  double sn = 0, su = 0, snn = 0, snu = 0, count = 0;
  for (std::size_t n = rise10; n < rise90 + 600; n += 8) {
    const double b = amplitude(right, n) / full_right;
    if (b < 0.2 || b > 0.95) continue;
    const double u = 2 / std::numbers::pi * std::asin(b), x = static_cast<double>(n);
    sn += x, su += u, snn += x * x, snu += x * u, count += 1;
  }
  const double slope = (count * snu - sn * su) / (count * snn - sn * sn);
  EXPECT_NEAR(1 / slope, 0.05 * 48000, 0.03 * 0.05 * 48000) << "the crossfade lasts 50 ms";
}

}  // namespace
