// The example patches of patches/ as the control surface takes them: every one loads, builds and is
// accepted by the live server's session (its [osc] and [[midi]] tables checked); the ADM-OSC patch's
// objects land where ADM-OSC's polar convention puts them (ITU-R BS.2127 §6.8); the device-hub patch's
// navigation moves its listener as the eased velocity integrates; and the touch surface's layout in
// docs/osc.md names, for every control, a node of its patch that takes the control's whole range, and each
// control's two ends reach the Scene. (patches/midi_keys.toml is played through JACK in tests/midi.)
#include <cmath>
#include <filesystem>
#include <regex>
#include <versor/osc/adm.hpp>
#include <versor/osc/devices.hpp>

#include "../osc/support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace versor::osc;
using namespace versor::osc::test;

const fs::path patches = fs::path(VERSOR_SOURCE_DIR) / "patches";

std::vector<double> value(Rig& rig, const std::string& address) {
  const AddressSpace& space = *rig.session->space();
  const int n = space.find(address);
  EXPECT_GE(n, 0) << address;
  return n < 0 ? std::vector<double>{} : space.read(space[n], rig.session->scene()).numbers;
}

TEST(Patches, EveryExampleIsAcceptedByTheLiveSession) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(patches)) {
    if (entry.path().extension() != ".toml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    auto loaded = versor::scene::load_scene(entry.path());
    ASSERT_TRUE(loaded) << (loaded.errors.empty() ? "" : loaded.errors[0]);
    const auto& p = loaded.scene->patch();
    EXPECT_TRUE(adm_bindings(p).errors.empty()) << adm_bindings(p).errors[0];
    EXPECT_TRUE(navigation_spec(p).errors.empty()) << navigation_spec(p).errors[0];
    Rig rig(entry.path().string());  // the session throws on any error of the patch or its [osc]
    rig.session->frame(rig.session->frame_end(0));
    rig.send(Writer("/status").bytes());
    const auto r = rig.replies();
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].address, "/status.reply");
    EXPECT_EQ(r[0].numbers[0], static_cast<double>(loaded.scene->voices().size()));
  }
  EXPECT_GE(count, 10);
}

// Object 1 is the bell, 2 the drone, and 1 means 5 m: /adm/obj/1/aed 90 0 0.6 puts the bell 3 m to the
// left (BS.2127: x = −d cos e sin a, y = d cos e cos a with ADM's y ahead; the engine's left is −x).
TEST(Patches, AdmObjectsPlacesItsTwoObjects) {
  Rig rig((patches / "adm_objects.toml").string());
  const auto& b = adm_bindings(rig.session->scene().patch());
  ASSERT_EQ(b.objects.size(), 2u);
  EXPECT_EQ(b.objects[0].object, 1);
  EXPECT_EQ(b.objects[0].entity, "bell");
  EXPECT_EQ(b.objects[1].object, 2);
  EXPECT_EQ(b.objects[1].entity, "drone");
  EXPECT_EQ(b.range, 5);
  // where the patch puts them, read as ADM-OSC: the bell ahead at 3 m (0.6), the drone 2 m to the right
  const auto aed1 = value(rig, "/adm/obj/1/aed"), aed2 = value(rig, "/adm/obj/2/aed");
  ASSERT_EQ(aed1.size(), 3u);
  EXPECT_NEAR(aed1[0], 0, 1e-4);
  EXPECT_NEAR(aed1[2], 0.6, 1e-6);
  EXPECT_NEAR(aed2[0], -90, 1e-4);
  EXPECT_NEAR(aed2[2], 0.4, 1e-6);
  rig.send(Writer("/adm/obj/1/aed").f(90).f(0).f(0.6).bytes());
  rig.send(Writer("/adm/obj/2/xyz").f(0).f(-1).f(0).bytes());  // the drone 5 m behind
  rig.session->frame(rig.session->frame_end(0));
  const auto bell = value(rig, "/scene/bell/position"), drone = value(rig, "/scene/drone/position");
  ASSERT_EQ(bell.size(), 3u);
  EXPECT_NEAR(bell[0], -3, 1e-5);
  EXPECT_NEAR(bell[1], 0, 1e-5);
  EXPECT_NEAR(bell[2], 0, 1e-5);
  EXPECT_NEAR(drone[0], 0, 1e-5);
  EXPECT_NEAR(drone[2], 5, 1e-5);
  EXPECT_TRUE(rig.replies().empty());
}

// /mx 1 at nav_speed 2 m/s eased over τ = 0.2 s: x(T) = 2 (T − τ (1 − e^(−T/τ))) to the listener's right.
TEST(Patches, DeviceHubFliesItsListener) {
  Rig rig((patches / "device_hub.toml").string());
  const auto& nav = navigation_spec(rig.session->scene().patch());
  EXPECT_EQ(nav.entity, "listener");
  EXPECT_EQ(nav.speed, 2);
  EXPECT_EQ(nav.turn, 0.8);
  EXPECT_EQ(nav.smooth, 0.2);
  for (const char* a : {"/mx", "/my", "/mz", "/tx", "/ty", "/tz", "/home", "/halt", "/handshake", "/handshake/bye"})
    EXPECT_GE(rig.session->space()->find(a), 0) << a;
  rig.send(Writer("/mx").f(1).bytes());
  const double fps = rig.session->scene().patch().render.fps;
  const int frames = static_cast<int>(std::lround(2 * fps));
  for (int k = 0; k < frames; ++k) rig.session->frame(rig.session->frame_end(k));
  const double T = frames / fps, tau = 0.2;
  const auto p = value(rig, "/scene/listener/position");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0], 2 * (T - tau * (1 - std::exp(-T / tau))), 0.05);  // a frame's step of 2/fps m at most
  EXPECT_NEAR(p[1], 0, 1e-9);
  EXPECT_NEAR(p[2], 0, 1e-9);
  rig.send(Writer("/home").bytes());
  rig.session->frame(rig.session->frame_end(frames));
  rig.session->frame(rig.session->frame_end(frames + 1));
  EXPECT_NEAR(value(rig, "/scene/listener/position")[0], 0, 1e-9);
  EXPECT_TRUE(rig.replies().empty());
}

struct Control {
  std::string name, address;
  double lo = 0, hi = 0;
};

// The rows of docs/osc.md's surface layout: | `fader1` | kind | `/address f` | lo … hi | what |
std::vector<Control> surface_layout() {
  const std::string doc = read_file((fs::path(VERSOR_SOURCE_DIR) / "docs/osc.md").string());
  const std::string begin = "<!-- surface layout: begin -->", end = "<!-- surface layout: end -->";
  const auto a = doc.find(begin), b = doc.find(end);
  EXPECT_NE(a, std::string::npos);
  EXPECT_NE(b, std::string::npos);
  const std::string table = doc.substr(a, b - a);
  const std::regex row(R"(\| `([a-z0-9]+)`( [xy])? \| [^|]+ \| `(/[^ `]+) f` \| (-?[0-9.]+) … (-?[0-9.]+) \|)");
  std::vector<Control> out;
  for (auto it = std::sregex_iterator(table.begin(), table.end(), row); it != std::sregex_iterator(); ++it)
    out.push_back({(*it)[1].str() + (*it)[2].str(), (*it)[3], std::stod((*it)[4]), std::stod((*it)[5])});
  return out;
}

TEST(Patches, TouchSurfaceLayoutPlaysItsPatch) {
  const auto layout = surface_layout();
  ASSERT_EQ(layout.size(), 10u);  // the table's rows, every one read
  Rig rig((patches / "touch_surface.toml").string());
  const AddressSpace& space = *rig.session->space();
  int k = 0;
  for (const Control& c : layout) {
    SCOPED_TRACE(c.name + " " + c.address);
    const int n = space.find(c.address);
    ASSERT_GE(n, 0);
    EXPECT_EQ(static_cast<int>(space[n].access) & 2, 2);  // writable
    ASSERT_EQ(space[n].ranges.size(), 1u);
    EXPECT_LE(space[n].ranges[0].first, c.lo);
    EXPECT_GE(space[n].ranges[0].second, c.hi);
    EXPECT_LT(c.lo, c.hi);
    // the control's two ends, as the surface sends them (a float), reach the Scene; a boost has been
    // damped for the frame that applied it (d^(1/fps), d the fraction left after a second)
    const std::string boost = "/boost/amount";
    const bool damped = c.address.size() > boost.size() && c.address.ends_with(boost);
    const double fps = rig.session->scene().patch().render.fps;
    const double kept =
        damped ? std::pow(value(rig, c.address.substr(0, c.address.size() - 7) + "/damping")[0], 1 / fps) : 1.0;
    for (double v : {c.lo, c.hi}) {
      rig.send(Writer(c.address).f(static_cast<float>(v)).bytes());
      rig.session->frame(rig.session->frame_end(k++));
      EXPECT_NEAR(value(rig, c.address)[0], v * kept, 1e-6 * std::max(1.0, std::abs(v)));
    }
    if (damped) {
      EXPECT_NEAR(kept, std::pow(0.5, 1 / fps), 1e-9);  // the patch's damping = { boost = 0.5 }
    }
  }
  EXPECT_TRUE(rig.replies().empty());
  // a stock layout's control the patch does not bind is refused, with the nearest known one
  rig.send(Writer("/2/push1").f(1.0f).bytes());
  const auto r = rig.replies();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].address, "/fail");
  ASSERT_GE(r[0].strings.size(), 2u);
  EXPECT_EQ(r[0].strings[1].rfind("unknown_address", 0), 0u) << r[0].strings[1];
}

}  // namespace
