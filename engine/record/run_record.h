#pragma once
// The recorded files of a run directory (schema in engine/record/run_schema.h), read by column
// name and sampled at arbitrary times for rendering and plotting.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "engine/common/types.h"

namespace auvsim {

struct TrajectoryRecord {
  std::vector<double> t;
  std::vector<VehicleState> states;
  std::vector<std::string> input_names;  // thrust,rudder,stern or tau_x..tau_n
  std::vector<Eigen::VectorXd> inputs;   // one per row, sized like input_names
  std::vector<double> clearance;         // inf without obstacles
  std::vector<Vec3> reference;           // empty when the mission has no reference

  int rows() const { return static_cast<int>(t.size()); }
  bool has_reference() const { return !reference.empty(); }
  double start() const { return t.front(); }
  double end() const { return t.back(); }
  double Duration() const { return t.back() - t.front(); }
  // Linear interpolation between the rows around `time` (clamped to the recorded span); Euler
  // angles interpolate along the short way round.
  VehicleState StateAt(double time) const;
  Eigen::VectorXd InputsAt(double time) const;
  double ClearanceAt(double time) const;
  // Named column value by trajectory.csv name (u, r, psi, z, thrust, ...); throws if unknown.
  std::vector<double> Series(const std::string& name) const;
};

struct PlanStep {
  double t = 0.0;
  std::vector<Vec3> points;  // stage 0 = now
};

struct ConstraintShell {
  int obstacle = 0;
  std::string shape;  // "ellipsoid" or "cylinder"
  Vec3 center = Vec3::Zero();
  Vec3 axes = Vec3::Zero();  // semi-axes in the shell's frame; cylinder: az = half height
  // Turns the shell's frame into NED (unit; identity for axis-aligned shells and cylinders).
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct ConstraintStep {
  double t = 0.0;
  std::vector<ConstraintShell> shells;
};

// One control step's solve figures (solves.csv).
struct SolveStep {
  double t = 0.0;
  double solve_ms = 0.0;
  int iterations = 0;
  bool failed = false;            // no solution: the command was a fallback
  bool nominal_fallback = false;  // GP-MPC applied the nominal MPC's solution
};

struct ObstacleTrack {
  std::vector<double> t;
  std::vector<Vec3> positions;
  Vec3 PositionAt(double time) const;
};

struct RunRecord {
  std::filesystem::path directory;
  TrajectoryRecord trajectory;
  std::vector<PlanStep> plan;                    // empty when plan.csv is absent
  std::vector<ConstraintStep> constraints;       // empty when constraints.csv is absent
  std::map<int, ObstacleTrack> obstacle_tracks;  // by obstacle index; only moving obstacles
  std::vector<SolveStep> solves;                 // empty when solves.csv is absent
  // route.csv: each planned route (points in route order) at the time it was planned; empty
  // when the run had no planner.
  std::vector<PlanStep> routes;

  // The last control step at or before `time`, or null.
  const PlanStep* PlanAt(double time) const;
  const ConstraintStep* ConstraintsAt(double time) const;
  // The route in force at `time` (the last one planned at or before it), or null.
  const PlanStep* RouteAt(double time) const;
  // Recorded position of obstacle `id` at `time`, or `fallback` when it was not recorded.
  Vec3 ObstaclePositionAt(int id, double time, const Vec3& fallback) const;
};

// Reads trajectory.csv (required) and the optional plan/constraints/solves/obstacles/route files.
// Throws CsvError with file:line for malformed files.
RunRecord ReadRunRecord(const std::filesystem::path& run_directory);

// Parsers of the individual files (exposed for tests).
TrajectoryRecord ReadTrajectory(const std::filesystem::path& file);
std::vector<PlanStep> ReadPlan(const std::filesystem::path& file);
std::vector<ConstraintStep> ReadConstraints(const std::filesystem::path& file);
std::vector<SolveStep> ReadSolves(const std::filesystem::path& file);
std::map<int, ObstacleTrack> ReadObstacleTracks(const std::filesystem::path& file);
std::vector<PlanStep> ReadRoutes(const std::filesystem::path& file);

}  // namespace auvsim
