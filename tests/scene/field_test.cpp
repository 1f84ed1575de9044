// Sound fields in the Scene (kind = "field"): the field's rotation follows its entity in the listener's frame,
// its gain and rapidity are parameters a mapping drives, and offline a field turned a quarter turn about the
// vertical — and a voice it moves with moves_voices — is heard on the left (AmbiX out: Y = W, X = 0). The same
// patch gives the same bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <versor/audio/sound_file.hpp>
#include <versor/scene/offline.hpp>
#include <versor/scene/sound.hpp>

#include "support.hpp"

namespace {

namespace fs = std::filesystem;
namespace vs = versor::scene;
using versor::scene::test::param;
using versor::scene::test::patch_of;
using versor::scene::test::scene_of;

// A first-order plane wave of noise from the front, 2400 frames, looping (tests/scene/good_patches/sounds).
const std::string field_patch = R"(
[output]
spatialiser = "ambisonics"
order = 1
distance_law = "none"
doppler = false
block_size = 128

[[entity]]
name = "bed"
kind = "field"
file = "good_patches/sounds/field_ambix.wav"
axis = [0, 1, 0]
angle = "pi / 2"
spin = { axis = [0, 1, 0], speed = 0 }
gain_db = -6
)";

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(SceneField, RotationFollowsTheEntityAndParametersAreMappable) {
  auto scene = scene_of(field_patch + R"(
[[mapping]]
from = "t"
to = "bed.rapidity"
in = [0, 1]
out = [0, 2]
[[mapping]]
from = "t"
to = "bed.spin.speed"
in = [0, 1]
out = [1, 1]
)");
  ASSERT_TRUE(scene);
  ASSERT_EQ(scene->fields().size(), 1u);
  EXPECT_EQ(scene->fields()[0].name, "bed");
  EXPECT_DOUBLE_EQ(param(*scene, "bed.gain_db"), -6);
  for (int k = 0; k < 30; ++k) scene->step();
  const vs::FieldState& f = scene->fields()[0];
  // rapidity t·2 at t = 0.5 s (the mapping of this frame)
  EXPECT_NEAR(f.rapidity, 2 * scene->time(), 1e-9);
  // the entity's rotation: π/2 at rest, then spinning at the mapped 1 rad/s for 0.5 s — about the vertical,
  // in the listener's (unturned) frame
  const double angle = 2 * std::atan2(std::hypot(f.rotation[1], f.rotation[2], f.rotation[3]), f.rotation[0]);
  EXPECT_NEAR(angle, std::numbers::pi / 2 + scene->time(), 1e-6);
  EXPECT_NEAR(f.rotation[1], 0, 1e-12);  // e12
  EXPECT_NEAR(f.rotation[3], 0, 1e-12);  // e23
  EXPECT_NEAR(f.gain_db, -6, 1e-6);
}

TEST(SceneField, ATurnedFieldAndTheVoiceItMovesAreHeardOnTheLeft) {
  const auto render = [](const std::string& text, const std::string& name) {
    const fs::path out = fs::temp_directory_path() / ("versor_scene_field_" + name + ".wav");
    vs::AudioRender r;
    r.seconds = 0.5, r.file = out;
    const auto done = vs::render_audio(patch_of(text), r);
    EXPECT_EQ(done.frames, 24000);
    return out;
  };
  // the field alone, turned a quarter turn: W = Y, X = Z = 0 (the file's front became the left)
  const auto check_left = [](const fs::path& file, double at_least) {
    const auto sound = versor::audio::read_sound_file(file.string());
    EXPECT_EQ(sound.channels, 4);
    double w = 0, dy = 0, x = 0, z = 0;
    for (std::int64_t i = 2400; i < sound.frames(); ++i) {
      const float* s = &sound.samples[static_cast<std::size_t>(i * 4)];
      w += std::fabs(s[0]), dy += std::fabs(s[1] - s[0]), z += std::fabs(s[2]), x += std::fabs(s[3]);
    }
    EXPECT_GT(w / static_cast<double>(sound.frames()), at_least);
    EXPECT_LT(dy / w, 1e-4);
    EXPECT_LT(x / w, 1e-4);
    EXPECT_LT(z / w, 1e-4);
  };
  const auto a = render(field_patch, "alone");
  check_left(a, 1e-3);
  EXPECT_EQ(read_bytes(a), read_bytes(render(field_patch, "again")));  // same patch, same bytes
  // with a voice in front that the field moves: the voice is heard on the left too
  check_left(render(field_patch + R"(
moves_voices = true
[[entity]]
name = "ahead"
position = [0, 0, -2]
[[voice]]
name = "tone"
entity = "ahead"
frequency = 300
gain_db = -6
)",
                    "voice"),
             1e-3);
}

TEST(SceneField, BadFieldsAreClearErrors) {
  const auto errors = [](const std::string& text) {
    auto loaded = vs::parse_patch(text, "f.toml", VERSOR_SCENE_TEST_DIR);
    std::string all;
    for (const auto& d : loaded.errors) all += d.to_string() + "\n";
    return all;
  };
  EXPECT_NE(errors("[[entity]]\nname = 'f'\nkind = 'field'\n").find("f.toml:1:1: error: [[entity]] has no 'file'"),
            std::string::npos)
      << errors("[[entity]]\nname = 'f'\nkind = 'field'\n");
  EXPECT_NE(errors("[[entity]]\nname = 'f'\nkind = 'field'\nfile = 'nowhere.wav'\n")
                .find("f.toml:4:8: error: sound field file 'nowhere.wav' not found"),
            std::string::npos)
      << errors("[[entity]]\nname = 'f'\nkind = 'field'\nfile = 'nowhere.wav'\n");
  EXPECT_NE(errors("[[entity]]\nname = 'f'\nkind = 'frame'\nrapidity = 1\n").find("rapidity"), std::string::npos);
  // a bus field on stereo output: the engine refuses it, naming the field
  const auto patch = patch_of("[[entity]]\nname = 'f'\nkind = 'field'\ninput = 'bus'\n");
  auto built = vs::Scene::build(patch);
  ASSERT_TRUE(built);
  auto engine = vs::make_engine(patch);
  vs::SceneSound sound(*engine);
  try {
    sound.start(*built.scene, 0);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("field 'f': sound field: the engine's bus is not Ambisonic"),
              std::string::npos)
        << e.what();
  }
}
