// YAML text -> ConfigNode: locations, anchors, merge keys, duplicates, quoting.

#include <gtest/gtest.h>

#include "engine/spec/load_world.h"
#include "engine/spec/yaml_parse.h"

namespace auvsim {
namespace {

TEST(YamlParse, LocationsAreOneBased) {
  const ConfigNode root = ParseYaml("a: 1\nb:\n  c: [x, \"y\"]\n", {"f.yaml"});
  ASSERT_TRUE(root.IsMap());
  const ConfigEntry* b = root.Find("b");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->key_location.line, 2);
  EXPECT_EQ(b->key_location.column, 1);
  const ConfigEntry* c = b->value.Find("c");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->key_location.line, 3);
  EXPECT_EQ(c->key_location.column, 3);
  ASSERT_EQ(c->value.items.size(), 2u);
  EXPECT_EQ(c->value.items[1].location.column, 10);
  EXPECT_FALSE(c->value.items[0].quoted);
  EXPECT_TRUE(c->value.items[1].quoted);
}

TEST(YamlParse, NullValueIsLocatedAtItsKey) {
  const ConfigNode root = ParseYaml("a: 1\nempty:\nz: 2\n", {"f.yaml"});
  const ConfigEntry* empty = root.Find("empty");
  ASSERT_NE(empty, nullptr);
  EXPECT_TRUE(empty->value.IsNull());
  EXPECT_EQ(empty->value.location.line, 2);
}

TEST(YamlParse, MergeKeysExplicitKeysWinEarlierSourcesWin) {
  const ConfigNode root =
      ParseYaml("a: &a {x: 1, y: 2}\nb: &b {y: 3, z: 4}\nc:\n  <<: [*a, *b]\n  x: 9\n", {"f.yaml"});
  const ConfigNode& c = root.Find("c")->value;
  ASSERT_EQ(c.entries.size(), 3u);
  EXPECT_EQ(c.Find("x")->value.text, "9");
  EXPECT_EQ(c.Find("y")->value.text, "2");
  EXPECT_EQ(c.Find("z")->value.text, "4");
  EXPECT_EQ(c.Find("<<"), nullptr);
}

TEST(YamlParse, AnchorsAndMergeKeysWorkInAWorld) {
  const LoadedWorld w = LoadWorldString(
      "obstacles:\n"
      "  - ellipsoid: &rock {position: [20, 0, 5], radii: [2, 3, 4], motion: {stop: never}}\n"
      "  - ellipsoid: {<<: *rock, position: [40, 0, 5]}\n"
      "  - ellipsoid: *rock\n",
      "w.yaml");
  ASSERT_EQ(w.spec.obstacles.size(), 3u);
  const auto& merged = std::get<EllipsoidSpec>(w.spec.obstacles[1]);
  EXPECT_EQ(merged.position, Vec3(40, 0, 5));
  EXPECT_EQ(merged.radii, Vec3(2, 3, 4));
  EXPECT_EQ(merged.motion.stop, "never");
  EXPECT_EQ(std::get<EllipsoidSpec>(w.spec.obstacles[2]).position, Vec3(20, 0, 5));
}

TEST(YamlParse, DuplicateKeysAreRejected) {
  EXPECT_THROW(ParseYaml("a: 1\na: 2\n", {"f.yaml"}), SpecError);
}

TEST(YamlParse, QuotedMergeKeyIsAnOrdinaryKey) {
  const ConfigNode root = ParseYaml("\"<<\": 1\n", {"f.yaml"});
  ASSERT_NE(root.Find("<<"), nullptr);
}

TEST(YamlParse, MergeOfAScalarIsAnError) {
  try {
    ParseYaml("a:\n  <<: 5\n", {"f.yaml"});
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a map or a list of maps to merge, got 5"),
              std::string::npos)
        << e.what();
  }
}

TEST(YamlParse, AliasBombIsRefused) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 8; ++i) {  // 10^8 nodes once expanded
    const std::string name = std::to_string(i), previous = std::to_string(i - 1);
    text += "a" + name + ": &a" + name + " [";
    for (int k = 0; k < 10; ++k) {
      text += k ? ", *a" : "*a";
      text += previous;
    }
    text += "]\n";
  }
  EXPECT_THROW(ParseYaml(text, {"bomb.yaml"}), SpecError);
}

TEST(YamlParse, OffsetsShiftLocations) {
  const ConfigNode value = ParseYaml("[1, 2]", {"<command line>", 0, 10});
  EXPECT_EQ(value.location.line, 1);
  EXPECT_EQ(value.location.column, 11);
  EXPECT_EQ(value.items[1].location.column, 15);
}

}  // namespace
}  // namespace auvsim
