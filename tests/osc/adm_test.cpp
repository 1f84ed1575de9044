// ADM-OSC: the frames against ITU-R BS.2127 §6.8's formulas written out here, and against the Scene's own
// listener-relative features (an object sent to /adm/obj/1/aed 90 0 d is heard on the left: its azimuth
// feature reads 90 and its voice sits at −x in the listener's frame); ranges refused with the range; gain,
// mute and width on the object's voices; the default binding and a patch's own; the sender's bundle.
#include <cmath>
#include <numbers>
#include <random>
#include <versor/osc/adm.hpp>

#include "support.hpp"

namespace {

using namespace versor::osc;
using namespace versor::osc::test;
namespace vs = versor::scene;

constexpr double deg = std::numbers::pi / 180;

double feature(const vs::Scene& s, const std::string& name) { return s.feature(*s.find_feature(name)); }

TEST(Adm, TheFramesAreTheSpecificationsAndTheEngines) {
  // the axes one by one: ADM-OSC x right, y front, z up; the engine x right, y up, −z ahead; R = 10 m
  const auto near = [](const versor::cga::Vec& a, double x, double y, double z) {
    return std::abs(a[0] - x) < 1e-5 && std::abs(a[1] - y) < 1e-5 && std::abs(a[2] - z) < 1e-5;
  };
  EXPECT_TRUE(near(adm_xyz_to_engine(1, 0, 0, 10), 10, 0, 0));    // right
  EXPECT_TRUE(near(adm_xyz_to_engine(0, 1, 0, 10), 0, 0, -10));   // front
  EXPECT_TRUE(near(adm_xyz_to_engine(0, 0, 1, 10), 0, 10, 0));    // up
  EXPECT_TRUE(near(adm_aed_to_engine(0, 0, 1, 10), 0, 0, -10));   // ahead
  EXPECT_TRUE(near(adm_aed_to_engine(90, 0, 1, 10), -10, 0, 0));  // azimuth positive to the left
  EXPECT_TRUE(near(adm_aed_to_engine(-90, 0, 0.5, 10), 5, 0, 0));
  EXPECT_TRUE(near(adm_aed_to_engine(0, 90, 1, 10), 0, 10, 0));
  // anywhere: polar → cartesian by the specification's formulas (x = −d cos e sin a, y = d cos e cos a,
  // z = d sin e), and both forms land on the same engine point; and back
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> az(-180, 180), el(-90, 90), d(0.01, 1);
  for (int k = 0; k < 200; ++k) {
    const double a = az(rng), e = el(rng), r = d(rng);
    const double x = -r * std::cos(e * deg) * std::sin(a * deg), y = r * std::cos(e * deg) * std::cos(a * deg),
                 z = r * std::sin(e * deg);
    const auto p = adm_aed_to_engine(a, e, r, 3), q = adm_xyz_to_engine(x, y, z, 3);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], q[i], 2e-5) << k;
    const auto xyz = engine_to_adm_xyz(p, 3);
    EXPECT_NEAR(xyz[0], x, 2e-5);
    EXPECT_NEAR(xyz[1], y, 2e-5);
    EXPECT_NEAR(xyz[2], z, 2e-5);
    const auto aed = engine_to_adm_aed(p, 3);
    EXPECT_NEAR(aed[1], e, 1e-3);
    EXPECT_NEAR(aed[2], r, 2e-5);
    if (std::abs(e) < 89) {
      EXPECT_NEAR(std::remainder(aed[0] - a, 360.0), 0, 1e-3) << a << " " << e;
    }
  }
}

TEST(Adm, AnObjectAtNinetyDegreesIsHeardOnTheLeft) {
  Rig rig;
  // the default binding: the sounding entities in the order of their first voice
  ASSERT_GE(rig.session->space()->find("/adm/obj/1/aed"), 0);
  ASSERT_GE(rig.session->space()->find("/adm/obj/2/xyz"), 0);
  EXPECT_LT(rig.session->space()->find("/adm/obj/3/xyz"), 0);
  rig.send(Writer("/adm/obj/1/aed").f(90).f(0).f(0.5f).bytes());
  rig.session->frame(rig.session->frame_end(0));
  rig.session->frame(rig.session->frame_end(1));
  const vs::Scene& s = rig.session->scene();
  const auto& ball = s.entity(*s.find_entity("ball"));
  EXPECT_NEAR(ball.placement.position[0], -5, 1e-5);  // 0.5 of adm_range = 10 m, to the left
  EXPECT_NEAR(ball.placement.position[1], 0, 1e-5);
  EXPECT_NEAR(ball.placement.position[2], 0, 1e-5);
  EXPECT_NEAR(feature(s, "ball.azimuth"), 90, 1e-4);  // the Scene's own, relative to the listener
  EXPECT_NEAR(feature(s, "ball.elevation"), 0, 1e-4);
  EXPECT_NEAR(feature(s, "ball.distance"), 5, 1e-5);
  EXPECT_LT(s.voices()[0].position[0], -4.99);  // in the listener's frame: left
  // one part at a time keeps the others: elevation 30 at the same azimuth and distance
  rig.send(Writer("/adm/obj/1/elev").f(30).bytes());
  rig.send(Writer("/get").s("/adm/obj/1/aed").bytes());
  rig.session->frame(rig.session->frame_end(2));
  rig.send(Writer("/get").s("/adm/obj/1/aed").bytes());
  rig.session->frame(rig.session->frame_end(3));
  const auto r = rig.replies();
  ASSERT_EQ(r.size(), 2u);
  ASSERT_EQ(r[1].numbers.size(), 3u);
  EXPECT_NEAR(r[1].numbers[0], 90, 1e-3);
  EXPECT_NEAR(r[1].numbers[1], 30, 1e-3);
  EXPECT_NEAR(r[1].numbers[2], 0.5, 1e-5);
  EXPECT_NEAR(feature(s, "ball.elevation"), 30, 1e-3);
}

TEST(Adm, OutOfRangeIsRefusedWithTheRange) {
  Rig rig;
  rig.send(Writer("/adm/obj/1/azim").f(200).bytes());
  rig.send(Writer("/adm/obj/1/xyz").f(0).f(1.5f).f(0).bytes());
  rig.send(Writer("/adm/obj/2/dist").f(-0.1f).bytes());
  const auto r = rig.replies();
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].strings[1], "out_of_range: argument 0 of /adm/obj/1/azim is 200, outside [-180, 180] °");
  EXPECT_EQ(r[1].strings[1], "out_of_range: argument 1 of /adm/obj/1/xyz is 1.5, outside [-1, 1]");
  EXPECT_EQ(r[2].strings[1], "out_of_range: argument 0 of /adm/obj/2/dist is -0.1, outside [0, 1]");
}

TEST(Adm, GainMuteAndWidthActOnTheObjectsVoices) {
  Rig rig;
  auto& s = rig.session->scene();
  const int gain = *s.params().find("tone.gain_db"), spread = *s.params().find("tone.spread");
  rig.send(Writer("/adm/obj/1/gain").f(0.5f).bytes());
  rig.send(Writer("/adm/obj/1/w").f(0.25f).bytes());
  rig.session->frame(rig.session->frame_end(0));
  EXPECT_NEAR(s.params().get(gain), -12 + 20 * std::log10(0.5), 1e-5);  // the patch's −12 dB, halved
  EXPECT_NEAR(s.params().get(spread), 0.25, 1e-6);
  rig.send(Writer("/adm/obj/1/mute").i(1).bytes());
  rig.session->frame(rig.session->frame_end(1));
  EXPECT_EQ(s.params().get(gain), s.params()[gain].min);
  rig.send(Writer("/adm/obj/1/mute").i(0).bytes());
  rig.session->frame(rig.session->frame_end(2));
  EXPECT_EQ(s.params().get(gain), -12);  // the patch's level
  EXPECT_TRUE(rig.replies().empty());
}

TEST(Adm, APatchBindsItsOwnObjectsAndABadBindingIsAnError) {
  const auto dir = std::filesystem::temp_directory_path() / "versor_adm_test";
  std::filesystem::create_directories(dir);
  const std::string base = read_file(tone_patch);
  {
    std::ofstream(dir / "bound.toml") << base
                                      << "\n[osc]\nadm_range = 2\n[[osc.adm]]\nobject = 7\nentity = \"wheel\"\n";
  }
  Rig rig((dir / "bound.toml").string());
  EXPECT_LT(rig.session->space()->find("/adm/obj/1/xyz"), 0);
  ASSERT_GE(rig.session->space()->find("/adm/obj/7/xyz"), 0);
  rig.send(Writer("/adm/obj/7/xyz").f(0).f(1).f(0).bytes());  // ahead, 2 m
  rig.session->frame(rig.session->frame_end(0));
  const auto& wheel = rig.session->scene().entity(*rig.session->scene().find_entity("wheel"));
  EXPECT_NEAR(wheel.placement.position[2], -2, 1e-5);
  { std::ofstream(dir / "bad.toml") << base << "\n[osc]\n[[osc.adm]]\nobject = 0\nentity = \"nobody\"\n"; }
  try {
    Rig bad((dir / "bad.toml").string());
    ADD_FAILURE() << "a bad binding was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("object: an integer 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Adm, TheSenderWritesWhatTheListenerHears) {
  Rig rig;
  rig.session->frame(rig.session->frame_end(0));
  const std::string p = AdmSender::packet(rig.session->scene());
  Collect c;
  decode({reinterpret_cast<const std::uint8_t*>(p.data()), p.size()}, {}, c);
  ASSERT_EQ(c.replies.size(), 4u);  // aed and xyz of objects 1 (ball) and 2 (wheel)
  EXPECT_EQ(c.replies[0].address, "/adm/obj/1/aed");
  // the ball is 2 m ahead: azimuth 0, elevation 0, distance 0.2 of 10 m; xyz (0, 0.2, 0)
  EXPECT_NEAR(c.replies[0].numbers[0], 0, 1e-4);
  EXPECT_NEAR(c.replies[0].numbers[2], 0.2, 1e-6);
  EXPECT_EQ(c.replies[1].address, "/adm/obj/1/xyz");
  EXPECT_NEAR(c.replies[1].numbers[1], 0.2, 1e-6);
  // the wheel, 1 m to the right (it spins in place): azimuth −90
  EXPECT_EQ(c.replies[2].address, "/adm/obj/2/aed");
  EXPECT_NEAR(c.replies[2].numbers[0], -90, 1e-3);
  EXPECT_NEAR(c.replies[3].numbers[0], 0.1, 1e-5);
}

}  // namespace
