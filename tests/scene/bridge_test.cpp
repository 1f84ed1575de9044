// The audio bridge: a voice's frequency and gain travel as commands stamped with the frame's start, sent
// only when they change, never in the snapshot (which the engine would apply at a block's start, undoing
// a change made at an exact sample); a value the control surface has already sent (SceneSound::sent) is
// not sent again.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>
#include <versor/audio/engine.hpp>
#include <versor/scene/scene.hpp>
#include <versor/scene/sound.hpp>

namespace {

namespace vs = versor::scene;
namespace va = versor::audio;

const char* patch_text = R"P(
[output]
gain_db = -6

[[entity]]
name = "ball"
position = [1, 0, -2]

[[voice]]
name = "tone"
entity = "ball"
frequency = 330
gain_db = -20
)P";

struct Rig {
  std::unique_ptr<vs::Scene> scene;
  std::unique_ptr<va::Engine> engine;
  std::unique_ptr<vs::SceneSound> sound;
  Rig() {
    auto loaded = vs::parse_patch(patch_text, "bridge.toml", ".");
    EXPECT_TRUE(loaded);
    auto built = vs::Scene::build(*loaded.patch);
    EXPECT_TRUE(built);
    scene = std::move(built.scene);
    engine = vs::make_engine(*loaded.patch);
    sound = std::make_unique<vs::SceneSound>(*engine);
  }
  // Every command queued since the last call (the test is the queue's consumer).
  std::vector<va::Command> drain() {
    std::vector<va::Command> out;
    va::Command c;
    while (engine->command_queue(0).try_dequeue(c)) out.push_back(c);
    return out;
  }
  std::vector<va::Command> sets(va::VoiceParam p) {
    std::vector<va::Command> out;
    for (const auto& c : drain())
      if (c.kind == va::Command::Kind::set && c.param == static_cast<std::uint8_t>(p)) out.push_back(c);
    return out;
  }
};

TEST(Bridge, FrequencyAndGainAreCommandsAtTheFrameStart) {
  Rig r;
  r.sound->start(*r.scene, 0);
  const auto on = r.drain();
  ASSERT_EQ(on.size(), 1u);
  EXPECT_EQ(on[0].kind, va::Command::Kind::voice_on);
  EXPECT_FLOAT_EQ(on[0].voice.frequency, 330.0f);
  EXPECT_FLOAT_EQ(on[0].voice.gain_db, -26.0f);  // the voice's −20 dB plus the output's −6 dB
  // frame 1 ends at 800 (48 kHz, 60 fps): nothing changed, nothing sent
  r.scene->step();
  r.sound->publish(*r.scene, 800);
  EXPECT_TRUE(r.drain().empty());
  // the snapshot leaves frequency and gain as they are (NaN)
  ASSERT_TRUE(r.engine->snapshots().update());
  const auto& frame = r.engine->snapshots().reader();
  ASSERT_EQ(frame.count, 1);
  EXPECT_TRUE(std::isnan(frame.sources[0].frequency));
  EXPECT_TRUE(std::isnan(frame.sources[0].gain_db));
  // frame 2 (800 … 1600) with a new frequency: one command, at 800, the frame's start
  r.scene->params().set(*r.scene->params().find("tone.frequency"), 440);
  r.scene->step();
  r.sound->publish(*r.scene, 1600);
  const auto f = r.sets(va::VoiceParam::frequency);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].time, 800);
  EXPECT_FLOAT_EQ(f[0].value, 440.0f);
  // the output's gain moves every voice's gain
  r.scene->params().set(*r.scene->params().find("output.gain_db"), -12);
  r.scene->step();
  r.sound->publish(*r.scene, 2400);
  const auto g = r.sets(va::VoiceParam::gain_db);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].time, 1600);
  EXPECT_FLOAT_EQ(g[0].value, -32.0f);
}

TEST(Bridge, AValueTheControlSurfaceSentIsNotSentAgain) {
  Rig r;
  r.sound->start(*r.scene, 0);
  (void)r.drain();
  // the control surface sent 550 Hz at its own sample and set the Scene's parameter to match
  r.sound->sent(0, va::VoiceParam::frequency, 550.0f);
  r.scene->params().set(*r.scene->params().find("tone.frequency"), 550);
  r.scene->step();
  r.sound->publish(*r.scene, 800);
  EXPECT_TRUE(r.sets(va::VoiceParam::frequency).empty());
  // a later change by the Scene itself is sent
  r.scene->params().set(*r.scene->params().find("tone.frequency"), 660);
  r.scene->step();
  r.sound->publish(*r.scene, 1600);
  const auto f = r.sets(va::VoiceParam::frequency);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_FLOAT_EQ(f[0].value, 660.0f);
  // a voice index out of range is ignored
  r.sound->sent(7, va::VoiceParam::frequency, 1.0f);
  r.sound->sent(-1, va::VoiceParam::frequency, 1.0f);
  ASSERT_EQ(r.sound->ids().size(), 1u);
}

}  // namespace
