#pragma once
// Decides when the hull's clearance must be measured and keeps the run's clearance figures.
// Soundness: after a measurement c, no hull point can reach an obstacle before the integral of
// the relative speed bound (hull point speed |v| + |omega| * reach, plus the fastest obstacle)
// has used up c. That integral is accumulated every substep (cheap) and a real measurement is
// made only when less than kResolution of it is left; near contact the hull is measured every
// substep, at interpolated poses so that it never moves more than kResolution between checks.

#include <optional>

#include "engine/collision/hull_clearance.h"
#include "engine/record/metrics.h"
#include "engine/world/world.h"

namespace auvsim {

class ClearanceScheduler {
 public:
  static constexpr double kResolution = 0.01;  // m

  explicit ClearanceScheduler(const World& world);

  bool active() const { return active_; }
  // Measures now (start of the run or an output row); returns the clearance.
  double Measure(double t, const VehicleState& state, const ObstacleStates& obstacles);
  // Called after every substep of length h with the states before and after it.
  void AfterSubstep(double t, double h, const VehicleState& before, const VehicleState& after,
                    const ObstacleStates& obstacles);
  void Report(RunMetrics* metrics) const;
  // Contact events so far (clear -> touching transitions).
  int collisions() const { return collisions_; }

 private:
  void Record(double t, const VehicleState& state, const ClearanceSample& sample);
  double SpeedBound(const VehicleState& state) const;

  HullClearance query_;
  bool active_;
  double hull_reach_;  // farthest hull point from the CB, m
  double max_obstacle_speed_;
  double budget_ = 0.0;  // distance the hull may still travel before the next check
  bool in_contact_ = false;
  int checks_ = 0;
  int collisions_ = 0;
  std::optional<double> min_clearance_;
  ClearanceEvent min_at_;
  std::vector<ClearanceEvent> events_;
};

}  // namespace auvsim
