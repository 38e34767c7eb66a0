#include "control/gp/robust_cholesky.h"

#include <cmath>
#include <sstream>

#include "control/gp/gp_error.h"

namespace auvsim {

CholeskyResult RobustCholesky(const Eigen::MatrixXd& matrix, const JitterOptions& options) {
  const Eigen::Index n = matrix.rows();
  if (n != matrix.cols()) {
    std::ostringstream message;
    message << "kernel matrix is not square (" << n << "x" << matrix.cols() << ")";
    throw GpError(message.str());
  }
  if (!matrix.allFinite()) {
    std::ostringstream message;
    message << "kernel matrix (" << n << "x" << n << ") has a non-finite entry";
    throw GpError(message.str());
  }
  CholeskyResult result;
  result.llt.compute(matrix);
  if (result.llt.info() == Eigen::Success) return result;

  const double diagonal_scale = n > 0 ? std::abs(matrix.diagonal().mean()) : 1.0;
  const double scale = diagonal_scale > 0.0 ? diagonal_scale : 1.0;
  double largest_tried = 0.0;
  for (double relative = options.initial_relative;
       relative <= options.max_relative * (1.0 + 1e-12) && relative > 0.0; relative *= 10.0) {
    const double jitter = relative * scale;
    largest_tried = jitter;
    Eigen::MatrixXd jittered = matrix;
    jittered.diagonal().array() += jitter;
    result.llt.compute(jittered);
    if (result.llt.info() == Eigen::Success) {
      result.jitter = jitter;
      return result;
    }
  }
  std::ostringstream message;
  message << "kernel matrix (" << n << "x" << n
          << ") is not positive definite even with diagonal jitter " << largest_tried
          << " (relative " << options.max_relative
          << " of the mean diagonal); check for duplicate inputs or a too small noise level";
  throw GpError(message.str());
}

}  // namespace auvsim
