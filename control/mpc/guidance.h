#pragma once
// Guidance: the reference state x_ref at every stage of the horizon, in the prediction model's
// state order (engine/spec/prediction_models.h). With a mission reference trajectory the stages
// follow it (position, surge speed, heave rate, heading); with a goal they take the line of sight
// from the vehicle now to the goal (position = goal, heading and, for models that follow it,
// pitch clamped to the state bounds); otherwise the vehicle's position. Every other entry is 0.
// With mission.planner the goal is replaced by points along the planned route
// (control/planning/route_follower.h): stage k aims at the look-ahead point plus k periods of
// travel at the measured surge speed (at least kMinRouteSpeed), heading and pitch by line of
// sight from the vehicle to that point, so the reference moves along the route with the vehicle.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/common/types.h"
#include "engine/sim/controller.h"
#include "engine/spec/prediction_models.h"

namespace auvsim {

struct World;
struct MpcConfig;
class RouteFollower;

// `angle` shifted by a multiple of 2 pi to lie within pi of `near` (continuous yaw).
double UnwrapAngle(double angle, double near);

class Guidance {
 public:
  // `config` supplies the horizon and the pitch bounds.
  static constexpr double kMinRouteSpeed = 0.5;  // m/s

  Guidance(const World& world, const MpcConfig& config);
  ~Guidance();
  // Once per control step before ReferenceStates: plans or replans the route (a no-op without
  // mission.planner); may set result->route and result->abort_mission.
  void Update(const ControlRequest& request, double yaw, ControlResult* result);
  // Stages 0..horizon at t + k * period; `yaw` is the measured yaw unwrapped continuously.
  std::vector<Eigen::VectorXd> ReferenceStates(double t, const VehicleState& s, double yaw) const;
  // The planner's figures ("planner": ...) and log lines, when there is a planner.
  void ReportMetrics(std::map<std::string, std::map<std::string, double>>* metrics) const;
  std::vector<std::string> DrainLog();

 private:
  const World& world_;
  const PredictionModelInfo& model_;
  int horizon_;
  double period_;
  double pitch_min_ = 0.0, pitch_max_ = 0.0;
  // Model-state indices of the entries guidance sets (-1 where the model has none).
  int surge_, heave_, pitch_, yaw_;
  std::vector<int> position_;
  std::unique_ptr<RouteFollower> route_;  // null without mission.planner
};

}  // namespace auvsim
