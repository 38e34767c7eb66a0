// The sweep file reader: every key, and every mistake a user can make with its location.

#include "sweep/sweep_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/spec/yaml_parse.h"

namespace auvsim {
namespace {

using ::testing::HasSubstr;

SweepSpec Read(const std::string& text) { return ReadSweepString(text, "s.yaml", "/base"); }

std::string ErrorOf(const std::string& text) {
  try {
    Read(text);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepFile, ReadsEverySection) {
  const SweepSpec s = Read(R"(world: w/x.yaml
seed: 9
replicates: 2
render: true
set: {mission.duration: 5}
grid:
  a: [1, 2]
zip:
  b: [x, 'y z']
  c: [[1, 2], {k: v}]
random:
  samples: 3
  draw:
    d: {uniform: [0, 1]}
    e: {normal: {mean: 1, std: 0.5, min: 0, max: 2}}
    f: {choice: [mpc, gp_mpc]}
)");
  EXPECT_EQ(s.world, std::filesystem::path("/base/w/x.yaml"));
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.replicates, 2);
  EXPECT_TRUE(s.render);
  ASSERT_EQ(s.set.size(), 1u);
  EXPECT_EQ(s.set[0].key, "mission.duration");
  EXPECT_EQ(s.set[0].values[0].yaml, "5");
  ASSERT_EQ(s.grid.size(), 1u);
  EXPECT_EQ(s.grid[0].values.size(), 2u);
  ASSERT_EQ(s.zip.size(), 2u);
  EXPECT_EQ(s.zip[0].values[1].yaml, "'y z'");
  EXPECT_EQ(s.zip[1].values[0].yaml, "[1, 2]");
  EXPECT_EQ(s.zip[1].values[1].yaml, "{k: v}");
  EXPECT_EQ(s.samples, 3);
  ASSERT_EQ(s.draws.size(), 3u);
  EXPECT_EQ(s.draws[0].kind, SweepDraw::Kind::kUniform);
  EXPECT_EQ(s.draws[1].kind, SweepDraw::Kind::kNormal);
  EXPECT_EQ(*s.draws[1].max, 2.0);
  EXPECT_EQ(s.draws[2].choices[1].yaml, "gp_mpc");
  EXPECT_EQ(s.grid[0].location.line, 7);
  EXPECT_EQ(s.grid[0].location.column, 3);
}

TEST(SweepFile, ValuesRoundTripAsYaml) {
  // Text that would change meaning unquoted (a comma, a colon, a shell metacharacter, a
  // quote) is single-quoted; what parses back is the value as written.
  for (const std::string value :
       {"'a, b'", "\"x: y\"", "'it''s'", "\"$(touch pwned); rm -rf /\"", "[1, -2.5, .inf]",
        "{a: [1, 2], 'b c': d}", "null", "true", "'1.5'"}) {
    const ConfigNode original = ParseYaml(value, {"t"});
    const std::string yaml = NodeToYaml(original);
    const ConfigNode back = ParseYaml(yaml, {"t"});
    EXPECT_EQ(NodeToYaml(back), yaml) << value;
    if (original.IsScalar()) {
      EXPECT_EQ(back.text, original.text) << value;
      EXPECT_EQ(back.quoted, original.quoted || yaml.front() == '\'') << value;
    }
  }
}

TEST(SweepFile, RejectsBadFilesWithTheirLocation) {
  struct Case {
    std::string text, where, message;
  };
  const std::vector<Case> cases = {
      {"world: w.yaml\ngird: {a: [1]}\n", "s.yaml:2:1", "unknown key 'gird'"},
      {"world: w.yaml\ngird: {a: [1]}\n", "s.yaml:2:1", "did you mean 'grid'"},
      {"seed: 1\n", "s.yaml:1:1", "world: expected the base world file"},
      {"world: w.yaml\ngrid:\n  a: []\n", "s.yaml:3:6", "grid.a: expected a non-empty list"},
      {"world: w.yaml\ngrid:\n  a: 3\n", "s.yaml:3:6", "grid.a: expected a list of values"},
      {"world: w.yaml\nzip:\n  a: [1, 2]\n  b: [1]\n", "s.yaml:4:3", "expected 2 values"},
      {"world: w.yaml\nrandom: {samples: 2, draw: {a: {uniform: [3, 1]}}}\n", "s.yaml:2:42",
       "expected low < high"},
      {"world: w.yaml\nrandom: {samples: 2, draw: {a: {normal: {mean: 0, std: -1}}}}\n",
       "s.yaml:2:56", "std: expected a positive number"},
      {"world: w.yaml\nrandom: {samples: 2, draw: {a: {gauss: 1}}}\n", "s.yaml:2:33",
       "unknown key 'gauss'"},
      {"world: w.yaml\nrandom: {samples: 0, draw: {a: {uniform: [0, 1]}}}\n", "s.yaml:2:19",
       "random.samples"},
      {"world: w.yaml\nrandom: {samples: 2, draw: {a: {choice: []}}}\n", "s.yaml:2:41",
       "a non-empty list"},
      {"world: w.yaml\nreplicates: 0\n", "s.yaml:2:13", "replicates"},
      {"world: w.yaml\nset: {a: 1}\ngrid: {a: [1, 2]}\n", "s.yaml:3:8",
       "a: expected each override key once"},
      {"world: w.yaml\nreplicates: 2\nset: {noise.seed: 3}\n", "s.yaml:2:1",
       "noise.seed: expected each override key once"},
      {"world: w.yaml\nrender: yes\n", "s.yaml:2:9", "render"},
      {"[1, 2]\n", "s.yaml:1:1", "expected a map of sweep keys"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(c.text);
    EXPECT_THAT(error, HasSubstr(c.where)) << c.text;
    EXPECT_THAT(error, HasSubstr(c.message)) << c.text;
  }
}

}  // namespace
}  // namespace auvsim
