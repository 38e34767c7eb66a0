#include "control/mpc/soft_state_rows.h"

#include <algorithm>
#include <cmath>

namespace auvsim {

SoftStateRows::SoftStateRows(const MpcConfig& config, int depth_state, int pitch_state)
    : pitch_state_(pitch_state) {
  if (config.soft_state_bounds) {
    for (int i = 0; i < static_cast<int>(config.state_min.size()); ++i) {
      if (std::isfinite(config.state_min[i])) {
        rows_.push_back(
            {Kind::kLower, i, config.state_min[i], 0.0, config.state_bound_penalty, {i}});
      }
      if (std::isfinite(config.state_max[i])) {
        rows_.push_back(
            {Kind::kUpper, i, config.state_max[i], 0.0, config.state_bound_penalty, {i}});
      }
    }
  }
  if (depth_state >= 0 && std::isfinite(config.seabed_max_z)) {
    std::vector<double> ends = config.hull_axis_ends;
    // Without pitch both ends sit at the CB's depth: one row says it all.
    if (pitch_state < 0 || ends.empty()) ends = {0.0};
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    for (double e : ends) {
      std::vector<int> states = {depth_state};
      if (pitch_state >= 0) states.push_back(pitch_state);
      rows_.push_back(
          {Kind::kSeabed, depth_state, config.seabed_max_z, e, config.slack_penalty, states});
    }
  }
}

double SoftStateRows::Value(int r, const double* x, const Eigen::VectorXd& x0) const {
  const Row& row = rows_[r];
  switch (row.kind) {
    case Kind::kLower:
      return x[row.state] - std::min(row.limit, x0[row.state]);
    case Kind::kUpper:
      return std::max(row.limit, x0[row.state]) - x[row.state];
    case Kind::kSeabed:
      break;
  }
  const double lift = pitch_state_ >= 0 ? row.axis_end * std::sin(x[pitch_state_]) : 0.0;
  return row.limit - (x[row.state] - lift);
}

void SoftStateRows::Gradient(int r, const double* x, double* gradient) const {
  const Row& row = rows_[r];
  switch (row.kind) {
    case Kind::kLower:
      gradient[0] = 1.0;
      return;
    case Kind::kUpper:
      gradient[0] = -1.0;
      return;
    case Kind::kSeabed:
      break;
  }
  gradient[0] = -1.0;
  if (pitch_state_ >= 0) gradient[1] = row.axis_end * std::cos(x[pitch_state_]);
}

double SoftStateRows::PitchCurvature(int r, const double* x) const {
  const Row& row = rows_[r];
  if (row.kind != Kind::kSeabed || pitch_state_ < 0) return 0.0;
  return -row.axis_end * std::sin(x[pitch_state_]);
}

}  // namespace auvsim
