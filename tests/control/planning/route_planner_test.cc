// The route planner on the planning worlds: the validity it checks is the engine's hull
// clearance, the smoothed route keeps the margin, the same seed gives the same route, and an
// enclosed goal gives a reason instead of a route.

#include "control/planning/route_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "control/planning/turning_radius.h"
#include "engine/collision/hull_clearance.h"
#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

World Load(const std::string& name) {
  return CompileWorld(
      LoadWorldFile(std::string(AUVSIM_SOURCE_DIR) + "/worlds/planning/" + name + ".yaml"));
}

Vec3 Start(const World& w) {
  const InitialStateSpec& s = w.spec.vehicle.initial;
  return Vec3(s.x, s.y, s.z);
}

PlanOutcome PlanWorld(const World& world, double radius) {
  const RoutePlanner planner(world, radius, false);
  return planner.Plan(Start(world), world.spec.vehicle.initial.psi,
                      world.spec.mission.goal->position, RoutePlanner::StaticObstacles(world));
}

TEST(RoutePlanner, ClearanceIsTheCollisionMonitorsOnRandomPoses) {
  const World world = Load("u_barrier");
  const RoutePlanner planner(world, 4.0, false);
  const HullClearance monitor(world);
  const ObstacleStates obstacles = RoutePlanner::StaticObstacles(world);
  ASSERT_EQ(obstacles.size(), world.spec.obstacles.size());  // nothing moves in this world
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(10, 34), y(-10, 10), yaw(-M_PI, M_PI);
  int near = 0;
  for (int i = 0; i < 2000; ++i) {
    VehicleState s;
    s.position = Vec3(x(rng), y(rng), 5.0);
    s.euler = Vec3(0, 0, yaw(rng));
    const double expected = monitor.Measure(s, obstacles).clearance;
    EXPECT_DOUBLE_EQ(planner.Clearance(s.position, s.euler.z(), obstacles), expected);
    near += expected < 1.0;
  }
  EXPECT_GT(near, 100);  // many poses close to or inside the barrier
}

// The conservative advancement's step rests on DisplacementRate bounding how fast the hull's
// axis moves along a Dubins curve: on turns and straights, level and climbing, no axis point
// outruns it, and on a turn its fastest point comes within 1 % of it (a looser bound would only
// cost steps).
TEST(RoutePlanner, DisplacementRateBoundsTheHullAxisAlongDubinsCurves) {
  const World world = Load("wreck_pass");
  const HullSpec& hull = world.spec.vehicle.hull;
  const double r = 0.5 * hull.diameter, axis_half = std::max(0.0, 0.5 * hull.length - r);
  for (const double radius : {2.0, 4.4}) {
    const RoutePlanner planner(world, radius, true);
    for (const double slope : {0.0, 0.3}) {
      for (const double curvature : {0.0, 1.0 / radius, -1.0 / radius}) {
        const double rate = planner.DisplacementRate(slope);
        // The CB's pose after arc length s from the origin heading 0.3 rad, and an axis point.
        auto axis_point = [&](double s, double x) {
          const double yaw0 = 0.3, yaw = yaw0 + curvature * s;
          const Vec3 cb = curvature == 0.0
                              ? Vec3(s * std::cos(yaw0), s * std::sin(yaw0), slope * s)
                              : Vec3((std::sin(yaw) - std::sin(yaw0)) / curvature,
                                     -(std::cos(yaw) - std::cos(yaw0)) / curvature, slope * s);
          return Vec3(cb + x * Vec3(std::cos(yaw), std::sin(yaw), 0.0));
        };
        double fastest = 0.0;
        const double ds = 1e-3;
        for (double s = 0.0; s < 2 * M_PI * radius; s += 0.05) {
          for (const double x : {hull.center_offset - axis_half, hull.center_offset,
                                 hull.center_offset + axis_half}) {
            fastest = std::max(fastest, (axis_point(s + ds, x) - axis_point(s, x)).norm() / ds);
          }
        }
        EXPECT_LE(fastest, rate * (1 + 1e-9))
            << "radius " << radius << " slope " << slope << " curvature " << curvature;
        if (curvature != 0.0) {
          EXPECT_GT(fastest, 0.99 * rate);
        }
      }
    }
  }
}

TEST(RoutePlanner, SmoothedRouteKeepsTheMarginEverywhere) {
  const World world = Load("pillar_wall");
  const double radius = MeasureSteadyTurn(world.spec).radius;
  const PlanOutcome out = PlanWorld(world, radius);
  ASSERT_TRUE(out.found) << out.reason;
  EXPECT_FALSE(out.time_capped);
  const double margin = world.spec.mission.planner.clearance_margin;
  const RoutePlanner planner(world, radius, false);
  const ObstacleStates obstacles = RoutePlanner::StaticObstacles(world);
  const std::vector<RoutePose>& poses = out.route.poses();
  // Between poses too: 10 linear steps per route spacing, heading interpolated.
  for (size_t i = 0; i + 1 < poses.size(); ++i) {
    for (int k = 0; k < 10; ++k) {
      const double t = k / 10.0;
      const Vec3 p = (1 - t) * poses[i].position + t * poses[i + 1].position;
      const double yaw =
          poses[i].heading + t * std::remainder(poses[i + 1].heading - poses[i].heading, 2 * M_PI);
      ASSERT_GE(planner.Clearance(p, yaw, obstacles), margin) << "at route pose " << i;
    }
  }
  // The wall is in the way: the route is longer than the straight line, ends at the goal and
  // crosses x = 20 where the wall is open: the gap (y in 6.6 .. 12.4) or past one of its ends
  // (pillars from y = -10 to 20, 0.6 m radius).
  EXPECT_GT(out.route.length(), out.straight_line_m);
  EXPECT_LT((poses.back().position - world.spec.mission.goal->position).norm(), 1e-9);
  int crossings = 0;
  for (size_t i = 0; i + 1 < poses.size(); ++i) {
    const Vec3 &a = poses[i].position, &b = poses[i + 1].position;
    if ((a.x() < 20.0) == (b.x() < 20.0)) continue;
    ++crossings;
    const double y = a.y() + (20.0 - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
    EXPECT_TRUE((y > 6.6 && y < 12.4) || y < -10.6 || y > 20.6) << "crosses the wall at y = " << y;
  }
  EXPECT_GE(crossings, 1);
}

TEST(RoutePlanner, SameSeedSameRouteOtherSeedOtherRoute) {
  const World world = Load("pillar_wall");
  const PlanOutcome a = PlanWorld(world, 4.0);
  const PlanOutcome b = PlanWorld(world, 4.0);
  ASSERT_TRUE(a.found && b.found);
  ASSERT_EQ(a.route.poses().size(), b.route.poses().size());
  for (size_t i = 0; i < a.route.poses().size(); ++i) {
    EXPECT_EQ(a.route.poses()[i].position, b.route.poses()[i].position) << i;
    EXPECT_EQ(a.route.poses()[i].heading, b.route.poses()[i].heading) << i;
  }
  World other = world;
  other.spec.mission.planner.seed = 2;
  const PlanOutcome c = PlanWorld(other, 4.0);
  ASSERT_TRUE(c.found);
  EXPECT_NE(c.route.length(), a.route.length());
}

// OMPL's seed generator is process-wide: plans on other threads at the same time must not change
// a route (VectorEnv steps planning worlds in threads).
TEST(RoutePlanner, ConcurrentPlansGiveTheRoutesOfPlansOneAfterAnother) {
  World pillar = Load("pillar_wall");
  World u_barrier = Load("u_barrier");
  const std::vector<const World*> worlds = {&pillar, &u_barrier, &pillar, &u_barrier};
  std::vector<std::vector<RoutePose>> alone;
  for (const World* w : worlds) alone.push_back(PlanWorld(*w, 4.0).route.poses());
  for (int round = 0; round < 3; ++round) {
    std::vector<std::vector<RoutePose>> together(worlds.size());
    std::vector<std::thread> threads;
    for (size_t i = 0; i < worlds.size(); ++i) {
      threads.emplace_back([&, i] { together[i] = PlanWorld(*worlds[i], 4.0).route.poses(); });
    }
    for (std::thread& t : threads) t.join();
    for (size_t i = 0; i < worlds.size(); ++i) {
      ASSERT_FALSE(alone[i].empty()) << i;
      ASSERT_EQ(together[i].size(), alone[i].size()) << "plan " << i << ", round " << round;
      for (size_t k = 0; k < alone[i].size(); ++k) {
        ASSERT_EQ(together[i][k].position, alone[i][k].position) << i << " pose " << k;
        ASSERT_EQ(together[i][k].heading, alone[i][k].heading) << i << " pose " << k;
      }
    }
  }
}

TEST(RoutePlanner, EnclosedGoalGivesAReasonNotARoute) {
  const World world = Load("no_route");
  const PlanOutcome out = PlanWorld(world, 4.0);
  EXPECT_FALSE(out.found);
  EXPECT_TRUE(out.route.empty());
  EXPECT_NE(out.reason.find("no collision-free route"), std::string::npos) << out.reason;
  EXPECT_EQ(out.iterations, world.spec.mission.planner.iterations);
}

TEST(RoutePlanner, StartInsideTheMarginIsNamed) {
  const World world = Load("pillar_wall");
  const RoutePlanner planner(world, 4.0, false);
  const PlanOutcome out = planner.Plan(Vec3(20, -0.9, 5), M_PI / 2, Vec3(40, 0, 5),
                                       RoutePlanner::StaticObstacles(world));
  EXPECT_FALSE(out.found);
  EXPECT_NE(out.reason.find("the start pose"), std::string::npos) << out.reason;
  EXPECT_NE(out.reason.find("obstacles["), std::string::npos) << out.reason;
}

}  // namespace
}  // namespace auvsim
