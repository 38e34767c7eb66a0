// The route's length against the shortest collision-free path a fine grid search finds on the
// same world (issue 16: within 1.2x). The reference is test-only: Dijkstra on a 0.25 m grid over
// the planner's sampling box with 16-connected moves (the 8 neighbours and the knight moves, at
// most 2.7 % longer than the straight segment they approximate), a move allowed when the hull,
// heading along the move, keeps the clearance margin at both ends and halfway. It ignores the
// turning radius and the start heading, so it can only be shorter than any route the vehicle
// could follow. Checked at three planner seeds on three worlds, with the route's own clearance.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

#include "control/planning/route_planner.h"
#include "control/planning/turning_radius.h"
#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

constexpr double kCell = 0.25;  // m

struct Move {
  int dx, dy;
};
constexpr Move kMoves[] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1}, {1, 1},  {1, -1}, {-1, 1},  {-1, -1},
                           {1, 2}, {2, 1},  {-1, 2}, {-2, 1}, {1, -2}, {2, -1}, {-1, -2}, {-2, -1}};

// Shortest grid path length from `start` to `goal` (both on grid nodes), +inf when none.
double GridShortestPath(const RoutePlanner& planner, const ObstacleStates& obstacles, double margin,
                        const Vec3& start, const Vec3& goal, double box_margin) {
  const double x0 = std::min(start.x(), goal.x()) - box_margin;
  const double y0 = std::min(start.y(), goal.y()) - box_margin;
  const int nx =
      static_cast<int>(std::round((std::abs(goal.x() - start.x()) + 2 * box_margin) / kCell)) + 1;
  const int ny =
      static_cast<int>(std::round((std::abs(goal.y() - start.y()) + 2 * box_margin) / kCell)) + 1;
  auto node_of = [&](const Vec3& p) {
    return static_cast<int>(std::round((p.y() - y0) / kCell)) * nx +
           static_cast<int>(std::round((p.x() - x0) / kCell));
  };
  auto point = [&](double ix, double iy) {
    return Vec3(x0 + ix * kCell, y0 + iy * kCell, start.z());
  };
  auto free = [&](const Vec3& p, double heading) {
    return planner.BoundedClearance(p, heading, obstacles, margin) >= margin;
  };
  const int target = node_of(goal);
  std::vector<double> dist(static_cast<size_t>(nx) * ny, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  dist[static_cast<size_t>(node_of(start))] = 0.0;
  open.push({0.0, node_of(start)});
  while (!open.empty()) {
    const auto [d, node] = open.top();
    open.pop();
    if (node == target) return d;
    if (d > dist[static_cast<size_t>(node)]) continue;
    const int ix = node % nx, iy = node / nx;
    for (const Move& m : kMoves) {
      const int jx = ix + m.dx, jy = iy + m.dy;
      if (jx < 0 || jy < 0 || jx >= nx || jy >= ny) continue;
      const double step = kCell * std::hypot(m.dx, m.dy);
      const int next = jy * nx + jx;
      if (d + step >= dist[static_cast<size_t>(next)]) continue;
      const double heading = std::atan2(m.dy, m.dx);
      if (!free(point(ix, iy), heading) || !free(point(jx, jy), heading) ||
          !free(point(ix + 0.5 * m.dx, iy + 0.5 * m.dy), heading)) {
        continue;
      }
      dist[static_cast<size_t>(next)] = d + step;
      open.push({d + step, next});
    }
  }
  return std::numeric_limits<double>::infinity();
}

World LoadPlanningWorld(const std::string& name, unsigned seed) {
  return CompileWorld(
      LoadWorldFile(std::string(AUVSIM_SOURCE_DIR) + "/worlds/planning/" + name + ".yaml",
                    {"mission.planner.seed=" + std::to_string(seed)}));
}

// At the default seed and two others: the figure is the planner's, not one lucky seed's.
TEST(RouteLength, WithinOnePointTwoOfTheGridShortestPath) {
  for (const std::string name : {"pillar_wall", "u_barrier", "harbour"}) {
    double reference = 0.0;  // the same for every seed: the scene and the margin are
    for (const unsigned seed : {1u, 3u, 4u}) {
      SCOPED_TRACE(name + " seed " + std::to_string(seed));
      const World world = LoadPlanningWorld(name, seed);
      const PlannerSpec& spec = world.spec.mission.planner;
      const InitialStateSpec& initial = world.spec.vehicle.initial;
      const Vec3 start(initial.x, initial.y, initial.z);
      const Vec3 goal = world.spec.mission.goal->position;
      const RoutePlanner planner(world, MeasureSteadyTurn(world.spec).radius, false);
      const ObstacleStates obstacles = RoutePlanner::StaticObstacles(world);
      const PlanOutcome out = planner.Plan(start, initial.psi, goal, obstacles);
      ASSERT_TRUE(out.found) << out.reason;
      EXPECT_GE(out.route_min_clearance_m, spec.clearance_margin);  // every pose of the route
      if (reference == 0.0) {
        reference = GridShortestPath(planner, obstacles, spec.clearance_margin, start, goal,
                                     spec.bounds_margin);
      }
      std::cout << name << " seed " << seed << ": route " << out.route.length()
                << " m, grid shortest " << reference << " m, ratio "
                << out.route.length() / reference << ", " << out.planning_ms << " ms\n";
      // The barrier is in the way of the straight line: the reference detours too.
      EXPECT_GT(reference, out.straight_line_m + 1.0);
      EXPECT_LE(out.route.length(), 1.2 * reference);
    }
  }
}

}  // namespace
}  // namespace auvsim
