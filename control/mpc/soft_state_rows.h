#pragma once
// The MPC's soft constraints on one stage's predicted state, shared by the Ipopt NLP and the SQP
// step's QP (control/mpc/mpc_nlp_impl.h). Each row is c(x) + s >= 0 with a slack s >= 0 of its
// own, costing penalty * (s + s^2):
//   soft state bounds (MpcConfig::soft_state_bounds): x_i - min_i and max_i - x_i per finite
//     bound, relaxed to the measured state as the hard bounds are (a state already outside keeps
//     that level allowed), penalty MpcConfig::state_bound_penalty;
//   the seabed half-space (MpcConfig::seabed_max_z, models with a z state): for each end e of the
//     hull's axis segment, seabed_max_z - (z - e sin(theta)), the end's depth. The capsule's
//     lowest point is the bottom of one end's sphere whatever the roll, so the two rows hold the
//     whole hull off the seabed; penalty MpcConfig::slack_penalty, as the obstacle rows.
// c is linear in x but for sin(theta): a row's gradient has one or two entries and its Hessian
// at most the (theta, theta) one.

#include <vector>

#include <Eigen/Core>

#include "control/mpc/mpc_problem.h"

namespace auvsim {

class SoftStateRows {
 public:
  // `depth_state`, `pitch_state`: the model's z and theta indices (-1 when not a state).
  SoftStateRows(const MpcConfig& config, int depth_state, int pitch_state);

  int size() const { return static_cast<int>(rows_.size()); }
  bool IsSeabed(int r) const { return rows_[r].kind == Kind::kSeabed; }
  double Penalty(int r) const { return rows_[r].penalty; }
  // The states row r depends on, in the order of Gradient's entries.
  const std::vector<int>& States(int r) const { return rows_[r].states; }

  // c_r(x); `x0` is the measured state the bounds are relaxed to.
  double Value(int r, const double* x, const Eigen::VectorXd& x0) const;
  // d c_r / d x[States(r)[a]] into gradient[a].
  void Gradient(int r, const double* x, double* gradient) const;
  // d^2 c_r / d theta^2 (0 but for a seabed row on a model with pitch).
  double PitchCurvature(int r, const double* x) const;

 private:
  enum class Kind { kLower, kUpper, kSeabed };
  struct Row {
    Kind kind = Kind::kLower;
    int state = -1;         // the bounded state (kLower, kUpper)
    double limit = 0.0;     // the bound, or seabed_max_z
    double axis_end = 0.0;  // kSeabed: the axis end's offset along body x (m)
    double penalty = 0.0;
    std::vector<int> states;
  };
  int pitch_state_ = -1;
  std::vector<Row> rows_;
};

}  // namespace auvsim
