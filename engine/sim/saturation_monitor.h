#pragma once
// Watches the applied actuator values for time spent pinned at a limit. A controller that sits
// on a limit for long has lost authority (the plant is not doing what it planned), which users
// want to hear about rather than discover in a plot.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/record/metrics.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

class SaturationMonitor {
 public:
  // Continuous saturation longer than this is reported in run.log.
  static constexpr double kLongSaturationS = 10.0;

  explicit SaturationMonitor(const ActuationSpec& actuation);
  // `applied` held for `dt` seconds ending at time t.
  void Observe(double t, double dt, const Eigen::VectorXd& applied);
  // Adds "actuators": {"<name>.saturated_fraction", "<name>.longest_saturated_s"} and returns
  // one warning line per actuator that stayed saturated longer than kLongSaturationS.
  std::vector<std::string> Report(double sim_time, RunMetrics* metrics) const;

 private:
  struct Channel {
    std::string name;
    double min, max;
    double saturated_s = 0.0;
    double run_s = 0.0;  // current continuous saturation
    double longest_s = 0.0;
    double longest_end_t = 0.0;
  };
  std::vector<Channel> channels_;
};

}  // namespace auvsim
