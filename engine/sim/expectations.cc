#include "engine/sim/expectations.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace auvsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Format(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

// The `stat` of `variable` over rows with from <= t <= to; NaN when no row qualifies.
double StateStatistic(const StateExpectationSpec& e, const TrajectoryTable& trajectory) {
  const int column = trajectory.Column(e.variable);
  const int time = trajectory.Column("t");
  if (column < 0 || time < 0) return kNaN;
  double sum = 0.0, low = kInf, high = -kInf, last = kNaN;
  size_t count = 0;
  for (size_t row = 0; row < trajectory.rows(); ++row) {
    const double t = trajectory.At(row, time);
    if (t < e.from || t > e.to) continue;
    const double value = trajectory.At(row, column);
    sum += value;
    low = std::min(low, value);
    high = std::max(high, value);
    last = value;
    ++count;
  }
  if (count == 0) return kNaN;
  if (e.stat == "mean") return sum / static_cast<double>(count);
  if (e.stat == "min") return low;
  if (e.stat == "max") return high;
  return last;
}

std::string StateName(size_t index, const StateExpectationSpec& e) {
  std::ostringstream s;
  s << "states[" << index << "]: " << e.stat << ' ' << e.variable << " over [" << e.from << ", "
    << e.to << "] s";
  return s.str();
}

}  // namespace

std::vector<ExpectationResult> EvaluateExpectations(const ExpectSpec& expect, const RunMetrics& m,
                                                    const TrajectoryTable& trajectory) {
  std::vector<ExpectationResult> results;
  if (expect.collisions) {
    results.push_back({"collisions", "<= " + std::to_string(*expect.collisions),
                       static_cast<double>(m.collisions), m.collisions <= *expect.collisions});
  }
  if (expect.goal_reached) {
    const bool reached = m.goal_reached.value_or(false);
    results.push_back({"goal_reached", *expect.goal_reached ? "true" : "false", reached ? 1.0 : 0.0,
                       m.goal_reached.has_value() && reached == *expect.goal_reached});
  }
  if (expect.max_tracking_error_m) {
    const double actual = m.tracking_error_mean_m.value_or(kNaN);
    results.push_back({"max_tracking_error_m", "mean <= " + Format(*expect.max_tracking_error_m),
                       actual, std::isfinite(actual) && actual <= *expect.max_tracking_error_m});
  }
  if (expect.min_clearance_m) {
    const double actual = m.min_clearance_m.value_or(kNaN);
    results.push_back({"min_clearance_m", ">= " + Format(*expect.min_clearance_m), actual,
                       std::isfinite(actual) && actual >= *expect.min_clearance_m});
  }
  if (expect.max_mpc_failures) {
    double failures = kNaN;
    if (auto group = m.controller_metrics.find("mpc"); group != m.controller_metrics.end()) {
      if (auto f = group->second.find("failures"); f != group->second.end()) failures = f->second;
    }
    results.push_back({"max_mpc_failures", "<= " + std::to_string(*expect.max_mpc_failures),
                       failures, std::isfinite(failures) && failures <= *expect.max_mpc_failures});
  }
  for (size_t i = 0; i < expect.states.size(); ++i) {
    const StateExpectationSpec& e = expect.states[i];
    const double actual = StateStatistic(e, trajectory);
    results.push_back({StateName(i, e), "in [" + Format(e.min) + ", " + Format(e.max) + "]", actual,
                       std::isfinite(actual) && actual >= e.min && actual <= e.max});
  }
  const bool aborted = m.stop_reason == "aborted";
  if (expect.mission_aborted || aborted) {
    const bool expected = expect.mission_aborted.value_or(false);
    results.push_back(
        {"mission_aborted", expected ? "true" : "false", aborted ? 1.0 : 0.0, aborted == expected});
  }
  if (expect.min_collisions) {
    results.push_back({"min_collisions", ">= " + std::to_string(*expect.min_collisions),
                       static_cast<double>(m.collisions), m.collisions >= *expect.min_collisions});
  }
  // A run the world expects to be aborted is complete when it is.
  if (!m.completed && !(aborted && expect.mission_aborted.value_or(false))) {
    results.push_back({"completed", "true", 0.0, false});
  }
  return results;
}

}  // namespace auvsim
