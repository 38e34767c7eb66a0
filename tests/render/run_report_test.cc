#include "render/run_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/record/run_schema.h"
#include "tests/support/run_fixture.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::ThrowsMessage;

std::string ReadAll(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// metrics.json as engine/record/metrics.cc writes it, with one expectation met and one not.
constexpr const char* kMetrics = R"({
  "world": "report_test", "controller": "mpc", "seed": 3, "completed": true,
  "stop_reason": "goal", "sim_time_s": 12.5, "steps": 1250, "collisions": 0,
  "min_clearance_m": 0.8125, "min_clearance": {"t": 7.25, "obstacle": 1, "x": 1, "y": 2, "z": 3},
  "collision_events": [], "goal_reached": true, "time_to_goal_s": null,
  "mpc": {"solves": 125, "solve_ms": {"median": 3.5}},
  "expectations": {
    "collisions": {"expected": "== 0", "actual": 0, "ok": true},
    "min_clearance_m": {"expected": ">= 1 & <2>", "actual": 0.8125, "ok": false}
  }
})";

fs::path MakeRunFolder() {
  const fs::path dir = testing::FreshTestDir();
  testing::WriteFile(dir / run_schema::kMetricsFile, kMetrics);
  testing::WriteFile(dir / run_schema::kLogFile, "t=0 start <run>\nt=12.5 goal reached\n");
  fs::create_directories(dir / "plots");
  testing::WriteFile(dir / "plots" / "states.png", "png bytes are not read");
  testing::WriteFile(dir / "plots" / "path_3d.png", "png bytes are not read");
  testing::WriteFile(dir / "plots" / "path_3d.svg", "svg is linked from nowhere");
  return dir;
}

TEST(RunReport, ShowsOutcomeExpectationsMetricsPlotsAndLog) {
  const fs::path dir = MakeRunFolder();
  const World world = testing::MakeTestWorld();
  const fs::path page = WriteRunReport(dir, world);
  EXPECT_EQ(page, dir / "report.html");
  const std::string html = ReadAll(page);

  EXPECT_THAT(html, HasSubstr("<td class=\"pass\">reached</td>"));
  EXPECT_THAT(html, HasSubstr("<td class=\"fail\">some failed</td>"));
  EXPECT_THAT(html, HasSubstr("<td>min_clearance_m</td><td>&gt;= 1 &amp; &lt;2&gt;</td>"
                              "<td class=\"num\">0.8125</td><td class=\"fail\">FAIL</td>"));
  EXPECT_THAT(html, HasSubstr("0.8125 m at t = 7.25 s"));
  // Nested controller figures flatten to dotted keys; nulls read as n/a.
  EXPECT_THAT(html, HasSubstr("<th>mpc.solve_ms.median</th><td class=\"num\">3.5</td>"));
  EXPECT_THAT(html, HasSubstr("<th>time_to_goal_s</th><td>n/a</td>"));
  // The world line comes from the spec: obstacles by kind, seabed.
  EXPECT_THAT(html, HasSubstr("1 cylinder 1 ellipsoid"));
  EXPECT_THAT(html, HasSubstr("seabed at 12 m"));
  // Plots in reading order (path_3d before states), PNG only; the log escaped.
  EXPECT_LT(html.find("plots/path_3d.png"), html.find("plots/states.png"));
  EXPECT_THAT(html, Not(HasSubstr("path_3d.svg")));
  EXPECT_THAT(html, HasSubstr("t=0 start &lt;run&gt;"));
  // No video and no frames in this folder: said, not a broken element.
  EXPECT_THAT(html, Not(HasSubstr("<video")));
  EXPECT_THAT(html, HasSubstr("No video or frames in this folder"));
}

TEST(RunReport, EmbedsTheVideoWhenThereIsOne) {
  const fs::path dir = MakeRunFolder();
  testing::WriteFile(dir / "video.mp4", "not decoded here");
  WriteRunReport(dir, testing::MakeTestWorld());
  EXPECT_THAT(ReadAll(dir / "report.html"), HasSubstr("<video controls preload=\"auto\" muted "
                                                      "src=\"video.mp4\">"));
}

TEST(RunReport, MissingOrMalformedMetricsIsAReportErrorAndWritesNothing) {
  const fs::path dir = MakeRunFolder();
  const World world = testing::MakeTestWorld();
  const auto write = [&] { WriteRunReport(dir, world); };
  fs::remove(dir / run_schema::kMetricsFile);
  EXPECT_THAT(write, ThrowsMessage<ReportError>(HasSubstr("metrics.json: missing")));
  testing::WriteFile(dir / run_schema::kMetricsFile, "{\"world\": ");
  EXPECT_THAT(write, ThrowsMessage<ReportError>(HasSubstr("metrics.json: byte 11")));
  testing::WriteFile(dir / run_schema::kMetricsFile, "[1, 2]");
  EXPECT_THROW(write(), ReportError);
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

}  // namespace
}  // namespace auvsim
