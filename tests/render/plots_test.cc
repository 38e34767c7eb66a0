#include "render/plots.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "render/image.h"
#include "tests/support/run_fixture.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

// The fill colour plots.cc gives an obstacle's cut at the path's depth (and its vertical
// extent in the depth profile).
constexpr std::uint8_t kObstacleFill[3] = {244, 182, 170};

// The route's colour.
constexpr std::uint8_t kRoute[3] = {230, 159, 0};

// Pixels within `tolerance` of `rgb` in every channel.
int CountColour(const fs::path& png, const std::uint8_t (&rgb)[3], int tolerance = 0) {
  const Image image = ReadPng(png);
  int n = 0;
  for (size_t i = 0; i < image.rgb.size(); i += 3) {
    bool near = true;
    for (int c = 0; c < 3; ++c) near = near && std::abs(image.rgb[i + c] - rgb[c]) <= tolerance;
    n += near;
  }
  return n;
}

// A run diving from 4 m to 9 m along y = 3, straight over the fixture world's rock (centre
// (12, 3, 5), semi-axes 2 x 1.5 x 1.5), with the clearance falling to 0.4 m above it.
RunRecord DivingOverTheRock() {
  RunRecord record;
  TrajectoryRecord& trajectory = record.trajectory;
  trajectory.input_names = {"thrust", "rudder", "stern"};
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.1 * i, x = 1.5 * t;
    VehicleState state;
    state.position = Vec3(x, 3.0, 4.0 + 0.25 * t);
    trajectory.t.push_back(t);
    trajectory.states.push_back(state);
    trajectory.inputs.push_back(Eigen::Vector3d(3.86, 0.0, 0.0));
    trajectory.clearance.push_back(0.4 + std::abs(x - 12.0));
  }
  return record;
}

TEST(Plots, TopViewFillsAnObstacleOnlyWhereThePathIsAtItsDepth) {
  const RunRecord record = DivingOverTheRock();
  World world = testing::MakeTestWorld();
  world.spec.obstacles.resize(1);  // the rock alone, static
  const fs::path at_depth = testing::FreshTestDir("_at_depth");
  WriteRunPlots(record, world, at_depth);
  // Over the rock the path is at 5.8 m, inside its 3.5..6.5 m span: the cut is filled.
  EXPECT_GT(CountColour(at_depth / "top_view.png", kObstacleFill), 500);

  std::get<EllipsoidSpec>(world.spec.obstacles[0]).position.z() = 15.0;  // 7.7 m under the path
  const fs::path below = testing::FreshTestDir("_below");
  WriteRunPlots(record, world, below);
  EXPECT_EQ(CountColour(below / "top_view.png", kObstacleFill), 0);
}

TEST(Plots, DepthProfileOfADivingRunShowsTheObstacleItPassesOver) {
  const RunRecord record = DivingOverTheRock();
  World world = testing::MakeTestWorld();
  const fs::path dir = testing::FreshTestDir();
  const std::vector<fs::path> written = WriteRunPlots(record, world, dir);
  ASSERT_TRUE(fs::exists(dir / "depth_profile.png"));
  ASSERT_TRUE(fs::exists(dir / "depth_profile.svg"));
  EXPECT_GT(CountColour(dir / "depth_profile.png", kObstacleFill), 200);
  // Moved off the path's line, the rock leaves no extent to draw.
  std::get<EllipsoidSpec>(world.spec.obstacles[0]).position.y() = -10.0;
  const fs::path away = testing::FreshTestDir("_away");
  WriteRunPlots(record, world, away);
  EXPECT_EQ(CountColour(away / "depth_profile.png", kObstacleFill), 0);
  EXPECT_TRUE(fs::exists(dir / "clearance.png"));
}

// A planned route (3 m to the side of the path, diving deeper) is drawn in the top view, the
// 3-D path and the depth profile; a run without a planner has none of its colour anywhere.
TEST(Plots, TheRouteIsDrawnInEveryPathFigure) {
  RunRecord record = DivingOverTheRock();
  World world = testing::MakeTestWorld();
  world.spec.obstacles.clear();
  const fs::path without = testing::FreshTestDir("_without");
  WriteRunPlots(record, world, without);
  record.routes.push_back({0.0, {Vec3(0, 6, 4), Vec3(15, 6, 8), Vec3(30, 6, 12)}});
  const fs::path with = testing::FreshTestDir("_with");
  WriteRunPlots(record, world, with);
  for (const char* figure : {"top_view.png", "path_3d.png", "depth_profile.png"}) {
    EXPECT_EQ(CountColour(without / figure, kRoute, 8), 0) << figure;
    EXPECT_GT(CountColour(with / figure, kRoute, 8), 300) << figure;
  }
}

// The failed-solve colour (red) of the mpc_solves figure.
constexpr std::uint8_t kFailure[3] = {214, 39, 40};

// mpc_solves is drawn only for a run with solves.csv; its failure lines and dots appear only
// when a solve failed, more of them for more failures.
TEST(Plots, SolvesFigureOnlyForRunsThatSolvedWithFailuresMarked) {
  RunRecord record = DivingOverTheRock();
  World world = testing::MakeTestWorld();
  const fs::path open_loop = testing::FreshTestDir("_open_loop");
  WriteRunPlots(record, world, open_loop);
  EXPECT_FALSE(fs::exists(open_loop / "mpc_solves.png"));
  EXPECT_FALSE(fs::exists(open_loop / "mpc_solves.svg"));

  for (int k = 0; k < 200; ++k) {
    record.solves.push_back({0.1 * k, 20.0 + 5.0 * std::sin(0.1 * k), 10 + k % 7, false, false});
  }
  const fs::path clean = testing::FreshTestDir("_clean");
  const std::vector<fs::path> written = WriteRunPlots(record, world, clean);
  ASSERT_TRUE(fs::exists(clean / "mpc_solves.png"));
  EXPECT_TRUE(fs::exists(clean / "mpc_solves.svg"));
  EXPECT_NE(std::find(written.begin(), written.end(), clean / "mpc_solves.png"), written.end());
  EXPECT_EQ(CountColour(clean / "mpc_solves.png", kFailure, 8), 0);

  record.solves[50].failed = true;
  const fs::path one = testing::FreshTestDir("_one_failure");
  WriteRunPlots(record, world, one);
  const int one_failure = CountColour(one / "mpc_solves.png", kFailure, 8);
  EXPECT_GT(one_failure, 300);
  for (int k : {80, 120, 160}) record.solves[k].failed = true;
  const fs::path four = testing::FreshTestDir("_four_failures");
  WriteRunPlots(record, world, four);
  EXPECT_GT(CountColour(four / "mpc_solves.png", kFailure, 8), 2 * one_failure);
}

}  // namespace
}  // namespace auvsim
