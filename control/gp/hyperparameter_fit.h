#pragma once
// Type-II maximum likelihood for the SE-ARD hyperparameters: maximise eq. 49 over
// theta = [log sf, log l, log sn] inside bounds, with the analytic gradient, from several
// deterministic starts. Solved with Ipopt (already the MPC's solver; bound handling, a robust
// line search and limited-memory BFGS); Ipopt is not thread-safe, so fits run sequentially.

#include <Eigen/Core>

#include "control/gp/robust_cholesky.h"
#include "control/gp/se_ard_kernel.h"

namespace auvsim {

// Bounds for standardised data (unit-variance inputs and outputs).
struct HyperparameterBounds {
  double min_lengthscale = 1e-2;
  double max_lengthscale = 1e3;
  double min_signal_std = 1e-2;
  double max_signal_std = 1e2;
  double min_noise_std = 1e-4;  // floor keeps K + sn^2 I well conditioned
  double max_noise_std = 10.0;
};

struct HyperparameterFitOptions {
  HyperparameterBounds bounds;
  // Start 0 is the data heuristic (l = input std, sf = output std, sn = sf / 10); the others
  // are drawn log-uniformly around it with `seed`.
  int restarts = 3;
  unsigned seed = 1;
  int max_iterations = 100;
  // Ipopt tol on the gradient of the per-point negative log likelihood; much tighter is below
  // the rounding noise of the likelihood and only burns line-search evaluations.
  double tolerance = 1e-5;
  JitterOptions jitter;
};

struct HyperparameterFitResult {
  SeArdHyperparameters hyperparameters;
  double log_marginal_likelihood = 0.0;
  int starts_succeeded = 0;  // Ipopt reported an optimum (or an acceptable point)
  int starts_failed = 0;     // any other Ipopt status; the best point seen is still used
  int evaluations = 0;       // likelihood evaluations (value or value + gradient), all starts
};

// Throws GpError when no start produced a finite likelihood (e.g. every kernel matrix is
// indefinite) or the data are malformed.
HyperparameterFitResult FitHyperparameters(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                           const HyperparameterFitOptions& options = {});

}  // namespace auvsim
