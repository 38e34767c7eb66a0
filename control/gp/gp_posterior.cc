#include "control/gp/gp_posterior.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "control/gp/gp_error.h"

namespace auvsim {
namespace {

void CheckData(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
               const SeArdHyperparameters& hyper) {
  std::ostringstream problem;
  if (x.rows() == 0) {
    problem << "no training data";
  } else if (x.rows() != y.size()) {
    problem << "training inputs have " << x.rows() << " rows but outputs have " << y.size();
  } else if (!x.allFinite() || !y.allFinite()) {
    problem << "training data has a non-finite value";
  }
  if (!problem.str().empty()) throw GpError(problem.str());
  CheckHyperparameters(hyper, static_cast<int>(x.cols()));
}

}  // namespace

GpPosterior::GpPosterior(const SeArdHyperparameters& hyper, const Eigen::MatrixXd& basis)
    : hyper_(hyper),
      signal_variance_(hyper.signal_std * hyper.signal_std),
      inverse_lengthscales_(hyper.lengthscales.cwiseInverse()) {
  scaled_basis_ = basis.array().rowwise() * inverse_lengthscales_.transpose().array();
  basis_by_input_ = scaled_basis_.transpose();
}

GpPosterior GpPosterior::Exact(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                               const SeArdHyperparameters& hyper, const JitterOptions& jitter) {
  CheckData(x, y, hyper);
  GpPosterior posterior(hyper, x);
  Eigen::MatrixXd k = SeArdKernelMatrix(x, x, hyper);
  k.diagonal().array() += posterior.noise_variance();
  CholeskyResult cholesky = RobustCholesky(k, jitter);
  posterior.jitter_ = cholesky.jitter;
  posterior.weights_ = cholesky.llt.solve(y);
  posterior.first_factor_ = cholesky.llt.matrixL();
  return posterior;
}

GpPosterior GpPosterior::Fitc(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                              const Eigen::MatrixXd& inducing, const SeArdHyperparameters& hyper,
                              const JitterOptions& jitter) {
  CheckData(x, y, hyper);
  if (inducing.rows() == 0 || inducing.cols() != x.cols() || !inducing.allFinite()) {
    std::ostringstream problem;
    problem << "inducing inputs must be a finite non-empty "
            << "Mx" << x.cols() << " matrix, got " << inducing.rows() << "x" << inducing.cols();
    throw GpError(problem.str());
  }
  GpPosterior posterior(hyper, inducing);
  CholeskyResult kuu = RobustCholesky(SeArdKernelMatrix(inducing, inducing, hyper), jitter);
  posterior.first_factor_ = kuu.llt.matrixL();
  const Eigen::MatrixXd& l_uu = posterior.first_factor_;
  const Eigen::MatrixXd v =
      l_uu.triangularView<Eigen::Lower>().solve(SeArdKernelMatrix(inducing, x, hyper));  // M x n
  // FITC diagonal correction; >= sn^2 even when rounding makes Kff - Qff slightly negative.
  const Eigen::ArrayXd diagonal =
      (posterior.signal_variance_ - v.colwise().squaredNorm().transpose().array()).max(0.0) +
      posterior.noise_variance();
  const Eigen::MatrixXd v_scaled = v.array().rowwise() * diagonal.inverse().sqrt().transpose();
  Eigen::MatrixXd a = v_scaled * v_scaled.transpose();
  a.diagonal().array() += 1.0;
  CholeskyResult a_cholesky = RobustCholesky(a, jitter);
  posterior.second_factor_ = a_cholesky.llt.matrixL();
  posterior.jitter_ = std::max(kuu.jitter, a_cholesky.jitter);
  const Eigen::MatrixXd& l_a = posterior.second_factor_;
  const Eigen::VectorXd beta =
      l_a.triangularView<Eigen::Lower>().solve(v * (y.array() / diagonal).matrix());
  posterior.weights_ = l_uu.transpose().triangularView<Eigen::Upper>().solve(
      l_a.transpose().triangularView<Eigen::Upper>().solve(beta));
  return posterior;
}

void GpPosterior::KernelTerms(const Eigen::Ref<const Eigen::VectorXd>& x, double* scaled_x,
                              double* terms) const {
  const Eigen::Index d = scaled_basis_.cols();
  const Eigen::Index count = scaled_basis_.rows();
  for (Eigen::Index j = 0; j < d; ++j) scaled_x[j] = x(j) * inverse_lengthscales_(j);
  // Input by input over all basis points (the loop over them vectorises); each point's squared
  // distance is still summed over the inputs in order.
  std::fill(terms, terms + count, 0.0);
  for (Eigen::Index j = 0; j < d; ++j) {
    const double* z = basis_by_input_.row(j).data();
    const double xj = scaled_x[j];
    for (Eigen::Index i = 0; i < count; ++i) {
      const double diff = xj - z[i];
      terms[i] += diff * diff;
    }
  }
  // exp rounds to +0 below this: the call (and its slow underflow path) can be skipped.
  constexpr double kExpUnderflow = -746.0;
  for (Eigen::Index i = 0; i < count; ++i) {
    const double exponent = -0.5 * terms[i];
    terms[i] = weights_(i) * (exponent < kExpUnderflow ? 0.0 : std::exp(exponent));
  }
}

double GpPosterior::Mean(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  thread_local Eigen::VectorXd scaled_x, terms;
  scaled_x.resize(scaled_basis_.cols());
  terms.resize(scaled_basis_.rows());
  KernelTerms(x, scaled_x.data(), terms.data());
  double mean = 0.0;
  for (Eigen::Index i = 0; i < terms.size(); ++i) mean += terms(i);
  return signal_variance_ * mean;
}

double GpPosterior::MeanAndGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                                    Eigen::Ref<Eigen::VectorXd> gradient) const {
  const Eigen::Index d = scaled_basis_.cols();
  thread_local Eigen::VectorXd scaled_x, terms;
  scaled_x.resize(d);
  terms.resize(scaled_basis_.rows());
  KernelTerms(x, scaled_x.data(), terms.data());
  gradient.setZero();
  double mean = 0.0;
  for (Eigen::Index i = 0; i < terms.size(); ++i) {
    const double* z = scaled_basis_.row(i).data();
    const double term = terms(i);
    mean += term;
    // d/dx_j exp(-1/2 |x/l - z/l|^2) = -(x_j/l_j - z_j/l_j) / l_j * exp(...)
    for (Eigen::Index j = 0; j < d; ++j) gradient(j) -= term * (scaled_x(j) - z[j]);
  }
  gradient.array() *= signal_variance_ * inverse_lengthscales_.array();
  return signal_variance_ * mean;
}

double GpPosterior::DerivativeFactors(const Eigen::Ref<const Eigen::VectorXd>& x,
                                      Eigen::Ref<Eigen::MatrixXd> differences,
                                      Eigen::Ref<Eigen::VectorXd> terms) const {
  thread_local Eigen::VectorXd scaled_x;
  scaled_x.resize(scaled_basis_.cols());
  KernelTerms(x, scaled_x.data(), terms.data());
  for (Eigen::Index j = 0; j < differences.cols(); ++j) {
    differences.col(j).array() =
        (scaled_x(j) - basis_by_input_.row(j).transpose().array()) * inverse_lengthscales_(j);
  }
  double sum_terms = 0.0;
  for (Eigen::Index i = 0; i < terms.size(); ++i) sum_terms += terms(i);
  return sum_terms;
}

double GpPosterior::MeanGradientHessian(const Eigen::Ref<const Eigen::VectorXd>& x,
                                        Eigen::Ref<Eigen::VectorXd> gradient,
                                        Eigen::Ref<Eigen::MatrixXd> hessian) const {
  // The Hessian as A^T diag(t) A: one matrix product instead of M rank-one updates. The
  // scratch is per thread and keeps its size, so repeated calls do not allocate.
  const Eigen::Index d = scaled_basis_.cols();
  const Eigen::Index count = scaled_basis_.rows();
  thread_local Eigen::MatrixXd differences, weighted;
  thread_local Eigen::VectorXd terms;
  differences.resize(count, d);
  weighted.resize(count, d);
  terms.resize(count);
  const double sum_terms = DerivativeFactors(x, differences, terms);
  weighted.noalias() = terms.asDiagonal() * differences;
  gradient.noalias() = -signal_variance_ * (differences.transpose() * terms);
  hessian.noalias() = differences.transpose() * weighted;
  hessian.diagonal().array() -= sum_terms * inverse_lengthscales_.array().square();
  hessian *= signal_variance_;
  return signal_variance_ * sum_terms;
}

Eigen::VectorXd GpPosterior::KernelVector(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const Eigen::RowVectorXd xs = x.cwiseProduct(inverse_lengthscales_).transpose();
  Eigen::VectorXd k(scaled_basis_.rows());
  for (Eigen::Index i = 0; i < scaled_basis_.rows(); ++i) {
    k(i) = signal_variance_ * std::exp(-0.5 * (xs - scaled_basis_.row(i)).squaredNorm());
  }
  return k;
}

double GpPosterior::Variance(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const Eigen::VectorXd projected =
      first_factor_.triangularView<Eigen::Lower>().solve(KernelVector(x));
  double variance = signal_variance_ - projected.squaredNorm();
  if (second_factor_.size() > 0) {
    variance += second_factor_.triangularView<Eigen::Lower>().solve(projected).squaredNorm();
  }
  return std::max(variance, 0.0);  // rounding can push a tiny variance below zero
}

}  // namespace auvsim
