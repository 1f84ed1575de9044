// A patch heard offline: a voice carried from left to right is louder left, then right; an approaching
// voice is heard at f c/(c − v) and a receding one at f c/(c + v) (the moving-source Doppler formula),
// measured by counting zero crossings; the render is the patch's length.
#include <gtest/gtest.h>
#include <unistd.h>  // getpid: a file of its own per test process

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <versor/audio/sound_file.hpp>
#include <versor/scene/offline.hpp>

#include "support.hpp"

namespace {

namespace fs = std::filesystem;
namespace vs = versor::scene;
using versor::scene::test::patch_of;

struct Rendered {
  versor::audio::SoundFile sound;
  [[nodiscard]] double rms(int channel, double from, double to) const {
    const auto a = static_cast<std::int64_t>(from * sound.sample_rate),
               b = static_cast<std::int64_t>(to * sound.sample_rate);
    double sum = 0;
    for (std::int64_t i = a; i < b; ++i) {
      const double x = sound.samples[static_cast<std::size_t>(i * sound.channels + channel)];
      sum += x * x;
    }
    return std::sqrt(sum / static_cast<double>(b - a));
  }
  // The frequency over [from, to): rising zero crossings, each placed by linear interpolation.
  [[nodiscard]] double frequency(int channel, double from, double to) const {
    const auto a = static_cast<std::int64_t>(from * sound.sample_rate),
               b = static_cast<std::int64_t>(to * sound.sample_rate);
    double first = -1, last = -1;
    int crossings = 0;
    for (std::int64_t i = a + 1; i < b; ++i) {
      const double x0 = sound.samples[static_cast<std::size_t>((i - 1) * sound.channels + channel)];
      const double x1 = sound.samples[static_cast<std::size_t>(i * sound.channels + channel)];
      if (x0 < 0 && x1 >= 0) {
        const double t = static_cast<double>(i - 1) + x0 / (x0 - x1);
        if (first < 0) first = t;
        last = t;
        ++crossings;
      }
    }
    return (crossings - 1) * sound.sample_rate / (last - first);
  }
};

Rendered render(const std::string& text, double seconds, const std::string& name) {
  const fs::path file =
      fs::temp_directory_path() / ("versor_offline_" + name + "_" + std::to_string(::getpid()) + ".wav");
  vs::AudioRender options;
  options.seconds = seconds;
  options.file = file;
  const auto result = vs::render_audio(patch_of(text), options);
  EXPECT_EQ(result.frames, static_cast<std::int64_t>(seconds * 48000));
  Rendered r{versor::audio::read_sound_file(file.string())};
  fs::remove(file);
  return r;
}

TEST(Offline, AVoiceMovingLeftToRightIsLouderLeftThenRight) {
  const auto r = render(R"P(
[[entity]]
name = "car"
position = [-6, 0, -2]
move = [3, 0, 0]

[[voice]]
name = "engine"
entity = "car"
frequency = 220
)P",
                        4, "pan");
  EXPECT_GT(r.rms(0, 0.2, 1.0), 3 * r.rms(1, 0.2, 1.0)) << "left at first";
  EXPECT_GT(r.rms(1, 3.0, 3.8), 3 * r.rms(0, 3.0, 3.8)) << "right at the end";
  // in front of the listener halfway (t = 2 s, x = 0): the two sides alike
  EXPECT_NEAR(r.rms(0, 1.95, 2.05) / r.rms(1, 1.95, 2.05), 1, 0.1);
}

TEST(Offline, AnApproachingVoiceRisesByTheDopplerRatio) {
  // 343 m/s sound, a source at 20 m/s: heard f c/(c − v) coming, f c/(c + v) going
  const auto r = render(R"P(
[output]
distance_law = "none"

[[entity]]
name = "train"
position = [0.1, 0, -60]
move = [0, 0, 20]

[[voice]]
name = "horn"
entity = "train"
frequency = 440
)P",
                        5, "doppler");
  const double c = 343, v = 20;
  // until the train passes (t = 3 s) it approaches, then recedes; the first 0.3 s carry the delay's start
  EXPECT_NEAR(r.frequency(0, 0.5, 2.5), 440 * c / (c - v), 0.05);
  EXPECT_NEAR(r.frequency(0, 3.6, 4.9), 440 * c / (c + v), 0.05);
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every example patch, rendered twice with a change of the wall-clock second between: the same bytes.
TEST(Offline, TwoRendersOfAPatchAreByteIdentical) {
  std::vector<fs::path> patches;
  for (const auto& entry : fs::directory_iterator(fs::path(VERSOR_SOURCE_DIR) / "patches"))
    if (entry.path().extension() == ".toml") patches.push_back(entry.path());
  ASSERT_GE(patches.size(), 5u);
  const auto render_all = [&] {
    std::vector<std::string> out;
    for (const fs::path& patch : patches) {
      const vs::LoadedPatch p = vs::load_patch(patch);
      EXPECT_TRUE(p) << patch;
      const fs::path file = fs::temp_directory_path() /
                            ("versor_twice_" + patch.stem().string() + "_" + std::to_string(::getpid()) + ".wav");
      vs::AudioRender r;
      r.seconds = 2;
      r.file = file;
      (void)vs::render_audio(*p.patch, r);
      out.push_back(bytes(file));
      fs::remove(file);
    }
    return out;
  };
  const auto second = [] {
    return std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch());
  };
  const auto first = render_all();
  for (const auto s0 = second(); second() == s0;) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto again = render_all();
  for (std::size_t i = 0; i < patches.size(); ++i)
    EXPECT_TRUE(first[i] == again[i]) << patches[i] << ": the two renders differ";
}

}  // namespace
