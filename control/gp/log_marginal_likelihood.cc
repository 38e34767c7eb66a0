#include "control/gp/log_marginal_likelihood.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "control/gp/gp_error.h"

namespace auvsim {

double LogMarginalLikelihood(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                             const SeArdHyperparameters& hyper, Eigen::VectorXd* gradient,
                             const JitterOptions& jitter) {
  const Eigen::Index n = x.rows();
  const Eigen::Index d = x.cols();
  if (n == 0 || n != y.size() || !x.allFinite() || !y.allFinite()) {
    std::ostringstream problem;
    problem << "likelihood needs finite data with one output per input row (" << n << " inputs, "
            << y.size() << " outputs)";
    throw GpError(problem.str());
  }
  CheckHyperparameters(hyper, static_cast<int>(d));
  const Eigen::MatrixXd kf = SeArdKernelMatrix(x, x, hyper);
  Eigen::MatrixXd k = kf;
  const double noise_variance = hyper.noise_std * hyper.noise_std;
  k.diagonal().array() += noise_variance;
  const CholeskyResult cholesky = RobustCholesky(k, jitter);
  const Eigen::VectorXd alpha = cholesky.llt.solve(y);
  const double log_determinant = 2.0 * cholesky.llt.matrixLLT().diagonal().array().log().sum();
  const double value = -0.5 * y.dot(alpha) - 0.5 * log_determinant -
                       0.5 * static_cast<double>(n) * std::log(2.0 * std::numbers::pi);
  if (gradient == nullptr) return value;

  // W = alpha alpha^T - K^-1 (symmetric); only the lower triangle is used below.
  Eigen::MatrixXd w = -cholesky.llt.solve(Eigen::MatrixXd::Identity(n, n));
  w.noalias() += alpha * alpha.transpose();
  const Eigen::ArrayXd inverse_squared_lengthscales = hyper.lengthscales.array().square().inverse();

  gradient->setZero(d + 2);
  Eigen::VectorXd lengthscale_terms = Eigen::VectorXd::Zero(d);
  double signal_term = 0.0;
  for (Eigen::Index col = 0; col < n; ++col) {
    for (Eigen::Index row = col; row < n; ++row) {
      // Off-diagonal pairs appear twice in the trace; the diagonal once.
      const double weight = (row == col ? 1.0 : 2.0) * w(row, col) * kf(row, col);
      signal_term += weight;
      if (row == col) continue;
      for (Eigen::Index j = 0; j < d; ++j) {
        const double diff = x(row, j) - x(col, j);
        lengthscale_terms(j) += weight * diff * diff;
      }
    }
  }
  // dK/dlog sf = 2 K_f; dK/dlog l_j = K_f .* (x_j - x_j')^2 / l_j^2; dK/dlog sn = 2 sn^2 I.
  (*gradient)(0) = signal_term;
  gradient->segment(1, d) =
      0.5 * (lengthscale_terms.array() * inverse_squared_lengthscales).matrix();
  (*gradient)(d + 1) = w.diagonal().sum() * noise_variance;
  return value;
}

}  // namespace auvsim
