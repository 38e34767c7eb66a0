#include "engine/sim/saturation_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace auvsim {
namespace {

// Within this fraction of the range from a limit counts as at the limit.
constexpr double kAtLimitFraction = 1e-6;

}  // namespace

SaturationMonitor::SaturationMonitor(const ActuationSpec& a) {
  if (a.kind == "fully_actuated") {
    const char* names[] = {"tau_x", "tau_y", "tau_z", "tau_k", "tau_m", "tau_n"};
    for (int i = 0; i < 6; ++i) channels_.push_back({names[i], a.tau_min[i], a.tau_max[i]});
  } else {
    channels_.push_back({"thrust", a.thrust.min, a.thrust.max});
    channels_.push_back({"rudder", a.rudder.min, a.rudder.max});
    channels_.push_back({"stern", a.stern.min, a.stern.max});
  }
}

void SaturationMonitor::Observe(double t, double dt, const Eigen::VectorXd& applied) {
  for (size_t i = 0; i < channels_.size() && i < static_cast<size_t>(applied.size()); ++i) {
    Channel& c = channels_[i];
    const double tolerance = kAtLimitFraction * std::max(c.max - c.min, 1e-12);
    // A zero lower limit (thrust off) is a resting state, not lost authority.
    const bool at_max = applied[i] >= c.max - tolerance;
    const bool at_min = c.min != 0.0 && applied[i] <= c.min + tolerance;
    if (at_max || at_min) {
      c.saturated_s += dt;
      c.run_s += dt;
      if (c.run_s > c.longest_s) {
        c.longest_s = c.run_s;
        c.longest_end_t = t;
      }
    } else {
      c.run_s = 0.0;
    }
  }
}

std::vector<std::string> SaturationMonitor::Report(double sim_time, RunMetrics* metrics) const {
  std::vector<std::string> warnings;
  auto& group = metrics->controller_metrics["actuators"];
  for (const Channel& c : channels_) {
    group[c.name + ".saturated_fraction"] = sim_time > 0.0 ? c.saturated_s / sim_time : 0.0;
    group[c.name + ".longest_saturated_s"] = c.longest_s;
    if (c.longest_s > kLongSaturationS) {
      char line[160];
      std::snprintf(line, sizeof(line),
                    "warning: %s stayed at its limit for %.1f s (until t = %.1f s), %.0f %% of "
                    "the run",
                    c.name.c_str(), c.longest_s, c.longest_end_t,
                    100.0 * c.saturated_s / std::max(sim_time, 1e-12));
      warnings.push_back(line);
    }
  }
  return warnings;
}

}  // namespace auvsim
