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

TEST(CommandLine, SweepCommandsAndTheirOptions) {
  const CommandLine run = ParseCommandLine({"sweep", "s.yaml", "--out", "d", "-j", "3"});
  EXPECT_THAT(run.positional, ElementsAre("s.yaml"));
  EXPECT_EQ(run.jobs.value(), 3);
  EXPECT_EQ(run.executor, "local");
  const CommandLine slurm = ParseCommandLine(
      {"sweep",        "s.yaml", "--out",          "d",        "--executor",   "slurm",
       "--partition",  "cpu",    "--account",      "a",        "--time",       "1:00:00",
       "--qos",        "q",      "--sbatch-arg",   "--mem=1G", "--sbatch-arg", "--exclusive",
       "--chunk-size", "20",     "--max-parallel", "8",        "--dry-run"});
  EXPECT_EQ(slurm.executor, "slurm");
  EXPECT_EQ(slurm.slurm.partition.value(), "cpu");
  EXPECT_EQ(slurm.slurm.time.value(), "1:00:00");
  EXPECT_THAT(slurm.slurm.sbatch_args, ElementsAre("--mem=1G", "--exclusive"));
  EXPECT_EQ(slurm.slurm.chunk_size.value(), 20);
  EXPECT_EQ(slurm.slurm.max_parallel.value(), 8);
  EXPECT_TRUE(slurm.slurm.dry_run);
  const CommandLine report = ParseCommandLine({"sweep", "report", "d", "--by", "controller.kind"});
  EXPECT_THAT(report.positional, ElementsAre("report", "d"));
  EXPECT_EQ(report.by.value(), "controller.kind");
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
  EXPECT_THAT(message({"sweep", "s.yaml"}), HasSubstr("sweep: --out DIR is required"));
  EXPECT_THAT(message({"sweep", "status"}), HasSubstr("expected one sweep folder, got 0"));
  EXPECT_THAT(message({"sweep", "s.yaml", "--out", "d", "-j", "0"}), HasSubstr("at least 1"));
  EXPECT_THAT(message({"sweep", "s.yaml", "--out", "d", "--executor", "pbs"}),
              HasSubstr("expected local or slurm"));
  EXPECT_THAT(message({"sweep", "run-chunk", "d"}), HasSubstr("--chunk K and --chunk-size S"));
  EXPECT_THAT(message({"plot"}), HasSubstr("at least one run directory"));
}

}  // namespace
}  // namespace auvsim
