// The `auvsim` binary as a user meets it: exit codes, files written or not, determinism,
// interruption and faults during a run.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/auvsim_cli.h"
#include "tests/support/run_fixture.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;
using testing::FreshTestDir;
using ::testing::HasSubstr;
using testing::ReadAll;
using testing::RunAuvsim;
using testing::SpawnAuvsim;
using testing::WaitForExit;

fs::path WriteWorld(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

// tests/app/data/noisy_turn.yaml, 20 s long.
const std::string kTurn =
    testing::SourceFileText("tests/app/data/noisy_turn.yaml") + "mission: {duration: 20}\n";

TEST(CliEndToEnd, SameWorldAndSeedGiveBitIdenticalTrajectories) {
  const fs::path dir = FreshTestDir();
  const fs::path world = WriteWorld(dir, "turn", kTurn);
  ASSERT_EQ(RunAuvsim({"run", world, "--out", dir / "a", "--no-render", "--quiet"}, dir / "a.log"),
            0);
  ASSERT_EQ(RunAuvsim({"run", world, "--out", dir / "b", "--no-render", "--quiet"}, dir / "b.log"),
            0);
  ASSERT_EQ(RunAuvsim({"run", world, "--out", dir / "c", "--no-render", "--quiet", "--seed", "4"},
                      dir / "c.log"),
            0);
  const std::string a = ReadAll(dir / "a" / "trajectory.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, ReadAll(dir / "b" / "trajectory.csv"));
  EXPECT_NE(a, ReadAll(dir / "c" / "trajectory.csv"));
  // The resolved world repeats the run exactly.
  ASSERT_EQ(RunAuvsim({"run", dir / "a" / "world.resolved.yaml", "--out", dir / "d", "--no-render",
                       "--quiet"},
                      dir / "d.log"),
            0);
  EXPECT_EQ(a, ReadAll(dir / "d" / "trajectory.csv"));
  fs::remove_all(dir);
}

TEST(CliEndToEnd, BadWorldExitsTwoAndWritesNothing) {
  const fs::path dir = FreshTestDir();
  const fs::path world = WriteWorld(dir, "bad", "mission: {duration: -5}\n");
  const fs::path out = dir / "out";
  EXPECT_EQ(RunAuvsim({"run", world, "--out", out, "--no-render"}, dir / "log"), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_THAT(ReadAll(dir / "log"), HasSubstr("bad.yaml:1:"));
  EXPECT_THAT(ReadAll(dir / "log"), HasSubstr("mission.duration"));
  EXPECT_EQ(RunAuvsim({"run", world, "--set", "mission.duration=5", "--out", out, "--no-render",
                       "--quiet"},
                      dir / "log2"),
            0);
  EXPECT_EQ(RunAuvsim({"check", world}, dir / "log3"), 2);
  EXPECT_EQ(RunAuvsim({"frobnicate"}, dir / "log4"), 2);
  fs::remove_all(dir);
}

TEST(CliEndToEnd, FailedExpectationExitsOne) {
  const fs::path dir = FreshTestDir();
  const fs::path world = WriteWorld(dir, "turn", std::string(kTurn) + R"(
expect:
  states: [{variable: u, stat: mean, from: 10, min: 3.0}]
)");
  EXPECT_EQ(RunAuvsim({"run", world, "--out", dir / "o", "--no-render", "--quiet"}, dir / "log"),
            1);
  const auto metrics = nlohmann::json::parse(ReadAll(dir / "o" / "metrics.json"));
  EXPECT_FALSE(metrics["expectations"].begin().value()["ok"].get<bool>());
  EXPECT_THAT(ReadAll(dir / "o" / "run.log"), HasSubstr("expectation failed"));
  fs::remove_all(dir);
}

// `auvsim report RUNDIR` rewrites the page from the folder alone; a folder whose metrics.json
// is gone is bad input (exit 2, the file named), and no page is left behind.
TEST(CliEndToEnd, ReportRewritesThePageAndRejectsAFolderWithoutMetrics) {
  const fs::path dir = FreshTestDir();
  const fs::path world = WriteWorld(dir, "turn", kTurn);
  ASSERT_EQ(RunAuvsim({"run", world, "--out", dir / "o", "--no-render", "--quiet"}, dir / "log"),
            0);
  EXPECT_FALSE(fs::exists(dir / "o" / "report.html"));  // --no-render: no page either
  EXPECT_EQ(RunAuvsim({"report", dir / "o", "--quiet"}, dir / "log"), 0);
  EXPECT_THAT(ReadAll(dir / "o" / "report.html"), HasSubstr("<td class=\"pass\">"));
  fs::remove(dir / "o" / "report.html");
  fs::remove(dir / "o" / "metrics.json");
  EXPECT_EQ(RunAuvsim({"report", dir / "o"}, dir / "log"), 2);
  EXPECT_THAT(ReadAll(dir / "log"), HasSubstr("metrics.json: missing"));
  EXPECT_FALSE(fs::exists(dir / "o" / "report.html"));
  fs::remove_all(dir);
}

TEST(CliEndToEnd, InterruptLeavesValidFilesMarkedIncomplete) {
  const fs::path dir = FreshTestDir();
  // Long enough that the signal lands mid-run (~1000x real time: minutes of sim per second).
  const fs::path world = WriteWorld(dir, "long", std::string(kTurn) + "\nphysics: {rate: 2000}\n");
  const fs::path out = dir / "o";
  const pid_t pid = SpawnAuvsim(
      {"run", world, "--set", "mission.duration=100000", "--out", out, "--no-render", "--quiet"},
      dir / "log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!fs::exists(out / "world.resolved.yaml") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  EXPECT_EQ(WaitForExit(pid), 130);
  const auto metrics = nlohmann::json::parse(ReadAll(out / "metrics.json"));
  EXPECT_FALSE(metrics["completed"].get<bool>());
  EXPECT_EQ(metrics["stop_reason"], "interrupted");
  const std::string csv = ReadAll(out / "trajectory.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');  // whole rows only
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 2);
  EXPECT_FALSE(fs::exists(out / "trajectory.csv.partial"));
  fs::remove_all(dir);
}

TEST(CliEndToEnd, DivergingPlantIsAFaultWithTimeAndState) {
  const fs::path dir = FreshTestDir();
  // A positive axial drag coefficient feeds energy in: u blows up to infinity in finite time.
  const fs::path world = WriteWorld(dir, "diverge", std::string(kTurn) + R"(
physics: {rate: 200}
)");
  const fs::path out = dir / "o";
  EXPECT_EQ(RunAuvsim({"run", world, "--set", "vehicle.coefficients.Xuu=1.0e6", "--out", out,
                       "--no-render", "--quiet"},
                      dir / "log"),
            3);
  const auto metrics = nlohmann::json::parse(ReadAll(out / "metrics.json"));
  EXPECT_FALSE(metrics["completed"].get<bool>());
  EXPECT_EQ(metrics["stop_reason"], "fault");
  EXPECT_THAT(metrics["fault"]["what"].get<std::string>(), HasSubstr("non-finite vehicle state"));
  EXPECT_LT(metrics["fault"]["t"].get<double>(), 20.0);
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
  EXPECT_THAT(ReadAll(out / "run.log"), HasSubstr("fault"));
  fs::remove_all(dir);
}

TEST(CliEndToEnd, UnwritableOutputIsAClearErrorBeforeSimulating) {
  const fs::path dir = FreshTestDir();
  const fs::path world = WriteWorld(dir, "turn", kTurn);
  std::ofstream(dir / "file") << "x";
  EXPECT_EQ(RunAuvsim({"run", world, "--out", dir / "file" / "sub", "--no-render"}, dir / "log"),
            2);
  EXPECT_THAT(ReadAll(dir / "log"), HasSubstr("cannot create output folder"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvsim
