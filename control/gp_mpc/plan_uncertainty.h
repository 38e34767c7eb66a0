#pragma once
// Cautious obstacle constraints for GP-MPC (beyond the paper; after Hewing, Kabzan and
// Zeilinger 2020, linearized propagation): the state covariance along a plan,
//   Sigma_0 = 0,   Sigma_{k+1} = A_k Sigma_k A_k^T + E diag(var_GP(z_k)) E^T,
// where A_k = d x_{k+1} / d x_k of the GP-MPC step (nominal + GP mean) at the plan's stage k,
// var_GP the GP's latent variance at the stage's GP input z_k and E places GP output o on
// state velocity_indices[o]. What the constraints need is the position spread: per stage, the
// standard deviation along the position block's worst direction (sqrt of its largest
// eigenvalue), by which each obstacle is grown times the chosen number of sigmas.

#include <vector>

#include <Eigen/Core>

#include "control/gp/gp_model.h"

namespace auvsim {

struct ResidualLayout;

struct PlanStage {
  Eigen::VectorXd x, u;  // model state and input at stage k
  Eigen::MatrixXd A;     // d x_{k+1} / d x_k there (nx x nx)
};

// Returns stages.size() + 1 standard deviations (m), the first 0. `position_indices` are the
// state indices of the position coordinates (2 or 3).
std::vector<double> PositionStdAlongPlan(const std::vector<PlanStage>& stages, const GpModel& gp,
                                         const ResidualLayout& layout,
                                         const std::vector<int>& position_indices);

}  // namespace auvsim
