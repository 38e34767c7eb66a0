// Log marginal likelihood (eq. 49): value against the textbook formula, analytic gradient
// against central finite differences, and maximum-likelihood recovery of known hyperparameters.

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "control/gp/gp_error.h"
#include "control/gp/hyperparameter_fit.h"
#include "control/gp/log_marginal_likelihood.h"
#include "control/gp/se_ard_kernel.h"
#include "control/gp/seeded_uniform.h"

namespace auvsim {
namespace {

Eigen::MatrixXd UniformInputs(int n, int d, double half_width, unsigned seed) {
  std::mt19937 generator(seed);
  Eigen::MatrixXd x(n, d);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) x(i, j) = half_width * (2.0 * SeededUniform(&generator) - 1.0);
  }
  return x;
}

Eigen::VectorXd StandardNormals(int n, unsigned seed) {
  // Box-Muller on the platform-independent uniforms.
  std::mt19937 generator(seed);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) {
    const double u1 = SeededUniform(&generator);
    const double u2 = SeededUniform(&generator);
    z(i) = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  return z;
}

// y = f + sn * eps with f drawn from the GP prior of `hyper`.
Eigen::VectorXd SampleFromPrior(const Eigen::MatrixXd& x, const SeArdHyperparameters& hyper,
                                unsigned seed) {
  const int n = static_cast<int>(x.rows());
  Eigen::MatrixXd k = SeArdKernelMatrix(x, x, hyper);
  k.diagonal().array() += 1e-8 * hyper.signal_std * hyper.signal_std;
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  const Eigen::VectorXd z = StandardNormals(2 * n, seed);
  return llt.matrixL() * z.head(n) + hyper.noise_std * z.tail(n);
}

SeArdHyperparameters Hyper(double sf, Eigen::VectorXd l, double sn) {
  SeArdHyperparameters h;
  h.signal_std = sf;
  h.lengthscales = std::move(l);
  h.noise_std = sn;
  return h;
}

TEST(GpLikelihoodTest, MatchesDenseFormula) {
  const Eigen::MatrixXd x = UniformInputs(12, 3, 2.0, 7);
  const Eigen::VectorXd y = UniformInputs(12, 1, 1.0, 8).col(0);
  const SeArdHyperparameters hyper = Hyper(1.3, Eigen::Vector3d(0.6, 1.1, 2.5), 0.2);
  // Independent of the library: explicit inverse and determinant of the full K.
  Eigen::MatrixXd k(12, 12);
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 12; ++j) {
      const Eigen::RowVectorXd diff =
          (x.row(i) - x.row(j)).cwiseQuotient(hyper.lengthscales.transpose());
      k(i, j) = 1.69 * std::exp(-0.5 * diff.squaredNorm()) + (i == j ? 0.04 : 0.0);
    }
  }
  const double expected = -0.5 * y.dot(k.inverse() * y) - 0.5 * std::log(k.determinant()) -
                          6.0 * std::log(2.0 * std::numbers::pi);
  EXPECT_NEAR(LogMarginalLikelihood(x, y, hyper, nullptr), expected, 1e-10 * std::abs(expected));
}

TEST(GpLikelihoodTest, AnalyticGradientMatchesFiniteDifferences) {
  const Eigen::MatrixXd x = UniformInputs(40, 3, 2.0, 11);
  const SeArdHyperparameters truth = Hyper(1.0, Eigen::Vector3d(0.8, 1.5, 3.0), 0.1);
  const Eigen::VectorXd y = SampleFromPrior(x, truth, 12);
  // Evaluate away from the generating point so every gradient component is far from zero.
  const SeArdHyperparameters at = Hyper(0.7, Eigen::Vector3d(1.4, 0.5, 2.0), 0.3);
  Eigen::VectorXd gradient;
  LogMarginalLikelihood(x, y, at, &gradient);
  ASSERT_EQ(gradient.size(), 5);
  const Eigen::VectorXd theta = at.ToLog();
  const double step = 1e-5;
  for (int i = 0; i < theta.size(); ++i) {
    Eigen::VectorXd plus = theta, minus = theta;
    plus(i) += step;
    minus(i) -= step;
    const double fd = (LogMarginalLikelihood(x, y, SeArdHyperparameters::FromLog(plus), nullptr) -
                       LogMarginalLikelihood(x, y, SeArdHyperparameters::FromLog(minus), nullptr)) /
                      (2.0 * step);
    // Central differences: truncation O(step^2) ~ 1e-10 relative, rounding ~ 1e-16/step.
    EXPECT_NEAR(gradient(i), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "parameter " << i;
  }
}

TEST(GpLikelihoodTest, RecoversKnownHyperparameters) {
  const SeArdHyperparameters truth = Hyper(1.5, Eigen::Vector2d(0.7, 1.8), 0.1);
  const Eigen::MatrixXd x = UniformInputs(400, 2, 3.0, 21);
  const Eigen::VectorXd y = SampleFromPrior(x, truth, 22);
  HyperparameterFitOptions options;
  options.restarts = 3;
  const HyperparameterFitResult fit = FitHyperparameters(x, y, options);
  EXPECT_GE(fit.starts_succeeded, 1);
  // The optimum must be at least as likely as the generating parameters.
  EXPECT_GE(fit.log_marginal_likelihood, LogMarginalLikelihood(x, y, truth, nullptr) - 1e-6);
  // 400 points: the MLE spread is a few percent for l and sn, larger for sf (one draw of the
  // function fixes its amplitude); tolerances are relative errors.
  const SeArdHyperparameters& found = fit.hyperparameters;
  EXPECT_NEAR(found.lengthscales(0) / truth.lengthscales(0), 1.0, 0.15);
  EXPECT_NEAR(found.lengthscales(1) / truth.lengthscales(1), 1.0, 0.15);
  EXPECT_NEAR(found.noise_std / truth.noise_std, 1.0, 0.15);
  EXPECT_NEAR(found.signal_std / truth.signal_std, 1.0, 0.35);
}

TEST(GpLikelihoodTest, FitRejectsMalformedData) {
  Eigen::MatrixXd x = UniformInputs(10, 2, 1.0, 3);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(9);
  EXPECT_THROW(FitHyperparameters(x, y), GpError);
  y = Eigen::VectorXd::Zero(10);
  x(3, 1) = std::nan("");
  EXPECT_THROW(FitHyperparameters(x, y), GpError);
}

}  // namespace
}  // namespace auvsim
