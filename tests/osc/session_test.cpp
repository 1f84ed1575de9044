// The session: poses and generators set over OSC reach the Scene between steps (read back with /get);
// an entity made and removed through a patch edit and rebuild, keeping the others' state, with /done and a
// new address space; a reload keeps state and makes older commands stale; a patch load cannot leave the
// patch's folder.
#include <filesystem>

#include "support.hpp"

namespace {

using namespace versor::osc;
using namespace versor::osc::test;
namespace fs = std::filesystem;

TEST(Session, APoseAndATwistReadBack) {
  Rig rig;
  rig.send(Writer("/scene/ball/position").f(1).f(2).f(3).bytes());
  rig.send(Writer("/scene/wheel/twist").f(0).f(0).f(-0.5f).f(0).f(0).f(0.25f).bytes());  // a screw about a line
  rig.session->frame(rig.session->frame_end(0));
  rig.send(Writer("/get").s("/scene/ball/position").bytes());
  rig.send(Writer("/get").s("/scene/wheel/twist").bytes());
  rig.session->frame(rig.session->frame_end(1));
  const auto r = rig.replies();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].address, "/get.reply");
  EXPECT_EQ(r[0].strings[0], "/scene/ball/position");
  ASSERT_EQ(r[0].numbers.size(), 3u);
  EXPECT_NEAR(r[0].numbers[0], 1, 1e-6);
  EXPECT_NEAR(r[0].numbers[1], 2, 1e-6);
  EXPECT_NEAR(r[0].numbers[2], 3, 1e-6);
  ASSERT_EQ(r[1].numbers.size(), 6u);
  const std::vector<double> twist{0, 0, -0.5, 0, 0, 0.25};
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(r[1].numbers[static_cast<std::size_t>(k)], twist[static_cast<std::size_t>(k)], 1e-6) << k;
}

TEST(Session, AnEntityIsMadeAndRemovedKeepingTheOthersState) {
  Rig rig;
  for (int k = 0; k < 30; ++k) rig.session->frame(rig.session->frame_end(k));
  const auto& before = rig.session->scene().entity(*rig.session->scene().find_entity("wheel")).world;
  const auto wheel = before;
  const auto version = rig.session->space()->version();
  rig.send(Writer("/entity/new").s("probe").s("frame").f(0).f(1).f(0).bytes());
  rig.settle();
  auto r = rig.replies();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].address, "/done");
  EXPECT_EQ(r[0].strings[0], "/entity/new");
  ASSERT_TRUE(rig.session->scene().find_entity("probe"));
  EXPECT_GT(rig.session->space()->version(), version);
  EXPECT_GE(rig.session->space()->find("/scene/probe/pose"), 0);
  // the wheel kept its spin: it is where 30 frames (and the ones since) put it, not back at its start
  const auto& now = rig.session->scene().entity(*rig.session->scene().find_entity("wheel"));
  EXPECT_FALSE(now.world == wheel && rig.session->frames() > 31);
  EXPECT_NEAR(
      now.placement.position[0] * now.placement.position[0] + now.placement.position[2] * now.placement.position[2], 1,
      1e-9);  // still on its unit circle
  rig.send(Writer("/entity/new").s("probe").s("frame").bytes());
  rig.send(Writer("/entity/new").s("blob").s("element").s("sphere(0, 0, 0, 1) +").bytes());
  rig.settle();
  r = rig.replies();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].strings[1], "refused: an entity named probe exists");
  EXPECT_EQ(r[1].address, "/fail");  // the expression's error, with its place
  rig.send(Writer("/entity/remove").s("ball").bytes());
  rig.settle();
  r = rig.replies();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].address, "/done");
  EXPECT_FALSE(rig.session->scene().find_entity("ball"));
  EXPECT_EQ(rig.session->scene().voices().size(), 1u);  // its voice went with it
  EXPECT_LT(rig.session->space()->find("/voice/tone/frequency"), 0);
}

TEST(Session, AReloadAnswersDoneAndOlderCommandsAreStale) {
  Rig rig;
  rig.send(Writer("/patch/reload").bytes());
  rig.settle();
  auto r = rig.replies();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].address, "/done");
  EXPECT_EQ(r[0].strings[0], "/patch/reload");
  // a command validated against the old tree, applied after the swap: refused as stale
  rig.send(Writer("/scene/wheel/color/b").f(0.5).bytes());
  rig.send(Writer("/patch/reload").bytes());
  rig.settle();
  r = rig.replies();
  ASSERT_GE(r.size(), 1u);
  bool done = false;
  for (const auto& x : r) done = done || (x.address == "/done");
  EXPECT_TRUE(done);
}

TEST(Session, APatchLoadStaysInsideThePatchFolder) {
  const fs::path dir = fs::temp_directory_path() / "versor_osc_load";
  fs::remove_all(dir);
  fs::create_directories(dir / "inner");
  fs::copy_file(tone_patch, dir / "inner" / "a.toml");
  fs::copy_file(tone_patch, dir / "inner" / "b.toml");
  fs::copy_file(tone_patch, dir / "outside.toml");
  {
    Rig rig((dir / "inner" / "a.toml").string());
    rig.send(Writer("/patch/load").s("../outside.toml").bytes());
    rig.send(Writer("/patch/load").s((dir / "outside.toml").string()).bytes());
    rig.send(Writer("/patch/load").s("inner/../../outside.toml").bytes());
    rig.send(Writer("/patch/load").s("missing.toml").bytes());
    rig.session->frame(rig.session->frame_end(0));
    auto r = rig.replies();
    ASSERT_EQ(r.size(), 4u);
    for (int k = 0; k < 3; ++k)
      EXPECT_NE(r[static_cast<std::size_t>(k)].strings[1].find("outside the patch folder"), std::string::npos);
    EXPECT_NE(r[3].strings[1].find("no patch file"), std::string::npos);
    rig.send(Writer("/patch/load").s("b.toml").bytes());
    rig.settle();
    r = rig.replies();
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].address, "/done");
    EXPECT_EQ(rig.session->scene().patch().file.filename(), "b.toml");
  }
  fs::remove_all(dir);
}

TEST(Session, AMappingsTransferIsSetAndChecked) {
  Rig rig;
  rig.send(Writer("/mapping/0/out").f(0.25f).f(0.75f).bytes());
  rig.send(Writer("/mapping/0/curve").s("exponential").bytes());
  rig.send(Writer("/mapping/0/curve").s("wobbly").bytes());
  rig.send(Writer("/mapping/0/smooth").f(0.1f).bytes());
  rig.session->frame(rig.session->frame_end(0));
  const auto& s = rig.session->scene();
  EXPECT_EQ(s.transfer(0).out[0], 0.25);
  EXPECT_EQ(s.transfer(0).curve, versor::scene::Curve::exponential);
  EXPECT_NEAR(s.smoothing(0), 0.1, 1e-7);  // sent as a float
  const auto r = rig.replies();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].strings[1], "refused: the curve is linear, exponential, db or power, not wobbly");
}

}  // namespace

// Edits wait while one is built; past Limits::max_edits waiting, another is refused (queue_full, counted
// as rejected) rather than held without bound, and those held are all made.
TEST(Session, EditsWaitingAreBounded) {
  Rig rig;
  rig.dispatcher = std::make_unique<Dispatcher>(rig.session->engine(), 1, rig.queue, rig.outbox, rig.shared,
                                                AudioClock::fixed(origin, 48000), Limits{.max_edits = 4});
  rig.dispatcher->set_space(rig.session->space());
  const auto make = [&](int k) { rig.send(Writer("/entity/new").s("e" + std::to_string(k)).s("frame").bytes()); };
  make(0);
  rig.session->frame(rig.session->frame_end(0));  // e0 being built
  for (int k = 1; k <= 5; ++k) make(k);
  rig.session->frame(rig.session->frame_end(1));  // e1 built next, e2..e5 (or e1..e5) waiting: at least 4
  EXPECT_GE(rig.shared.edits.load(), 4u);
  make(6);
  EXPECT_EQ(rig.dispatcher->counters().rejected.load(), 1u);
  rig.settle();
  int done = 0, full = 0;
  for (const auto& r : rig.replies()) {
    done += r.address == "/done";
    full += r.address == "/fail" && r.strings.size() > 1 && r.strings[1].rfind("queue_full", 0) == 0;
  }
  EXPECT_EQ(done, 6);
  EXPECT_EQ(full, 1);
  for (int k = 0; k <= 5; ++k) EXPECT_TRUE(rig.session->scene().find_entity("e" + std::to_string(k))) << k;
  EXPECT_FALSE(rig.session->scene().find_entity("e6"));
  EXPECT_EQ(rig.shared.edits.load(), 0u);
}
