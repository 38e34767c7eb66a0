#include "engine/record/run_record.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "engine/record/csv_table.h"
#include "engine/record/run_schema.h"

namespace auvsim {
namespace {

double WrapAngle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Index i with t[i] <= time < t[i+1] and the blend factor, clamped to the recorded span.
std::pair<int, double> Bracket(const std::vector<double>& t, double time) {
  if (t.size() < 2 || time <= t.front()) return {0, 0.0};
  if (time >= t.back()) return {static_cast<int>(t.size()) - 1, 0.0};
  const int i = static_cast<int>(std::upper_bound(t.begin(), t.end(), time) - t.begin()) - 1;
  const double span = t[i + 1] - t[i];
  return {i, span > 0.0 ? (time - t[i]) / span : 0.0};
}

void CheckNonDecreasing(const CsvTable& table, const std::vector<double>& t) {
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) {
      throw CsvError(table.name() + ":" + std::to_string(table.LineOf(i)) +
                     ": column 't' must be finite");
    }
    if (i > 0 && t[i] < t[i - 1]) {
      throw CsvError(table.name() + ":" + std::to_string(table.LineOf(i)) +
                     ": column 't' decreases (" + std::to_string(t[i]) + " after " +
                     std::to_string(t[i - 1]) + ")");
    }
  }
}

int IntegerAt(const CsvTable& table, const std::string& column, int row) {
  const double value = table.Numbers(column)[row];
  if (value != std::floor(value) || value < 0 || value > 1e9) {
    throw CsvError(table.name() + ":" + std::to_string(table.LineOf(row)) + ": column '" + column +
                   "' must be a non-negative integer, got " + std::to_string(value));
  }
  return static_cast<int>(value);
}

bool FlagAt(const CsvTable& table, const std::string& column, int row) {
  const double value = table.Numbers(column)[row];
  if (value != 0.0 && value != 1.0) {
    throw CsvError(table.name() + ":" + std::to_string(table.LineOf(row)) + ": column '" + column +
                   "' must be 0 or 1, got " + std::to_string(value));
  }
  return value == 1.0;
}

Vec3 Row3(const CsvTable& table, const char* x, const char* y, const char* z, int row) {
  return Vec3(table.Numbers(x)[row], table.Numbers(y)[row], table.Numbers(z)[row]);
}

}  // namespace

VehicleState TrajectoryRecord::StateAt(double time) const {
  const auto [i, s] = Bracket(t, time);
  if (s == 0.0) return states[i];
  const VehicleState& a = states[i];
  const VehicleState& b = states[i + 1];
  VehicleState out;
  out.position = a.position + s * (b.position - a.position);
  out.nu = a.nu + s * (b.nu - a.nu);
  for (int k = 0; k < 3; ++k) {
    out.euler[k] = WrapAngle(a.euler[k] + s * WrapAngle(b.euler[k] - a.euler[k]));
  }
  return out;
}

Eigen::VectorXd TrajectoryRecord::InputsAt(double time) const {
  const auto [i, s] = Bracket(t, time);
  if (s == 0.0) return inputs[i];
  return inputs[i] + s * (inputs[i + 1] - inputs[i]);
}

double TrajectoryRecord::ClearanceAt(double time) const {
  const auto [i, s] = Bracket(t, time);
  if (s == 0.0 || !std::isfinite(clearance[i]) || !std::isfinite(clearance[i + 1])) {
    return clearance[i];
  }
  return clearance[i] + s * (clearance[i + 1] - clearance[i]);
}

std::vector<double> TrajectoryRecord::Series(const std::string& name) const {
  std::vector<double> out;
  out.reserve(t.size());
  for (size_t k = 0; k < run_schema::kStateColumns.size(); ++k) {
    if (name != run_schema::kStateColumns[k]) continue;
    for (const VehicleState& s : states) {
      out.push_back(k < 3 ? s.position[k] : k < 6 ? s.euler[k - 3] : s.nu[k - 6]);
    }
    return out;
  }
  if (name == run_schema::kTime) return t;
  if (name == run_schema::kClearance) return clearance;
  for (size_t k = 0; k < input_names.size(); ++k) {
    if (name != input_names[k]) continue;
    for (const Eigen::VectorXd& u : inputs) out.push_back(u[k]);
    return out;
  }
  throw CsvError("trajectory: no series named '" + name + "'");
}

Vec3 ObstacleTrack::PositionAt(double time) const {
  const auto [i, s] = Bracket(t, time);
  if (s == 0.0) return positions[i];
  return positions[i] + s * (positions[i + 1] - positions[i]);
}

namespace {

// The last of `steps` (ordered by t) at or before `time`, or null.
template <class Step>
const Step* LastAtOrBefore(const std::vector<Step>& steps, double time) {
  const auto it = std::upper_bound(steps.begin(), steps.end(), time,
                                   [](double value, const Step& s) { return value < s.t; });
  return it == steps.begin() ? nullptr : &*std::prev(it);
}

}  // namespace

const PlanStep* RunRecord::PlanAt(double time) const { return LastAtOrBefore(plan, time); }

const ConstraintStep* RunRecord::ConstraintsAt(double time) const {
  return LastAtOrBefore(constraints, time);
}

const PlanStep* RunRecord::RouteAt(double time) const { return LastAtOrBefore(routes, time); }

Vec3 RunRecord::ObstaclePositionAt(int id, double time, const Vec3& fallback) const {
  const auto it = obstacle_tracks.find(id);
  return it == obstacle_tracks.end() ? fallback : it->second.PositionAt(time);
}

TrajectoryRecord ReadTrajectory(const std::filesystem::path& file) {
  using namespace run_schema;
  const CsvTable table = CsvTable::Read(file);
  if (table.rows() == 0) throw CsvError(table.name() + ":2: no data rows");
  TrajectoryRecord record;
  record.t = table.Numbers(std::string(kTime));
  CheckNonDecreasing(table, record.t);
  for (bool fully_actuated : {false, true}) {
    const std::vector<std::string_view> inputs = InputColumns(fully_actuated);
    if (!table.Has(std::string(inputs.front()))) continue;
    record.input_names.assign(inputs.begin(), inputs.end());
  }
  std::vector<const std::vector<double>*> state_columns;
  for (std::string_view c : kStateColumns) state_columns.push_back(&table.Numbers(std::string(c)));
  const bool has_reference = table.Has(std::string(kReferenceColumns[0]));
  const bool has_clearance = table.Has(std::string(kClearance));
  for (int row = 0; row < table.rows(); ++row) {
    VehicleState s;
    for (int k = 0; k < 3; ++k) {
      s.position[k] = (*state_columns[k])[row];
      s.euler[k] = (*state_columns[3 + k])[row];
    }
    for (int k = 0; k < 6; ++k) s.nu[k] = (*state_columns[6 + k])[row];
    record.states.push_back(s);
    Eigen::VectorXd u(record.input_names.size());
    for (size_t k = 0; k < record.input_names.size(); ++k) {
      u[k] = table.Numbers(record.input_names[k])[row];
    }
    record.inputs.push_back(u);
    record.clearance.push_back(has_clearance ? table.Numbers(std::string(kClearance))[row]
                                             : std::numeric_limits<double>::infinity());
    if (has_reference) record.reference.push_back(Row3(table, "ref_x", "ref_y", "ref_z", row));
  }
  return record;
}

namespace {

// Rows grouped by equal t, ordered within a group by the integer column `order`.
std::vector<PlanStep> ReadPointBlocks(const std::filesystem::path& file, const char* order) {
  const CsvTable table = CsvTable::Read(file);
  const std::vector<double>& t = table.Numbers("t");
  CheckNonDecreasing(table, t);
  std::vector<PlanStep> plan;
  std::vector<std::pair<int, Vec3>> stages;
  for (int row = 0; row < table.rows(); ++row) {
    stages.emplace_back(IntegerAt(table, order, row), Row3(table, "x", "y", "z", row));
    if (row + 1 < table.rows() && t[row + 1] == t[row]) continue;
    std::stable_sort(stages.begin(), stages.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    PlanStep step{t[row], {}};
    for (const auto& [stage, point] : stages) step.points.push_back(point);
    plan.push_back(std::move(step));
    stages.clear();
  }
  return plan;
}

}  // namespace

std::vector<PlanStep> ReadPlan(const std::filesystem::path& file) {
  return ReadPointBlocks(file, "stage");
}

std::vector<PlanStep> ReadRoutes(const std::filesystem::path& file) {
  return ReadPointBlocks(file, "index");
}

namespace {

// A shell's orientation from constraints.csv's quaternion columns, checked to be a unit
// quaternion (within what a hand-edited file's rounding leaves) and normalized. A file without
// any of the columns was written when every shell was axis-aligned: identity.
Eigen::Quaterniond OrientationAt(const CsvTable& table, int row) {
  using run_schema::kConstraintOrientationColumns;
  const bool any =
      std::any_of(kConstraintOrientationColumns.begin(), kConstraintOrientationColumns.end(),
                  [&](std::string_view c) { return table.Has(std::string(c)); });
  if (!any) return Eigen::Quaterniond::Identity();
  double q[4];
  for (size_t k = 0; k < kConstraintOrientationColumns.size(); ++k)
    q[k] = table.Numbers(std::string(kConstraintOrientationColumns[k]))[row];
  Eigen::Quaterniond orientation(q[0], q[1], q[2], q[3]);
  const double norm = orientation.norm();
  if (!(std::abs(norm - 1.0) <= 1e-6)) {
    throw CsvError(table.name() + ":" + std::to_string(table.LineOf(row)) +
                   ": columns 'qw,qx,qy,qz' must be a unit quaternion, got norm " +
                   std::to_string(norm));
  }
  return orientation.normalized();
}

}  // namespace

std::vector<ConstraintStep> ReadConstraints(const std::filesystem::path& file) {
  const CsvTable table = CsvTable::Read(file, {"shape"});
  const std::vector<double>& t = table.Numbers("t");
  CheckNonDecreasing(table, t);
  const std::vector<std::string>& shapes = table.Texts("shape");
  std::vector<ConstraintStep> steps;
  for (int row = 0; row < table.rows(); ++row) {
    if (shapes[row] != "ellipsoid" && shapes[row] != "cylinder") {
      throw CsvError(table.name() + ":" + std::to_string(table.LineOf(row)) +
                     ": column 'shape' must be ellipsoid or cylinder, got '" + shapes[row] + "'");
    }
    if (steps.empty() || steps.back().t != t[row]) steps.push_back({t[row], {}});
    steps.back().shells.push_back({IntegerAt(table, "obstacle", row), shapes[row],
                                   Row3(table, "cx", "cy", "cz", row),
                                   Row3(table, "ax", "ay", "az", row), OrientationAt(table, row)});
  }
  return steps;
}

std::vector<SolveStep> ReadSolves(const std::filesystem::path& file) {
  const CsvTable table = CsvTable::Read(file);
  const std::vector<double>& t = table.Numbers("t");
  CheckNonDecreasing(table, t);
  const std::vector<double>& solve_ms = table.Numbers("solve_ms");
  std::vector<SolveStep> steps;
  for (int row = 0; row < table.rows(); ++row) {
    if (!(solve_ms[row] >= 0.0) || !std::isfinite(solve_ms[row])) {
      throw CsvError(table.name() + ":" + std::to_string(table.LineOf(row)) +
                     ": column 'solve_ms' must be a finite non-negative number, got " +
                     std::to_string(solve_ms[row]));
    }
    steps.push_back({t[row], solve_ms[row], IntegerAt(table, "iterations", row),
                     FlagAt(table, "failed", row), FlagAt(table, "nominal_fallback", row)});
  }
  return steps;
}

std::map<int, ObstacleTrack> ReadObstacleTracks(const std::filesystem::path& file) {
  const CsvTable table = CsvTable::Read(file);
  const std::vector<double>& t = table.Numbers("t");
  CheckNonDecreasing(table, t);
  std::map<int, ObstacleTrack> tracks;
  for (int row = 0; row < table.rows(); ++row) {
    ObstacleTrack& track = tracks[IntegerAt(table, "obstacle", row)];
    track.t.push_back(t[row]);
    track.positions.push_back(Row3(table, "x", "y", "z", row));
  }
  return tracks;
}

RunRecord ReadRunRecord(const std::filesystem::path& run_directory) {
  RunRecord record;
  record.directory = run_directory;
  const std::filesystem::path trajectory = run_directory / run_schema::kTrajectoryFile;
  if (!std::filesystem::exists(trajectory)) {
    throw CsvError(trajectory.string() + ": not found (is this a run directory?)");
  }
  record.trajectory = ReadTrajectory(trajectory);
  if (const auto plan = run_directory / run_schema::kPlanFile; std::filesystem::exists(plan)) {
    record.plan = ReadPlan(plan);
  }
  if (const auto c = run_directory / run_schema::kConstraintsFile; std::filesystem::exists(c)) {
    record.constraints = ReadConstraints(c);
  }
  if (const auto s = run_directory / run_schema::kSolvesFile; std::filesystem::exists(s)) {
    record.solves = ReadSolves(s);
  }
  if (const auto o = run_directory / run_schema::kObstaclesFile; std::filesystem::exists(o)) {
    record.obstacle_tracks = ReadObstacleTracks(o);
  }
  if (const auto r = run_directory / run_schema::kRouteFile; std::filesystem::exists(r)) {
    record.routes = ReadRoutes(r);
  }
  return record;
}

}  // namespace auvsim
