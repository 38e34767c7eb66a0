#pragma once
// The route planner (mission.planner, engine/spec/world_spec.h's PlannerSpec) on OMPL: a route
// from the vehicle's pose to the goal that the vehicle can follow and that keeps its hull
// `clearance_margin` away from the obstacles it plans around and from the seabed.
//
// State space: OMPL's Dubins curves (SE(2), forward only) with the vehicle's turning radius,
// times the depth z, interpolated linearly along each Dubins curve; motions climbing or diving
// steeper than max_climb_angle (|dz| > tan(angle) * horizontal length) are invalid. For the
// horizontal prediction model z stays at the start depth.
//
// Validity: a level pose (roll = pitch = 0, the Dubins heading as yaw) is valid when the
// engine's exact hull clearance (engine/collision/hull_clearance.h, the query the collision
// monitor uses) is >= clearance_margin + kStepFloor; it is asked as BoundedClearance, exact
// below that threshold and a lower bound above it, so the decision is the exact one. Motions are
// checked by conservative advancement: from a checked pose with clearance (or lower bound) c the
// next pose checked is (c - margin) / L further along, where L bounds how far any point of the
// hull's axis moves per unit of horizontal arc length and the clearance (the axis' distance less
// the hull radius) is 1-Lipschitz in the axis' displacement. A level axis point x ahead of the CB
// moves at (cos yaw, sin yaw, slope) + x * curvature * (-sin yaw, cos yaw, 0), orthogonal parts,
// so L = sqrt(1 + slope^2 + (AxisReach / radius)^2). Every pose between two
// checks therefore keeps clearance >= margin, so no obstacle, however thin, is skipped; steps never
// fall below kStepFloor of hull displacement because a checked pose needs margin + kStepFloor.
//
// Termination: deterministic. The search stops after `iterations` planner iterations (one
// termination-condition evaluation per iteration: an RRT* sample or a LazyPRM*
// roadmap step); `time_budget` is a wall-clock safety cap only, and a
// search it cuts short is reported (`time_capped`) because its route then depends on the
// machine. OMPL's RNG is seeded with `seed` before every search, and searches in one process run
// one at a time (OMPL's seed generator is process-wide), so concurrent plans on other threads do
// not change a route; planning_ms and the cap leave out the wait. "prm_star" is OMPL's LazyPRM*
// (PRM*'s asymptotically optimal roadmap with lazy edge checks): OMPL's PRM* checks for a
// solution on a second thread, which makes the roadmap it stops with depend on timing.
//
// The solution is shortened (its end re-aimed at the heading with the shortest Dubins
// connection, OMPL's vertex reduction and shortcutting with fixed step counts, B-spline vertex
// averaging), each change kept only when the path gets shorter and every segment of it passes
// the motion check above (OMPL's simplifiers assume a triangle inequality and sub-curves that
// Dubins curves lack: docs/planning.md), then sampled about kRouteSpacing apart into a Route ending
// at the goal (when the leg from the path's end to the goal passes the same motion check; else at
// the path's end, within the goal tolerance).

#include <memory>
#include <string>

#include "control/planning/route.h"
#include "engine/collision/hull_clearance.h"
#include "engine/world/world.h"

namespace auvsim {

struct PlanOutcome {
  bool found = false;
  Route route;
  std::string reason;  // why there is no route (empty when found)
  double planning_ms = 0.0;
  long iterations = 0;       // planner iterations used
  bool time_capped = false;  // the wall-clock cap ended the search before `iterations`
  double straight_line_m = 0.0;
  double route_min_clearance_m = kInf;  // hull clearance over the route's poses
};

class RoutePlanner {
 public:
  static constexpr double kStepFloor = 0.05;     // m of hull displacement, see above
  static constexpr double kRouteSpacing = 0.25;  // m between route poses

  // `turning_radius` is the Dubins radius (m); `three_d` plans depth too. `world` must outlive
  // the planner.
  RoutePlanner(const World& world, double turning_radius, bool three_d);
  ~RoutePlanner();

  // A route from `start` (heading `heading`) to within the goal tolerance of `goal`, around the
  // obstacles at the poses in `obstacles` (any subset of the world's) and the seabed.
  PlanOutcome Plan(const Vec3& start, double heading, const Vec3& goal,
                   const ObstacleStates& obstacles) const;

  // The hull clearance of the level pose (position, heading) the planner checks.
  double Clearance(const Vec3& position, double heading, const ObstacleStates& obstacles) const;
  // A lower bound on it, exact when below `needed` (HullClearance::BoundedClearance).
  double BoundedClearance(const Vec3& position, double heading, const ObstacleStates& obstacles,
                          double needed) const;

  // Bound on the hull axis' displacement per unit of horizontal arc length for a motion of slope
  // dz/ds (L above).
  double DisplacementRate(double slope) const;

  double turning_radius() const { return radius_; }
  bool three_d() const { return three_d_; }

  // The world's obstacles that never move, at their poses (what a route is planned around).
  static ObstacleStates StaticObstacles(const World& world);

 private:
  const World& world_;
  const PlannerSpec& spec_;
  double radius_;
  bool three_d_;
  HullClearance clearance_;
};

}  // namespace auvsim
