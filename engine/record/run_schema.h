#pragma once
// The run record's schema: the files of a run directory and the columns of each CSV file, the
// one table that the writer (engine/sim/run_folder.h), the reader (engine/record/run_record.h),
// the loader's check of `expect.states` variables and the plots all use. CSV files have one
// header row; readers look columns up by name.
//
//  trajectory.csv   t, the 12 state columns (x y z phi theta psi u v w p q r: NED position of
//                   the CB, zyx Euler angles, body-frame velocities), the actuator inputs
//                   (thrust rudder stern | tau_x .. tau_n), clearance_m (hull-to-nearest-obstacle
//                   signed clearance, inf without obstacles), then ref_x ref_y ref_z when the
//                   mission has a reference. Inputs follow (x_t, u_t) -> x_{t+1}: the row at t
//                   holds the inputs applied from t on (during the substep that starts at t);
//                   the last row holds the inputs in force when the run ended.
//  plan.csv         t,stage,x,y,z: the controller's predicted CB positions at each control step
//                   (stage 0 = now). Absent for open loop.
//  constraints.csv  t,obstacle,shape,cx,cy,cz,ax,ay,az,qw,qx,qy,qz: obstacle constraints
//                   active at each control step, inflated as imposed; shape is "ellipsoid" or
//                   "cylinder" (az = half height); ax ay az are the semi-axes in the shell's
//                   frame, qw..qz the unit quaternion turning that frame into NED (1,0,0,0 for
//                   axis-aligned shells; oriented for mesh pieces). Files without the quaternion
//                   columns (before oriented mesh pieces, when every shell was axis-aligned)
//                   read as identity.
//  solves.csv       t,solve_ms,iterations,failed,nominal_fallback: one row per control step at
//                   which the controller solved (MPC, GP-MPC): wall time (ms) and iterations of
//                   every solve of the step together (GP-MPC: a failed GP-MPC solve plus the
//                   nominal MPC's rescue), failed = 1 when no solution came out and the command
//                   is a fallback (a skipped solve: 0 ms, 0 iterations), nominal_fallback = 1
//                   when GP-MPC applied the nominal MPC's solution. Absent when no step solved
//                   (open loop).
//  obstacles.csv    t,obstacle,x,y,z: obstacle positions, only when some obstacle moves.
//  route.csv        t,index,x,y,z,psi: the planner's route (mission.planner), one block of rows
//                   per (re)plan at the time t it was planned, poses in route order (index 0 =
//                   where it starts), psi the route's heading. Only when a route was planned.
//  metrics.json     the run's figures (engine/record/metrics.h).
//  world.resolved.yaml  the world after every override and default.
//  run.log          what happened, line by line.

#include <array>
#include <string_view>
#include <vector>

namespace auvsim::run_schema {

inline constexpr std::string_view kTrajectoryFile = "trajectory.csv";
inline constexpr std::string_view kPlanFile = "plan.csv";
inline constexpr std::string_view kConstraintsFile = "constraints.csv";
inline constexpr std::string_view kSolvesFile = "solves.csv";
inline constexpr std::string_view kObstaclesFile = "obstacles.csv";
inline constexpr std::string_view kRouteFile = "route.csv";
inline constexpr std::string_view kMetricsFile = "metrics.json";
inline constexpr std::string_view kResolvedWorldFile = "world.resolved.yaml";
inline constexpr std::string_view kLogFile = "run.log";

inline constexpr std::string_view kTime = "t";
// The vehicle state in the order of trajectory.csv (and of every state vector handed out).
inline constexpr std::array<std::string_view, 12> kStateColumns = {
    "x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"};
inline constexpr std::array<std::string_view, 3> kUnderactuatedInputs = {"thrust", "rudder",
                                                                         "stern"};
inline constexpr std::array<std::string_view, 6> kFullyActuatedInputs = {"tau_x", "tau_y", "tau_z",
                                                                         "tau_k", "tau_m", "tau_n"};
inline constexpr std::string_view kClearance = "clearance_m";
inline constexpr std::array<std::string_view, 3> kReferenceColumns = {"ref_x", "ref_y", "ref_z"};

inline constexpr std::array<std::string_view, 5> kPlanColumns = {"t", "stage", "x", "y", "z"};
inline constexpr std::array<std::string_view, 13> kConstraintColumns = {
    "t", "obstacle", "shape", "cx", "cy", "cz", "ax", "ay", "az", "qw", "qx", "qy", "qz"};
// The orientation's columns, the last four of kConstraintColumns (w first).
inline constexpr std::array<std::string_view, 4> kConstraintOrientationColumns = {"qw", "qx", "qy",
                                                                                  "qz"};
static_assert([] {
  for (size_t k = 0; k < kConstraintOrientationColumns.size(); ++k)
    if (kConstraintColumns[9 + k] != kConstraintOrientationColumns[k]) return false;
  return true;
}());
inline constexpr std::array<std::string_view, 5> kSolveColumns = {"t", "solve_ms", "iterations",
                                                                  "failed", "nominal_fallback"};
inline constexpr std::array<std::string_view, 6> kRouteColumns = {"t", "index", "x",
                                                                  "y", "z",     "psi"};
inline constexpr std::array<std::string_view, 5> kObstacleColumns = {"t", "obstacle", "x", "y",
                                                                     "z"};

// The actuator input columns of a vehicle.
inline std::vector<std::string_view> InputColumns(bool fully_actuated) {
  if (fully_actuated) return {kFullyActuatedInputs.begin(), kFullyActuatedInputs.end()};
  return {kUnderactuatedInputs.begin(), kUnderactuatedInputs.end()};
}

// trajectory.csv's columns for a vehicle and mission.
inline std::vector<std::string_view> TrajectoryColumns(bool fully_actuated, bool has_reference) {
  std::vector<std::string_view> columns{kTime};
  columns.insert(columns.end(), kStateColumns.begin(), kStateColumns.end());
  for (std::string_view input : InputColumns(fully_actuated)) columns.push_back(input);
  columns.push_back(kClearance);
  if (has_reference)
    columns.insert(columns.end(), kReferenceColumns.begin(), kReferenceColumns.end());
  return columns;
}

}  // namespace auvsim::run_schema
