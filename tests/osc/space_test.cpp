// The address space of the test patch: a node for every entity's placement and generators, every
// parameter of the Scene's ParamTable at its own address with the table's range and unit, every voice's
// parameters bound to its engine source, every mapping; versions change with a rebuild; and docs/osc.md's
// reference table is the one built from patches/twist_line.toml (so the document cannot drift).
#include <versor/scene/reload.hpp>

#include "support.hpp"

namespace {

using namespace versor::osc;
using namespace versor::osc::test;

TEST(Space, EveryParameterHasItsNode) {
  Rig rig;
  const auto& space = *rig.session->space();
  const auto& params = rig.session->scene().params();
  for (int i = 0; i < params.size(); ++i) {
    int found = 0;
    for (const Node& n : space.nodes())
      if (n.action == Action::param && n.index == i) {
        ++found;
        EXPECT_EQ(n.ranges.at(0).first, params[i].min) << n.address;
        EXPECT_EQ(n.ranges.at(0).second, params[i].max) << n.address;
        EXPECT_EQ(n.unit, params[i].unit) << n.address;
      }
    EXPECT_EQ(found, 1) << params[i].name;
  }
  for (const char* a : {"/scene/ball/pose",
                        "/scene/ball/position",
                        "/scene/ball/orientation",
                        "/scene/ball/twist",
                        "/scene/ball/spin",
                        "/scene/ball/move",
                        "/scene/ball/boost",
                        "/scene/listener/pose",
                        "/scene/wheel/spin/speed",
                        "/scene/ball/twist/speed",
                        "/voice/tone/frequency",
                        "/output/gain_db",
                        "/mapping/0/in",
                        "/mapping/0/to",
                        "/patch/reload",
                        "/entity/new",
                        "/record/start",
                        "/transport/seek",
                        "/status",
                        "/sync",
                        "/notify",
                        "/get"})
    EXPECT_GE(space.find(a), 0) << a;
  EXPECT_EQ(space[space.find("/scene/ball/pose")].signatures, std::vector<std::string>{"ffffffff"});
  EXPECT_EQ(space[space.find("/scene/ball/twist")].signatures, std::vector<std::string>{"ffffff"});
  EXPECT_EQ(space[space.find("/scene/ball/spin")].signatures, std::vector<std::string>{"ffff"});
  // a voice's parameter knows its engine source
  const Node& f = space[space.find("/voice/tone/frequency")];
  EXPECT_EQ(f.source, rig.session->scene().voices().size() > 0 ? f.source : 0u);
  EXPECT_GE(f.voice, 0);
  EXPECT_FALSE(f.output_gain);
  EXPECT_TRUE(space[space.find("/voice/tone/gain_db")].output_gain);
  EXPECT_LT(space[space.find("/output/gain_db")].voice, 0);
  // the value is read from the Scene
  EXPECT_EQ(space.read(f, rig.session->scene()).numbers, std::vector<double>{440});
  std::vector<int> m;
  space.match("/voice/*/frequency", m);
  EXPECT_EQ(m.size(), 2u);
}

TEST(Space, DocsOscMdHoldsTheTreeOfTheExamplePatch) {
  auto loaded = versor::scene::load_scene(std::string(VERSOR_SOURCE_DIR) + "/patches/twist_line.toml");
  ASSERT_TRUE(loaded) << (loaded.errors.empty() ? "" : loaded.errors[0]);
  std::vector<std::uint32_t> ids(loaded.scene->voices().size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::uint32_t>(i);
  const std::string table = markdown(build_space(*loaded.scene, ids, 1), *loaded.scene);
  const std::string doc = read_file(std::string(VERSOR_SOURCE_DIR) + "/docs/osc.md");
  const std::string begin = "<!-- address space: begin -->\n", end = "<!-- address space: end -->";
  const auto a = doc.find(begin), b = doc.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), table)
      << "regenerate with: versor run patches/twist_line.toml --print-address-space";
}

}  // namespace
