// OSCQuery's JSON (oscquery.hpp) on hand-made trees: the containers between the nodes, every attribute,
// the status of one attribute, the same bytes for the same tree, the notifications of a changed tree, and
// a value as the OSC message liblo decodes.
#include <gtest/gtest.h>
#include <lo/lo.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <versor/osc/oscquery.hpp>

namespace {

using namespace versor::osc;
using Json = nlohmann::ordered_json;

Node node(std::string address, std::string types, std::vector<std::pair<double, double>> ranges = {},
          std::string unit = "", Access access = Access::read_write) {
  Node n;
  n.address = std::move(address);
  n.signatures = {types};
  n.value_types = access == Access::write ? "" : types;
  n.ranges = std::move(ranges);
  n.unit = std::move(unit);
  n.access = access;
  n.description = "the node " + n.address;
  return n;
}

std::shared_ptr<const AddressSpace> space_of(std::vector<Node> nodes, std::uint32_t version = 1) {
  return std::make_shared<AddressSpace>(std::move(nodes), version);
}

Snapshot snapshot_of(const std::shared_ptr<const AddressSpace>& s, std::vector<Value> v) {
  return Snapshot{s, std::move(v), 1};
}

// The tree is written straight to text (the index once per tree, the values per request); nlohmann, a
// JSON library no one here wrote, must read it and write it back to the same bytes — its key order, its
// escapes, its layout of numbers (1000000000.0, 0.001, 1e-05, 1.5e+20, -0.0) — for awkward numbers,
// strings and every kind of range.
TEST(OscQuery, TheTreeIsTheBytesNlohmannWrites) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Node> nodes = {node("/n/big", "ff", {{-1e9, 1e9}, {1e21, 1.5e300}}),
                             node("/n/small", "fff", {{1e-5, 0.001}, {-4.9e-324, 2.2250738585072014e-308}, {0.1, 0.3}}),
                             node("/n/int", "ih", {{-2147483648.0, 2147483647.0}, {-1e15, 1e15}}),
                             node("/n/open", "ff", {{-inf, 15.848931924611133}, {0, inf}}, "dB"),
                             node("/n/none", "f", {{-inf, inf}}),
                             node("/n/truth", "T", {{0, 1}}),
                             node("/n/text \"quoted\" \\ \t\x01 é", "s", {}, "m/s"),
                             node("/n/w", "fs", {{1, 2}}, "", Access::write)};
  Node curve = node("/mapping/0/curve", "s");
  curve.action = Action::mapping_curve;
  nodes.push_back(curve);
  auto s = space_of(std::move(nodes));
  const QueryTree tree(s);
  const auto snap = snapshot_of(
      s, {{{123456789012.0, -0.0}, ""}, {{1e-7, 5e-324, 0.30000000000000004}, ""}, {{-7, 1e15}, ""},
          {{15.848931924611133, 1e16}, ""}, {{100}, ""}, {{1}, ""}, {{}, "a \"b\"\n"}, {}, {{}, "linear"}});
  const std::string text = tree.json("/", snap);
  EXPECT_EQ(Json::parse(text).dump(), text);
  // and each node's attributes are what put() gives through nlohmann (the answers to ?ATTRIBUTE)
  const Json j = Json::parse(text);
  for (const auto& n : s->nodes()) {
    Json at = j;
    for (std::size_t k = 1, e; k < n.address.size(); k = e + 1) {
      e = std::min(n.address.find('/', k), n.address.size());
      at = Json(at["CONTENTS"][n.address.substr(k, e - k)]);
    }
    for (const char* name : {"TYPE", "ACCESS", "VALUE", "RANGE", "CLIPMODE", "UNIT", "DESCRIPTION"}) {
      std::string body;
      const int status = tree.attribute(n.address, name, snap, body);
      if (status == 204) {
        EXPECT_FALSE(at.contains(name)) << n.address << " " << name;
        continue;
      }
      ASSERT_EQ(status, 200) << n.address << " " << name;
      EXPECT_EQ(Json::parse(body)[name].dump(), at[name].dump()) << n.address << " " << name;
    }
  }
}

TEST(OscQuery, TreeOfContainersAndNodes) {
  auto s = space_of({node("/b/x", "f", {{0, 1}}, "Hz"), node("/a", "i", {{-3, 7}}), node("/b/x/y", "fff"),
                     node("/b/go", "", {}, "", Access::write)});
  const QueryTree tree(s);
  const auto snap = snapshot_of(s, {{{0.25}, ""}, {{5}, ""}, {{1, 2, 3}, ""}, {}});
  const Json j = Json::parse(tree.json("/", snap));
  EXPECT_EQ(j["FULL_PATH"], "/");
  EXPECT_EQ(j["ACCESS"], 0);
  // children sorted by name, a container made for /b, and /b/x both a node and a container
  std::vector<std::string> top;
  for (const auto& [k, v] : j["CONTENTS"].items()) top.push_back(k);
  EXPECT_EQ(top, (std::vector<std::string>{"a", "b"}));
  const Json& b = j["CONTENTS"]["b"];
  EXPECT_EQ(b["FULL_PATH"], "/b");
  EXPECT_FALSE(b.contains("TYPE"));
  const Json& x = b["CONTENTS"]["x"];
  EXPECT_EQ(x["TYPE"], "f");
  EXPECT_EQ(x["ACCESS"], 3);
  EXPECT_EQ(x["VALUE"], Json::parse("[0.25]"));
  EXPECT_EQ(x["RANGE"], Json::parse(R"([{"MIN":0.0,"MAX":1.0}])"));
  EXPECT_EQ(x["CLIPMODE"], Json::parse(R"(["both"])"));
  EXPECT_EQ(x["UNIT"], Json::parse(R"(["Hz"])"));
  EXPECT_EQ(x["DESCRIPTION"], "the node /b/x");
  EXPECT_EQ(x["CONTENTS"]["y"]["VALUE"], Json::parse("[1.0,2.0,3.0]"));
  EXPECT_FALSE(x["CONTENTS"]["y"].contains("RANGE"));  // no ranges: none written
  // an integer's range and value as integers
  EXPECT_EQ(j["CONTENTS"]["a"]["VALUE"], Json::parse("[5]"));
  EXPECT_EQ(j["CONTENTS"]["a"]["RANGE"], Json::parse(R"([{"MIN":-3,"MAX":7}])"));
  // a command with no arguments: no TYPE, no VALUE, write only
  const Json& go = b["CONTENTS"]["go"];
  EXPECT_FALSE(go.contains("TYPE"));
  EXPECT_FALSE(go.contains("VALUE"));
  EXPECT_EQ(go["ACCESS"], 2);
  // keys in the fixed order
  std::vector<std::string> keys;
  for (const auto& [k, v] : x.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"FULL_PATH", "TYPE", "ACCESS", "VALUE", "RANGE", "CLIPMODE", "UNIT",
                                            "DESCRIPTION", "CONTENTS"}));
  // a subtree, trailing parts and unknown paths
  EXPECT_EQ(Json::parse(tree.json("/b/x/y", snap))["FULL_PATH"], "/b/x/y");
  EXPECT_TRUE(tree.json("/b/z", snap).empty());
  EXPECT_TRUE(tree.json("/b/x/y/z", snap).empty());
  EXPECT_TRUE(tree.contains("/b"));
  EXPECT_FALSE(tree.contains("b"));
}

TEST(OscQuery, SameTreeSameBytes) {
  std::vector<Node> nodes;
  for (int i = 99; i >= 0; --i) nodes.push_back(node("/n" + std::to_string(i) + "/v", "f", {{0, 1}}));
  auto s1 = space_of(nodes), s2 = space_of(nodes);
  std::vector<Value> v(100, Value{{0.5}, ""});
  EXPECT_EQ(QueryTree(s1).json("/", snapshot_of(s1, v)), QueryTree(s2).json("/", snapshot_of(s2, v)));
  // values of another tree are not used for this one
  const Json j = Json::parse(QueryTree(s1).json("/", snapshot_of(s2, v)));
  EXPECT_FALSE(j["CONTENTS"]["n3"]["CONTENTS"]["v"].contains("VALUE"));
}

TEST(OscQuery, Attributes) {
  auto s = space_of({node("/a/f", "f", {{1, std::numeric_limits<double>::infinity()}}), node("/a/t", "T", {{0, 1}}),
                     node("/a/s", "s")});
  const QueryTree tree(s);
  const auto snap = snapshot_of(s, {{{2}, ""}, {{1}, ""}, {{}, "hello"}});
  std::string out;
  EXPECT_EQ(tree.attribute("/a/f", "VALUE", snap, out), 200);
  EXPECT_EQ(out, R"({"VALUE":[2.0]})");
  EXPECT_EQ(tree.attribute("/a/f", "RANGE", snap, out), 200);
  EXPECT_EQ(out, R"({"RANGE":[{"MIN":1.0}]})");  // an infinite end left out
  EXPECT_EQ(tree.attribute("/a/t", "VALUE", snap, out), 200);
  EXPECT_EQ(out, R"({"VALUE":[true]})");
  EXPECT_EQ(tree.attribute("/a/s", "VALUE", snap, out), 200);
  EXPECT_EQ(out, R"({"VALUE":["hello"]})");
  EXPECT_EQ(tree.attribute("/a/s", "UNIT", snap, out), 204);
  EXPECT_EQ(tree.attribute("/a", "VALUE", snap, out), 204);
  EXPECT_EQ(tree.attribute("/a", "ACCESS", snap, out), 200);
  EXPECT_EQ(out, R"({"ACCESS":0})");
  EXPECT_EQ(tree.attribute("/a", "CONTENTS", snap, out), 200);
  EXPECT_EQ(Json::parse(out)["CONTENTS"].size(), 3u);
  EXPECT_EQ(tree.attribute("/a/f", "COLOUR", snap, out), 400);
  EXPECT_NE(out.find("COLOUR"), std::string::npos);
  EXPECT_EQ(tree.attribute("/b", "VALUE", snap, out), 404);
  EXPECT_EQ(Json::parse(out)["PATH"], "/b");
}

TEST(OscQuery, DiffNamesTheTopmostPaths) {
  auto before = space_of({node("/scene/ball/pose", "f"), node("/scene/ball/spin/speed", "f"),
                          node("/voice/hum/frequency", "f"), node("/voice/tone/frequency", "f", {{1, 20000}})});
  auto after =
      space_of({node("/scene/ball/pose", "f"), node("/scene/ball/spin/speed", "f"), node("/scene/bell/pose", "f"),
                node("/scene/bell/spin/speed", "f"), node("/voice/tone/frequency", "f", {{1, 10000}})});
  const auto d = diff(*before, *after);
  std::vector<std::string> got;
  for (const auto& c : d) got.push_back(notification(c));
  EXPECT_EQ(got, (std::vector<std::string>{R"({"COMMAND":"PATH_REMOVED","DATA":"/voice/hum"})",
                                           R"({"COMMAND":"PATH_ADDED","DATA":"/scene/bell"})",
                                           R"({"COMMAND":"PATH_CHANGED","DATA":"/voice/tone/frequency"})"}));
  EXPECT_TRUE(diff(*before, *before).empty());
}

TEST(OscQuery, ValueMessageDecodedByLiblo) {
  Node n = node("/m/v", "fiTs");
  const std::string bytes = value_message(n, Value{{0.5, 7, 1}, "text"});
  int result = 0;
  lo_message m = lo_message_deserialise(const_cast<char*>(bytes.data()), bytes.size(), &result);
  ASSERT_NE(m, nullptr) << result;
  EXPECT_EQ(bytes.substr(0, 8), std::string("/m/v\0\0\0\0", 8));
  EXPECT_STREQ(lo_message_get_types(m), "fiTs");
  lo_arg** a = lo_message_get_argv(m);
  EXPECT_EQ(a[0]->f, 0.5f);
  EXPECT_EQ(a[1]->i, 7);
  EXPECT_STREQ(&a[3]->s, "text");
  lo_message_free(m);
}

TEST(OscQuery, HostInfo) {
  const Json j = Json::parse(host_info_json({"versor: x", "127.0.0.1", 57130}));
  EXPECT_EQ(j["NAME"], "versor: x");
  EXPECT_EQ(j["OSC_PORT"], 57130);
  EXPECT_EQ(j["OSC_TRANSPORT"], "UDP");
  EXPECT_EQ(j["EXTENSIONS"]["LISTEN"], true);
  EXPECT_EQ(j["EXTENSIONS"]["PATH_RENAMED"], false);
  EXPECT_TRUE(is_attribute("VALUE"));
  EXPECT_FALSE(is_attribute("HOST_INFO"));
}

}  // namespace
