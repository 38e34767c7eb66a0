#pragma once
// The interface between the closed loop (engine/sim/simulation.h) and every controller: the
// built-in ones of control/ (open loop, MPC, GP-MPC) and a user's own. A controller is built
// once from the compiled world and then called every control period with the measured (noisy)
// state. It returns the actuator command, plus what it planned,
// so outputs and renders can show the predicted horizon and the active constraints.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/common/types.h"
#include "engine/world/obstacle_state.h"

namespace auvsim {

struct World;

// An obstacle constraint as the controller imposed it (already inflated for the hull and the
// margin) in NED. `orientation` turns the shell's frame, whose axes the semi-axes `radii` lie
// along, into NED (identity for world ellipsoids; mesh pieces are oriented). Cylinders are
// vertical and axis-aligned: `radii.z()` is half the height.
struct ActiveConstraint {
  int obstacle = 0;  // index in WorldSpec::obstacles
  bool cylinder = false;
  Vec3 center = Vec3::Zero();
  Vec3 radii = Vec3::Ones();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// One pose of a route a controller planned (NED CB position, heading).
struct RouteWaypoint {
  Vec3 position = Vec3::Zero();
  double heading = 0.0;
};

// What a step's solves cost (solves.csv): every solve the controller ran for this step together.
struct SolveEffort {
  double wall_ms = 0.0;
  int iterations = 0;
};

struct ControlRequest {
  double t = 0.0;
  VehicleState measured;    // with measurement noise
  Eigen::VectorXd applied;  // the actuator values now (after limits and rates)
  const ObstacleStates* obstacles = nullptr;
};

struct ControlResult {
  Eigen::VectorXd command;                // one value per actuator input
  Eigen::VectorXd model_input;            // MPC: the prediction model's input behind `command`
  bool solve_failed = false;              // MPC: no solution; `command` is the fallback
  std::optional<SolveEffort> solve;       // MPC: this step's solves (zero when skipped)
  bool nominal_fallback = false;          // GP-MPC: `command` is the nominal MPC's solution
  std::vector<Vec3> predicted_positions;  // stage 0..p, empty for open loop
  std::vector<ActiveConstraint> constraints;
  // Non-empty when the controller (re)planned its route this step: the new route (route.csv).
  std::vector<RouteWaypoint> route;
  // Non-empty: the controller gives up the mission (e.g. no route to the goal) and says why; the
  // run ends now, before `command` is applied, with stop_reason "aborted" (the vehicle is
  // stopped where it is: nothing drives it on).
  std::string abort_mission;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual ControlResult Compute(const ControlRequest& request) = 0;
  // Adds this controller's figures to metrics.json under `metrics` (e.g. "mpc": {...}).
  // Values are plain numbers or nested string->number maps, written by the run loop.
  virtual void ReportMetrics(std::map<std::string, std::map<std::string, double>>* metrics) const {
    (void)metrics;
  }
  // Log lines the run loop copies into run.log (e.g. why a solve failed), drained each call.
  virtual std::vector<std::string> DrainLog() { return {}; }
};

}  // namespace auvsim
