#pragma once
// The figures of one run, written to metrics.json. Key names are part of the interface
// (later tools and CI read them): world, controller, seed, sim_time_s, steps, wall_time_s,
// real_time_factor, collisions, min_clearance_m, goal_reached, final_goal_distance_m,
// tracking_error_m {mean, max, window_start_s}, aborted {t, reason}, expectations {...};
// controllers add theirs.

#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/types.h"

namespace auvsim {

struct ExpectationResult {
  std::string name;      // e.g. "collisions", "states[0]: mean u over [40, 60] s"
  std::string expected;  // e.g. "== 0", "in [1.53, 1.56]"
  double actual = 0.0;   // NaN when the quantity is not available
  bool ok = false;
};

struct ClearanceEvent {
  double t = 0.0;
  int obstacle = -1;             // index in WorldSpec::obstacles, -1 = seabed
  Vec3 position = Vec3::Zero();  // vehicle CB at that time
};

struct RunMetrics {
  std::string world;
  std::string controller;
  unsigned seed = 0;
  bool completed = false;
  std::string stop_reason;  // "duration", "goal", "interrupted", "fault", "aborted"
  double sim_time_s = 0.0;
  long steps = 0;  // physics substeps
  long control_steps = 0;
  double wall_time_s = 0.0;
  int collisions = 0;  // contact events (clear -> touching transitions)
  int clearance_checks = 0;
  std::optional<double> min_clearance_m;  // absent without obstacles or seabed
  ClearanceEvent min_clearance_at;
  std::vector<ClearanceEvent> collision_events;
  std::optional<bool> goal_reached;  // absent without a goal
  std::optional<double> time_to_goal_s;
  std::optional<double> final_goal_distance_m;
  std::optional<double> tracking_error_mean_m;  // absent without a reference
  std::optional<double> tracking_error_max_m;
  double tracking_window_start_s = 0.0;
  std::optional<double> fault_time_s;
  std::string fault;
  std::string abort_reason;  // why the controller gave up the mission (stop_reason "aborted")
  // Controller figures, e.g. {"mpc": {"solves": 100, "solve_ms.median": 3.1}}.
  std::map<std::string, std::map<std::string, double>> controller_metrics;
  std::vector<ExpectationResult> expectations;

  bool AllExpectationsHold() const;
  double real_time_factor() const { return wall_time_s > 0.0 ? sim_time_s / wall_time_s : 0.0; }
};

std::string MetricsToJson(const RunMetrics& metrics);

// Every scalar of a parsed metrics.json (an object) with its dotted key ("tracking_error_m.mean",
// "mpc.solve_ms.median"), in file order; lists such as collision_events are left out. The
// reading side of MetricsToJson's nesting, for tables of runs (sweep results, run reports).
void ForEachMetricScalar(
    const nlohmann::ordered_json& metrics,
    const std::function<void(const std::string& key, const nlohmann::ordered_json& value)>& visit);

}  // namespace auvsim
