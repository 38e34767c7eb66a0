#include "app/command_line.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace auvsim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(CommandLine, RunWithOverridesSeedAndSwitches) {
  const CommandLine cl = ParseCommandLine({"run", "w.yaml", "--set", "vehicle.initial.u=1.2",
                                           "--seed", "7", "--out", "o", "--no-render", "--quiet"});
  EXPECT_EQ(cl.command, "run");
  EXPECT_THAT(cl.positional, ElementsAre("w.yaml"));
  EXPECT_THAT(cl.overrides, ElementsAre("vehicle.initial.u=1.2", "noise.seed=7"));
  EXPECT_EQ(cl.out.value(), "o");
  EXPECT_TRUE(cl.no_render);
  EXPECT_TRUE(cl.quiet);
}

TEST(CommandLine, MistakesAreUsageErrorsThatSayWhat) {
  auto message = [](std::vector<std::string> args) {
    try {
      ParseCommandLine(args);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message({}), HasSubstr("missing command"));
  EXPECT_THAT(message({"fly", "w.yaml"}), HasSubstr("unknown command 'fly'"));
  EXPECT_THAT(message({"run"}), HasSubstr("expected one world file, got 0"));
  EXPECT_THAT(message({"run", "w.yaml", "--set", "noequals"}), HasSubstr("expected KEY=VALUE"));
  EXPECT_THAT(message({"run", "w.yaml", "--seed", "x"}), HasSubstr("--seed: expected a number"));
  EXPECT_THAT(message({"run", "w.yaml", "--fps", "-3"}), HasSubstr("expected a positive number"));
  EXPECT_THAT(message({"run", "w.yaml", "--frobnicate"}), HasSubstr("unknown option"));
  EXPECT_THAT(message({"run", "w.yaml", "--out"}), HasSubstr("--out: missing value"));
  EXPECT_THAT(message({"train-gp", "w.yaml"}), HasSubstr("--out FILE is required"));
  EXPECT_THAT(message({"plot"}), HasSubstr("at least one run directory"));
}

}  // namespace
}  // namespace auvsim
