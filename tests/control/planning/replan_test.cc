// The replanning rule of mission.planner.replan (control/planning/route_follower.h) in closed
// loop: open water, the route straight to the goal, and
//  - a pillar that drifts onto the route ahead: a replan around it frozen where it then is,
//    recorded as a second block of route.csv that keeps the margin from it there;
//  - the same pillar drifting away from the route: no replan;
//  - a cross current pushing the vehicle off the route: a replan by the off_route rule.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "control/mpc/mpc_controller.h"
#include "control/planning/route_planner.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

// Start (0, 0, 5) heading along x, goal (40, 0, 5); `extra` is appended YAML.
World OpenWater(const std::string& extra, const std::string& planner = "{kind: rrt_star}") {
  const std::string yaml =
      "include: worlds/paper/horizontal.base.yaml\n"
      "mission:\n"
      "  duration: 45\n"
      "  goal: {position: [40, 0, 5], tolerance: 1.0}\n"
      "  planner: " +
      planner + "\n" + extra;
  return CompileWorld(LoadWorldString(yaml, "replan_test", {}, AUVSIM_SOURCE_DIR));
}

// A pillar at (20, -4) moving along y at `vy` m/s from t = 0, never stopping.
std::string Pillar(double vy) {
  return "obstacles:\n"
         "  - cylinder: {position: [20, -4, 5], radii: [1.0, 1.0], height: 10,\n"
         "               motion: {velocity: [0, " +
         std::to_string(vy) + ", 0], stop: never}}\n";
}

struct RouteBlock {
  double t;
  std::vector<RoutePose> poses;
};

// route.csv's rows grouped by their planning time.
std::vector<RouteBlock> RouteBlocks(const std::string& csv) {
  std::vector<RouteBlock> blocks;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<double> v;
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
    if (v.size() < 6) continue;
    if (blocks.empty() || blocks.back().t != v[0]) blocks.push_back({v[0], {}});
    blocks.back().poses.push_back({Vec3(v[2], v[3], v[4]), v[5]});
  }
  return blocks;
}

struct ClosedLoopRun {
  std::map<std::string, double> planner;
  std::vector<RouteBlock> routes;
  bool collided = false;
};

ClosedLoopRun RunToEnd(const World& world) {
  Simulation simulation(world, MakeMpcController(world));
  simulation.AdvanceTo(world.spec.mission.duration);
  ClosedLoopRun out;
  out.collided = simulation.collided();
  out.routes = RouteBlocks(simulation.route_csv());
  out.planner = simulation.Finish().controller_metrics.at("planner");
  return out;
}

TEST(Replan, AnObstacleDriftingOntoTheRouteIsPlannedAround) {
  const World world = OpenWater(Pillar(0.4));
  const ClosedLoopRun run = RunToEnd(world);
  ASSERT_GE(run.planner.at("replans"), 1.0);
  ASSERT_GE(run.routes.size(), 2u);
  EXPECT_EQ(run.routes.size(), static_cast<size_t>(1 + run.planner.at("replans")));
  // The replanned route keeps the margin from the pillar frozen at its pose of that time.
  const RoutePlanner planner(world, 4.0, false);
  const double margin = world.spec.mission.planner.clearance_margin;
  const RouteBlock& replanned = run.routes[1];
  ObstacleState pillar;
  pillar.id = 0;
  pillar.kind = ObstacleKind::kCylinder;
  pillar.position = Vec3(20, -4 + 0.4 * replanned.t, 5);
  pillar.motion_velocity = Vec3(0, 0.4, 0);
  double nearest = kInf;
  for (const RoutePose& p : replanned.poses) {
    nearest = std::min(nearest, planner.Clearance(p.position, p.heading, {pillar}));
  }
  EXPECT_GE(nearest, margin);
  EXPECT_LT(nearest, 5.0);  // it does pass the pillar, not some other way
  EXPECT_FALSE(run.collided);
}

TEST(Replan, NothingOnTheRouteNoReplan) {
  const ClosedLoopRun run = RunToEnd(OpenWater(Pillar(-0.4)));
  EXPECT_EQ(run.planner.at("replans"), 0.0);
  EXPECT_EQ(run.planner.at("replan_failures"), 0.0);
  EXPECT_EQ(run.routes.size(), 1u);
  EXPECT_FALSE(run.collided);
}

TEST(Replan, DriftingOffTheRouteInACurrentReplans) {
  const ClosedLoopRun run = RunToEnd(OpenWater("environment: {current: {velocity: [0, 0.6, 0]}}\n",
                                               "{kind: rrt_star, replan: {off_route: 1.0}}"));
  ASSERT_GE(run.planner.at("replans"), 1.0);
  ASSERT_GE(run.routes.size(), 2u);
  // A replan starts where the vehicle is: pushed along +y, more than the threshold off y = 0.
  EXPECT_GT(run.routes[1].poses.front().position.y(), 1.0);
}

}  // namespace
}  // namespace auvsim
