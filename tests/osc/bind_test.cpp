// [[osc.bind]] (bind.hpp): a binding in error is left out with a message that names it and says what is
// wrong; good ones become write-only nodes whose ranges are `in` and whose targets are the named nodes.
#include <gtest/gtest.h>

#include <string>
#include <versor/osc/space.hpp>
#include <versor/scene/scene.hpp>

namespace {

using namespace versor::osc;
namespace vs = versor::scene;

const std::string piece = R"P(
[[entity]]
name = "ball"
[[voice]]
name = "tone"
entity = "ball"
frequency = 440
)P";

// The tree of the piece with these [[osc.bind]] tables, and its errors.
AddressSpace tree(const std::string& binds) {
  auto loaded = vs::parse_patch(piece + binds, "binds.toml", ".");
  EXPECT_TRUE(loaded) << (loaded.errors.empty() ? "" : loaded.errors[0].to_string());
  auto built = vs::Scene::build(*loaded.patch);
  EXPECT_TRUE(built);
  const std::uint32_t ids[] = {0};
  return build_space(*built.scene, ids, 1);
}

TEST(Bind, AGoodBindingIsAWriteOnlyNodeOnItsTargets) {
  const auto s = tree(R"(
[[osc.bind]]
address = "/1/xy"
to = ["/voice/tone/frequency", "/voice/tone/gain_db"]
in = [0, 127]
out = [[100, 1000], [-60, 0]]
)");
  EXPECT_TRUE(s.errors().empty()) << s.errors()[0];
  const int i = s.find("/1/xy");
  ASSERT_GE(i, 0);
  const Node& n = s[i];
  EXPECT_EQ(n.action, Action::bind);
  EXPECT_EQ(n.access, Access::write);
  EXPECT_EQ(n.signatures, std::vector<std::string>{"ff"});
  ASSERT_EQ(n.ranges.size(), 2u);
  EXPECT_EQ(n.ranges[1], (std::pair<double, double>{0, 127}));
  ASSERT_EQ(n.targets.size(), 2u);
  EXPECT_EQ(s[n.targets[0]].address, "/voice/tone/frequency");  // found after the tree was sorted
  EXPECT_EQ(s[n.targets[1]].address, "/voice/tone/gain_db");
  EXPECT_EQ(n.bound_out[1], (std::pair<double, double>{-60, 0}));
}

TEST(Bind, EachErrorNamesTheBindingAndWhatIsWrong) {
  const std::pair<const char*, const char*> cases[] = {
      {"address = \"/a\"\nto = \"/voice/tone/frequncy\"", "bind[0] to: no node at /voice/tone/frequncy"},
      {"address = \"/a\"\nto = \"/scene/ball/pose\"", "does not take one number"},
      {"address = \"/voice/tone/frequency\"\nto = \"/voice/tone/gain_db\"", "already a node"},
      {"address = \"/a/*\"\nto = \"/voice/tone/gain_db\"", "without pattern characters"},
      {"address = \"/a\"\nto = \"/voice/tone/gain_db\"\nout = [-200, 0]", "leaves /voice/tone/gain_db's range"},
      {"address = \"/a\"\nto = \"/voice/tone/gain_db\"\nin = [1, 1]", "in: [lo, hi]"},
      {"address = \"/a\"\nto = [\"/voice/tone/gain_db\", \"/voice/tone/frequency\"]\nout = [0, 1]",
       "one such pair per"},
      {"address = \"/a\"\nto = \"/voice/tone/gain_db\"\nrange = [0, 1]", "unknown key range"},
  };
  for (const auto& [binding, words] : cases) {
    SCOPED_TRACE(binding);
    const auto s = tree(std::string("[[osc.bind]]\n") + binding + "\n");
    ASSERT_EQ(s.errors().size(), 1u);
    EXPECT_NE(s.errors()[0].find("binds.toml:"), std::string::npos) << s.errors()[0];
    EXPECT_NE(s.errors()[0].find(words), std::string::npos) << s.errors()[0];
    EXPECT_LT(s.find("/a"), 0) << "left out";
  }
}

}  // namespace
