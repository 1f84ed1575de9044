// The patch's page layout (osc/page.hpp): [[osc.page]] read in order with its labels and groups, the
// sounding entities named, and every bad key an error with the file, the line and what is wrong.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <versor/osc/page.hpp>

namespace {

const char* head = R"(name = "<b>a & b</b>"
[[entity]]
name = "ball"
position = [0, 0, -2]
[[entity]]
name = "wall"
[[voice]]
name = "tone"
entity = "ball"
frequency = 440
[[voice]]
name = "hum"
entity = "ball"
frequency = 110
)";

versor::osc::PageLayout layout_of(const std::string& osc) {
  const auto loaded = versor::scene::parse_patch(std::string(head) + osc, "t.toml", ".");
  EXPECT_TRUE(loaded) << (loaded.errors.empty() ? "" : loaded.errors[0].message);
  return versor::osc::page_layout(*loaded.patch);
}

TEST(PageLayout, WithoutOneThePageLaysItselfOut) {
  const auto l = layout_of("");
  EXPECT_TRUE(l.errors.empty());
  const auto j = nlohmann::json::parse(l.json);
  EXPECT_EQ(j["title"], "<b>a & b</b>");  // as written: the page shows it as text
  EXPECT_EQ(j["sounding"], nlohmann::json::array({"ball"}));  // once, however many voices it carries
  EXPECT_TRUE(j["controls"].is_null());
}

TEST(PageLayout, TheControlsInTheirOrderWithLabelsAndGroups) {
  const auto l = layout_of(R"(
[[osc.page]]
address = "/voice/tone/frequency"
label = "pitch"
group = "sound"
[[osc.page]]
address = "/scene/ball/position"
)");
  EXPECT_TRUE(l.errors.empty()) << l.errors[0];
  const auto j = nlohmann::json::parse(l.json);
  ASSERT_EQ(j["controls"].size(), 2u);
  EXPECT_EQ(j["controls"][0], nlohmann::json({{"address", "/voice/tone/frequency"}, {"label", "pitch"}, {"group", "sound"}}));
  EXPECT_EQ(j["controls"][1], nlohmann::json({{"address", "/scene/ball/position"}}));
}

TEST(PageLayout, EveryBadKeyIsAnError) {
  const auto l = layout_of(R"(
[[osc.page]]
address = "voice/tone/frequency"
[[osc.page]]
address = "/scene/ball/position"
label = 3
colour = "red"
)");
  ASSERT_EQ(l.errors.size(), 3u);
  EXPECT_NE(l.errors[0].find("page[0] address: an OSC address"), std::string::npos) << l.errors[0];
  EXPECT_NE(l.errors[1].find("page[1]: unknown key colour (address, label, group)"), std::string::npos) << l.errors[1];
  EXPECT_NE(l.errors[2].find("page[1] label: a string"), std::string::npos) << l.errors[2];
  EXPECT_EQ(l.errors[0].rfind("t.toml:", 0), 0u) << l.errors[0];  // where
}

TEST(PageLayout, APageThatIsNotAListOfTables) {
  const auto l = layout_of("[osc]\npage = \"all\"\n");
  ASSERT_EQ(l.errors.size(), 1u);
  EXPECT_NE(l.errors[0].find("[osc] page: a list of tables"), std::string::npos) << l.errors[0];
}

}  // namespace
