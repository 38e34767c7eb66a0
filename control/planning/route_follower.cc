#include "control/planning/route_follower.h"

#include <algorithm>
#include <cmath>

#include "control/planning/turning_radius.h"
#include "engine/spec/scalar_parse.h"

namespace auvsim {
namespace {

double DubinsRadius(const WorldSpec& spec, double yaw_rate_bound) {
  const SteadyTurn turn = MeasureSteadyTurn(spec);
  return std::max(turn.radius, turn.speed / yaw_rate_bound);
}

constexpr double kSweepSpacing = 0.25;  // m between the poses of a blocking obstacle planned around

std::string Stamp(double t) { return "t=" + FormatDouble(t) + ": planner: "; }

}  // namespace

RouteFollower::RouteFollower(const World& world, bool three_d, double yaw_rate_bound)
    : world_(world),
      spec_(world.spec.mission.planner),
      planner_(
          std::make_unique<RoutePlanner>(world, DubinsRadius(world.spec, yaw_rate_bound), three_d)),
      static_obstacles_(RoutePlanner::StaticObstacles(world)) {}

RouteFollower::~RouteFollower() = default;

void RouteFollower::Adopt(const PlanOutcome& outcome, double t, ControlResult* result) {
  route_ = outcome.route;
  progress_ = 0.0;
  last_plan_t_ = t;
  min_clearance_m_ = std::min(min_clearance_m_, outcome.route_min_clearance_m);
  for (const RoutePose& p : route_.poses()) result->route.push_back({p.position, p.heading});
}

void RouteFollower::Update(const ControlRequest& request, double yaw, ControlResult* result) {
  const VehicleState& s = request.measured;
  const Vec3& goal = world_.spec.mission.goal->position;
  ++steps_;
  if (!planned_) {
    planned_ = true;
    const PlanOutcome out = planner_->Plan(s.position, yaw, goal, static_obstacles_);
    first_planning_ms_ = out.planning_ms;
    total_planning_ms_ += out.planning_ms;
    straight_line_m_ = out.straight_line_m;
    iterations_ = out.iterations;
    time_capped_ += out.time_capped ? 1 : 0;
    if (!out.found) {
      result->abort_mission = "no route: " + out.reason;
      return;
    }
    first_length_m_ = out.route.length();
    Adopt(out, request.t, result);
    log_.push_back(Stamp(request.t) + spec_.kind + " route of " + FormatDouble(route_.length()) +
                   " m (straight line " + FormatDouble(out.straight_line_m) + " m) in " +
                   FormatDouble(out.planning_ms) + " ms, " + std::to_string(out.iterations) +
                   " iterations, turning radius " + FormatDouble(planner_->turning_radius()) +
                   " m, route clearance >= " + FormatDouble(out.route_min_clearance_m) + " m" +
                   (out.time_capped ? " (cut short by the time cap)" : ""));
    return;
  }
  double off = 0.0;
  progress_ = route_.Project(s.position, progress_, 2.0 * spec_.lookahead + 5.0, &off);

  const PlannerReplanSpec& rule = spec_.replan;
  if (replans_ + replan_failures_ >= rule.max_replans ||
      request.t - last_plan_t_ < rule.min_interval) {
    return;
  }
  if (rule.off_route > 0.0 && off > rule.off_route) {
    Replan(request, yaw, FormatDouble(off) + " m off the route", static_obstacles_, result);
    return;
  }
  if (request.obstacles != nullptr && steps_ % rule.every == 0) {
    const int blocking = BlockingObstacle(*request.obstacles);
    if (blocking >= 0) {
      // The obstacle frozen where it is and where it will be while the vehicle covers the
      // route ahead (at the pace guidance assumes): frozen at its current pose only, a tight
      // route past its front let it drift into the hull (tests/control/planning/replan_test).
      const double horizon = rule.ahead / std::max(request.measured.nu[kU], 0.5);
      ObstacleStates around = static_obstacles_;
      for (const ObstacleState& o : *request.obstacles) {
        if (o.id != blocking) continue;
        const double sweep = o.motion_velocity.norm() * horizon;
        const int copies = static_cast<int>(std::ceil(sweep / kSweepSpacing));
        for (int k = 0; k <= copies; ++k) {
          ObstacleState at = o;
          if (copies > 0) at.position += o.motion_velocity * (horizon * k / copies);
          around.push_back(at);
        }
      }
      Replan(request, yaw, "obstacles[" + std::to_string(blocking) + "] blocks the route ahead",
             around, result);
    }
  }
}

int RouteFollower::BlockingObstacle(const ObstacleStates& obstacles) const {
  const double margin = spec_.clearance_margin;
  for (const ObstacleState& o : obstacles) {
    if (o.motion_velocity.isZero()) continue;  // planned around already
    const ObstacleStates one{o};
    for (size_t i = route_.FirstPoseFrom(progress_); i < route_.poses().size(); ++i) {
      if (route_.ArcAt(i) > progress_ + spec_.replan.ahead) break;
      const RoutePose& p = route_.poses()[i];
      if (planner_->Clearance(p.position, p.heading, one) < margin) return o.id;
    }
  }
  return -1;
}

bool RouteFollower::Replan(const ControlRequest& request, double yaw, const std::string& why,
                           const ObstacleStates& obstacles, ControlResult* result) {
  const Vec3& goal = world_.spec.mission.goal->position;
  const PlanOutcome out = planner_->Plan(request.measured.position, yaw, goal, obstacles);
  total_planning_ms_ += out.planning_ms;
  time_capped_ += out.time_capped ? 1 : 0;
  last_plan_t_ = request.t;
  if (!out.found) {
    ++replan_failures_;
    log_.push_back(Stamp(request.t) + "replan (" + why +
                   ") found no route, keeping the old one: " + out.reason);
    return false;
  }
  ++replans_;
  Adopt(out, request.t, result);
  log_.push_back(Stamp(request.t) + "replanned (" + why + "): route of " +
                 FormatDouble(route_.length()) + " m in " + FormatDouble(out.planning_ms) + " ms");
  return true;
}

Vec3 RouteFollower::Target(double extra) const {
  return route_.PositionAt(progress_ + spec_.lookahead + extra);
}

void RouteFollower::ReportMetrics(
    std::map<std::string, std::map<std::string, double>>* metrics) const {
  std::map<std::string, double>& m = (*metrics)["planner"];
  m["planning_ms.first"] = first_planning_ms_;
  m["planning_ms.total"] = total_planning_ms_;
  m["iterations"] = static_cast<double>(iterations_);
  m["time_capped"] = time_capped_;
  m["turning_radius_m"] = planner_->turning_radius();
  m["straight_line_m"] = straight_line_m_;
  m["route_found"] = route_.empty() ? 0.0 : 1.0;
  if (!route_.empty()) {
    m["route_length_m"] = first_length_m_;
    m["length_ratio"] = straight_line_m_ > 0.0 ? first_length_m_ / straight_line_m_ : 1.0;
    m["route_min_clearance_m"] = min_clearance_m_;
  }
  m["replans"] = replans_;
  m["replan_failures"] = replan_failures_;
}

std::vector<std::string> RouteFollower::DrainLog() {
  std::vector<std::string> out;
  out.swap(log_);
  return out;
}

}  // namespace auvsim
