#include "control/gp/se_ard_kernel.h"

#include <cmath>
#include <sstream>

#include "control/gp/gp_error.h"

namespace auvsim {

Eigen::VectorXd SeArdHyperparameters::ToLog() const {
  const int d = dimension();
  Eigen::VectorXd theta(d + 2);
  theta(0) = std::log(signal_std);
  theta.segment(1, d) = lengthscales.array().log().matrix();
  theta(d + 1) = std::log(noise_std);
  return theta;
}

SeArdHyperparameters SeArdHyperparameters::FromLog(const Eigen::VectorXd& theta) {
  const Eigen::Index d = theta.size() - 2;
  SeArdHyperparameters hyper;
  hyper.signal_std = std::exp(theta(0));
  hyper.lengthscales = theta.segment(1, d).array().exp().matrix();
  hyper.noise_std = std::exp(theta(d + 1));
  return hyper;
}

void CheckHyperparameters(const SeArdHyperparameters& hyper, int dimension) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  std::ostringstream problem;
  if (hyper.dimension() != dimension) {
    problem << "hyperparameters have " << hyper.dimension() << " lengthscales for " << dimension
            << " inputs";
  } else if (!positive(hyper.signal_std)) {
    problem << "signal std must be positive and finite, got " << hyper.signal_std;
  } else if (!positive(hyper.noise_std)) {
    problem << "noise std must be positive and finite, got " << hyper.noise_std;
  } else {
    for (int j = 0; j < dimension; ++j) {
      if (!positive(hyper.lengthscales(j))) {
        problem << "lengthscale " << j << " must be positive and finite, got "
                << hyper.lengthscales(j);
        break;
      }
    }
  }
  if (!problem.str().empty()) throw GpError(problem.str());
}

Eigen::MatrixXd SeArdKernelMatrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                  const SeArdHyperparameters& hyper) {
  // Direct differences (not |a|^2 + |b|^2 - 2 a.b): exact zeros on duplicates, and the same
  // arithmetic as the posterior's per-point evaluation. Points as columns for contiguous access.
  const Eigen::VectorXd inverse_lengthscales = hyper.lengthscales.cwiseInverse();
  const Eigen::MatrixXd as = (a.transpose().array().colwise() * inverse_lengthscales.array());
  const bool symmetric = &a == &b;
  const Eigen::MatrixXd bs =
      symmetric ? Eigen::MatrixXd()
                : Eigen::MatrixXd(b.transpose().array().colwise() * inverse_lengthscales.array());
  const Eigen::MatrixXd& bref = symmetric ? as : bs;
  const double sf2 = hyper.signal_std * hyper.signal_std;
  Eigen::MatrixXd k(a.rows(), b.rows());
  for (Eigen::Index j = 0; j < b.rows(); ++j) {
    for (Eigen::Index i = symmetric ? j : 0; i < a.rows(); ++i) {
      k(i, j) = sf2 * std::exp(-0.5 * (as.col(i) - bref.col(j)).squaredNorm());
      if (symmetric) k(j, i) = k(i, j);
    }
  }
  return k;
}

}  // namespace auvsim
