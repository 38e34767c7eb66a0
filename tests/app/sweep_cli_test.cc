// `auvsim sweep` as a user meets it: bad sweep files write nothing, runs do not depend on the
// executor's order or parallelism, values never reach a shell, Ctrl-C then resume completes
// every run, a locked run is left alone, status and report read the folder.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sweep/sweep_dir.h"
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

// auvsim run in `dir`, its output into dir/log.
int Auvsim(const std::vector<std::string>& args, const fs::path& dir, const std::string& log) {
  return RunAuvsim(args, dir / log, dir);
}

// tests/app/data/noisy_turn.yaml, 4 s long.
const std::string kTurn =
    testing::SourceFileText("tests/app/data/noisy_turn.yaml") + "mission: {duration: 4}\n";

fs::path Write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

// 2 currents x 3 replicates.
const char* kSweep = R"(world: turn.yaml
seed: 4
replicates: 3
grid:
  environment.current.velocity: [[0.1, 0, 0], [0, 0.2, 0]]
)";

std::vector<std::string> RunIds(const fs::path& sweep_dir) {
  std::vector<std::string> ids;
  for (const auto& entry : fs::directory_iterator(sweep_dir / "runs")) {
    if (entry.is_directory()) ids.push_back(entry.path().filename().string());
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

TEST(SweepCli, BadSweepFilesExitTwoAndWriteNothing) {
  const fs::path dir = FreshTestDir();
  Write(dir / "turn.yaml", kTurn);
  struct Case {
    std::string text, where;
  };
  const std::vector<Case> cases = {
      {"world: turn.yaml\ngrid: {mission.duration: [1]}\nrandum: {}\n", "bad.yaml:3:1"},
      {"world: turn.yaml\ngrid: {mission.duration: []}\n", "bad.yaml:2:26"},
      {"world: turn.yaml\ngrid: {vehicle.initial.speed: [1, 2]}\n", "bad.yaml:2:8"},
      {"world: turn.yaml\nrandom: {samples: 20, draw: {noise.measurement_variance: "
       "{uniform: [-1, 1]}}}\n",
       "bad.yaml:2:30"},
  };
  for (const Case& c : cases) {
    Write(dir / "bad.yaml", c.text);
    EXPECT_EQ(Auvsim({"sweep", "bad.yaml", "--out", "out"}, dir, "log"), 2) << c.text;
    EXPECT_FALSE(fs::exists(dir / "out")) << c.text;
    EXPECT_THAT(ReadAll(dir / "log"), HasSubstr(c.where)) << c.text;
  }
  EXPECT_EQ(Auvsim({"sweep", "status", "nowhere"}, dir, "log"), 2);
  EXPECT_THAT(ReadAll(dir / "log"), HasSubstr("not a sweep folder"));
  fs::remove_all(dir);
}

TEST(SweepCli, RunsDoNotDependOnTheExecutorsOrderOrParallelism) {
  const fs::path dir = FreshTestDir();
  Write(dir / "turn.yaml", kTurn);
  Write(dir / "s.yaml", kSweep);
  ASSERT_EQ(Auvsim({"sweep", "s.yaml", "--out", "parallel", "-j", "3", "--quiet"}, dir, "p.log"), 0)
      << ReadAll(dir / "p.log");
  ASSERT_EQ(Auvsim({"sweep", "s.yaml", "--out", "serial", "-j", "1", "--quiet"}, dir, "s.log"), 0);
  const std::vector<std::string> ids = RunIds(dir / "parallel");
  ASSERT_EQ(ids.size(), 6u);
  EXPECT_EQ(ReadAll(dir / "parallel/manifest.csv"), ReadAll(dir / "serial/manifest.csv"));
  for (const std::string& id : ids) {
    const std::string a = ReadAll(dir / "parallel/runs" / id / "trajectory.csv");
    EXPECT_GT(a.size(), 1000u);
    EXPECT_EQ(a, ReadAll(dir / "serial/runs" / id / "trajectory.csv")) << id;
  }
  // Replicates differ (their seeds do), and a run equals `auvsim run` with the manifest's values.
  EXPECT_NE(ReadAll(dir / "parallel/runs/0000/trajectory.csv"),
            ReadAll(dir / "parallel/runs/0001/trajectory.csv"));
  const std::string manifest = ReadAll(dir / "parallel/manifest.csv");
  const std::string row = manifest.substr(manifest.find("\n0004,") + 6);
  const std::string seed = row.substr(row.rfind(',', row.find('\n')) + 1,
                                      row.find('\n') - row.rfind(',', row.find('\n')) - 1);
  ASSERT_EQ(Auvsim({"run", "turn.yaml", "--out", "single", "--no-render", "--quiet", "--set",
                    "environment.current.velocity=[0, 0.2, 0]", "--set", "noise.seed=" + seed},
                   dir, "r.log"),
            0);
  EXPECT_EQ(ReadAll(dir / "single/trajectory.csv"),
            ReadAll(dir / "parallel/runs/0004/trajectory.csv"));
  // Sweeping again into the same folder finds everything done; another sweep file is refused.
  ASSERT_EQ(Auvsim({"sweep", "s.yaml", "--out", "parallel"}, dir, "again.log"), 0);
  EXPECT_THAT(ReadAll(dir / "again.log"), HasSubstr("6 done before, 0 succeeded"));
  Write(dir / "other.yaml", std::string(kSweep) + "set: {mission.duration: 3}\n");
  EXPECT_EQ(Auvsim({"sweep", "other.yaml", "--out", "parallel"}, dir, "other.log"), 2);
  EXPECT_THAT(ReadAll(dir / "other.log"), HasSubstr("holds a different sweep"));
  fs::remove_all(dir);
}

TEST(SweepCli, ValuesWithQuotesSemicolonsAndSubstitutionsAreData) {
  const fs::path dir = FreshTestDir();
  Write(dir / "turn.yaml", kTurn);
  const std::string name = "x'; touch pwned1; $(touch pwned2) `touch pwned3` \"q\" && touch pwned4";
  std::string quoted = "'";
  for (char c : name) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  quoted += "'";
  Write(dir / "s.yaml",
        "world: turn.yaml\nset: {mission.duration: 1}\ngrid:\n  name: [" + quoted + ", plain]\n");
  ASSERT_EQ(Auvsim({"sweep", "s.yaml", "--out", "out", "--quiet"}, dir, "log"), 0)
      << ReadAll(dir / "log");
  const auto metrics = nlohmann::json::parse(ReadAll(dir / "out/runs/0000/metrics.json"));
  EXPECT_EQ(metrics["world"], name);
  for (const char* marker : {"pwned1", "pwned2", "pwned3", "pwned4"}) {
    EXPECT_FALSE(fs::exists(dir / marker)) << marker;
    EXPECT_FALSE(fs::exists(dir / "out" / marker)) << marker;
    EXPECT_FALSE(fs::exists(dir / "out/runs/0000" / marker)) << marker;
  }
  fs::remove_all(dir);
}

TEST(SweepCli, InterruptThenResumeCompletesEveryRunOnce) {
  const fs::path dir = FreshTestDir();
  Write(dir / "turn.yaml", std::string(kTurn) + "physics: {rate: 2000}\n");
  Write(dir / "s.yaml", "world: turn.yaml\nreplicates: 6\nset: {mission.duration: 12}\n");
  const pid_t sweep =
      SpawnAuvsim({"sweep", "s.yaml", "--out", "out", "-j", "2"}, dir / "a.log", dir);
  // Stop once the first runs are under way (their folders appear when they start).
  for (int i = 0; i < 200 && !fs::exists(dir / "out/runs/0001/world.resolved.yaml"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(sweep, SIGINT);
  EXPECT_EQ(WaitForExit(sweep), 130) << ReadAll(dir / "a.log");
  EXPECT_THAT(ReadAll(dir / "a.log"), HasSubstr("interrupted"));
  ASSERT_EQ(Auvsim({"sweep", "status", "out"}, dir, "status.log"), 0);
  EXPECT_THAT(ReadAll(dir / "status.log"), ::testing::Not(HasSubstr(" 0 pending")));
  // The runs finished before the interrupt, with their commit marks' times.
  std::map<std::string, fs::file_time_type> done_before;
  for (const char* id : {"0000", "0001", "0002", "0003", "0004", "0005"}) {
    const fs::path metrics = dir / "out/runs" / id / "metrics.json";
    if (fs::exists(metrics) && ReadAll(metrics).find("\"interrupted\"") == std::string::npos) {
      done_before[id] = fs::last_write_time(metrics);
    }
  }
  EXPECT_LT(done_before.size(), 6u);

  {
    // A run held by another executor is left alone.
    const auto lock = RunLock::TryAcquire(dir / "out/runs/0005.lock");
    ASSERT_TRUE(lock);
    fs::remove(dir / "out/runs/0005/metrics.json");
    ASSERT_EQ(Auvsim({"sweep", "resume", "out", "-j", "2"}, dir, "b.log"), 0)
        << ReadAll(dir / "b.log");
    EXPECT_THAT(ReadAll(dir / "b.log"), HasSubstr("1 running elsewhere"));
    EXPECT_FALSE(fs::exists(dir / "out/runs/0005/metrics.json"));
    ASSERT_EQ(Auvsim({"sweep", "status", "out"}, dir, "status.log"), 0);
    EXPECT_THAT(ReadAll(dir / "status.log"), HasSubstr("5 succeeded, 0 failed, 1 running"));
  }
  ASSERT_EQ(Auvsim({"sweep", "resume", "out"}, dir, "c.log"), 0) << ReadAll(dir / "c.log");
  ASSERT_EQ(Auvsim({"sweep", "status", "out"}, dir, "status.log"), 0);
  EXPECT_THAT(ReadAll(dir / "status.log"),
              HasSubstr("6 succeeded, 0 failed, 0 running, 0 pending"));
  for (const auto& [id, time] : done_before) {
    if (id != "0005") {
      EXPECT_EQ(fs::last_write_time(dir / "out/runs" / id / "metrics.json"), time) << id;
    }
  }
  for (const std::string& id : RunIds(dir / "out")) {
    const auto m = nlohmann::json::parse(ReadAll(dir / "out/runs" / id / "metrics.json"));
    EXPECT_EQ(m["stop_reason"], "duration") << id;
  }
  fs::remove_all(dir);
}

int RunPageCheck(const fs::path& page, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* out = std::freopen(log.c_str(), "w", stdout);
    if (!out || dup2(fileno(out), 2) < 0) _exit(126);
    const std::string script = std::string(AUVSIM_SOURCE_DIR) + "/tests/support/check_page.py";
    execlp("python3", "python3", script.c_str(), page.c_str(), "--min-images", "2", nullptr);
    _exit(127);
  }
  return WaitForExit(pid);
}

TEST(SweepCli, ReportSummarisesTheRunsAndItsPageOpensInChromium) {
  const fs::path dir = FreshTestDir();
  Write(dir / "turn.yaml",
        std::string(kTurn) + "expect:\n  states: [{variable: u, stat: mean, from: 1, min: 0}]\n");
  // Half the runs ask for a mean speed they cannot have.
  Write(dir / "s.yaml",
        "world: turn.yaml\nreplicates: 2\nset: {mission.duration: 3}\n"
        "grid:\n  expect.states[0].min: [0, 5]\n  environment.current.velocity[1]: [0, 0.1]\n");
  ASSERT_EQ(Auvsim({"sweep", "s.yaml", "--out", "out", "--quiet"}, dir, "run.log"), 1)
      << ReadAll(dir / "run.log");
  EXPECT_EQ(Auvsim({"sweep", "report", "out", "--by", "no.such.key"}, dir, "bad.log"), 2);
  EXPECT_THAT(ReadAll(dir / "bad.log"), HasSubstr("no column 'no.such.key'"));
  EXPECT_FALSE(fs::exists(dir / "out/results.csv"));
  ASSERT_EQ(Auvsim({"sweep", "report", "out", "--by", "expect.states[0].min"}, dir, "report.log"),
            0)
      << ReadAll(dir / "report.log");

  const std::string results = ReadAll(dir / "out/results.csv");
  EXPECT_EQ(std::count(results.begin(), results.end(), '\n'), 9);  // header + 8 runs
  EXPECT_THAT(results, HasSubstr("run,status,reason,mission.duration,expect.states[0].min,"
                                 "environment.current.velocity[1],noise.seed,world,"));
  EXPECT_THAT(results, HasSubstr("0000,succeeded,,3,0,0,"));
  EXPECT_THAT(results, HasSubstr("0004,failed,\"expectation: states[0]"));
  EXPECT_THAT(results, HasSubstr("tracking_error_m.window_start_s"));

  const auto summary = nlohmann::json::parse(ReadAll(dir / "out/summary.json"));
  EXPECT_EQ(summary["runs"], 8);
  EXPECT_EQ(summary["succeeded"], 4);
  EXPECT_EQ(summary["failed"], 4);
  EXPECT_DOUBLE_EQ(summary["success_rate"]["value"].get<double>(), 0.5);
  EXPECT_NEAR(summary["success_rate"]["wilson95"][0].get<double>(), 0.2152, 1e-3);
  EXPECT_NEAR(summary["success_rate"]["wilson95"][1].get<double>(), 0.7848, 1e-3);
  ASSERT_EQ(summary["by"]["groups"].size(), 2u);
  EXPECT_EQ(summary["by"]["groups"][0]["value"], "0");
  EXPECT_EQ(summary["by"]["groups"][0]["succeeded"], 4);
  EXPECT_EQ(summary["by"]["groups"][1]["failed"], 4);
  EXPECT_TRUE(fs::exists(dir / "out/plots/success_vs_expect_states_0__min.png"));
  EXPECT_TRUE(fs::exists(dir / "out/plots/paths_top_view.png"));

  const std::string page = ReadAll(dir / "out/report.html");
  EXPECT_THAT(page, HasSubstr("href=\"runs/0007\""));
  EXPECT_THAT(page, ::testing::Not(HasSubstr("http")));
  EXPECT_EQ(RunPageCheck(dir / "out/report.html", dir / "page.log"), 0)
      << ReadAll(dir / "page.log");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvsim
