#pragma once
// Following a planned route (mission.planner): plans it at the first control step from the
// measured pose, tracks the vehicle's progress along it, and replans on a stated rule
// (mission.planner.replan, checked every control step once min_interval has passed since the
// last plan, at most max_replans times):
//  - drift: the measured CB is more than `off_route` m from the route near the progress point;
//  - blocked: every `every` control steps, a moving obstacle's hull clearance to some route
//    pose within `ahead` m beyond the progress point is below the clearance margin; the replan
//    then plans around it frozen at its current pose and at its poses along its velocity for
//    the time the vehicle takes to cover `ahead` (the MPC keeps avoiding it as it moves).
// A replan that finds no route keeps the old one (logged and counted); the first plan finding
// none aborts the mission with the planner's reason.
//
// The guidance's look-ahead point (control/mpc/guidance.h) is Target(): `lookahead` m beyond
// the progress point along the route.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "control/planning/route_planner.h"
#include "engine/sim/controller.h"

namespace auvsim {

class RouteFollower {
 public:
  // `yaw_rate_bound` (rad/s, the controller's |r| bound; inf when unbounded) caps how tight the
  // route may turn: the Dubins radius is the larger of the plant's steady full-rudder turn
  // radius (control/planning/turning_radius.h) and speed / yaw_rate_bound at that turn's speed.
  RouteFollower(const World& world, bool three_d, double yaw_rate_bound);
  ~RouteFollower();

  // Once per control step, before the reference is built. Fills result->route when a route was
  // (re)planned and result->abort_mission when there is none to follow.
  void Update(const ControlRequest& request, double yaw, ControlResult* result);

  // The point `lookahead + extra` m beyond the progress point along the route.
  Vec3 Target(double extra) const;
  const Route& route() const { return route_; }
  double progress() const { return progress_; }
  double turning_radius() const { return planner_->turning_radius(); }

  void ReportMetrics(std::map<std::string, std::map<std::string, double>>* metrics) const;
  std::vector<std::string> DrainLog();

 private:
  bool Replan(const ControlRequest& request, double yaw, const std::string& why,
              const ObstacleStates& obstacles, ControlResult* result);
  // The first moving obstacle closer than the margin to the route ahead, or -1.
  int BlockingObstacle(const ObstacleStates& obstacles) const;
  void Adopt(const PlanOutcome& outcome, double t, ControlResult* result);

  const World& world_;
  const PlannerSpec& spec_;
  std::unique_ptr<RoutePlanner> planner_;
  ObstacleStates static_obstacles_;
  Route route_;
  double progress_ = 0.0;
  bool planned_ = false;
  double last_plan_t_ = 0.0;
  long steps_ = 0;
  // Figures for metrics.json.
  double first_planning_ms_ = 0.0, total_planning_ms_ = 0.0, straight_line_m_ = 0.0;
  double first_length_m_ = 0.0, min_clearance_m_ = kInf;
  long iterations_ = 0;
  int replans_ = 0, replan_failures_ = 0, time_capped_ = 0;
  std::vector<std::string> log_;
};

}  // namespace auvsim
