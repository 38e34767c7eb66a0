#pragma once
// Log marginal likelihood of a zero-mean SE-ARD GP (paper eq. 49, with K = K_f + sn^2 I):
//   log p(y | X) = -1/2 y^T K^-1 y - 1/2 log|K| - n/2 log(2 pi),
// and its analytic gradient w.r.t. theta = [log sf, log l_1..log l_d, log sn]:
//   d/dtheta_k = 1/2 tr((alpha alpha^T - K^-1) dK/dtheta_k),  alpha = K^-1 y.
// Cost O(n^3) (Cholesky and K^-1) + O(n^2 d) for the gradient.

#include <Eigen/Core>

#include "control/gp/robust_cholesky.h"
#include "control/gp/se_ard_kernel.h"

namespace auvsim {

// `gradient` (optional) is resized to d + 2. Throws GpError like GpPosterior::Exact.
double LogMarginalLikelihood(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                             const SeArdHyperparameters& hyper, Eigen::VectorXd* gradient,
                             const JitterOptions& jitter = {});

}  // namespace auvsim
