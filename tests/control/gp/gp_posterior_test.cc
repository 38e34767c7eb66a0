// Posterior mean/variance (eq. 52-53) on a hand-computed case, analytic input gradients
// against finite differences, FITC against the exact GP, and the non-PD error path.

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "control/gp/gp_error.h"
#include "control/gp/gp_posterior.h"
#include "control/gp/kmeans.h"
#include "control/gp/robust_cholesky.h"
#include "control/gp/seeded_uniform.h"

namespace auvsim {
namespace {

SeArdHyperparameters Hyper(double sf, Eigen::VectorXd l, double sn) {
  SeArdHyperparameters h;
  h.signal_std = sf;
  h.lengthscales = std::move(l);
  h.noise_std = sn;
  return h;
}

Eigen::MatrixXd UniformInputs(int n, int d, double half_width, unsigned seed) {
  std::mt19937 generator(seed);
  Eigen::MatrixXd x(n, d);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) x(i, j) = half_width * (2.0 * SeededUniform(&generator) - 1.0);
  }
  return x;
}

Eigen::VectorXd SmoothFunction(const Eigen::MatrixXd& x) {
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    y(i) = std::sin(1.3 * x(i, 0)) + 0.5 * std::cos(0.7 * x(i, 1)) + 0.2 * x(i, 0) * x(i, 1);
  }
  return y;
}

TEST(GpPosteriorTest, TwoPointCaseMatchesHandComputation) {
  Eigen::MatrixXd x(2, 1);
  x << 0.0, 1.0;
  const Eigen::Vector2d y(1.0, -0.5);
  const GpPosterior gp = GpPosterior::Exact(x, y, Hyper(1.0, Eigen::VectorXd::Ones(1), 0.1));
  // K = [[a, b], [b, a]], a = 1 + 0.01, b = exp(-1/2); k* = [c, c], c = exp(-1/8) at x* = 0.5.
  const double a = 1.01, b = std::exp(-0.5), c = std::exp(-0.125);
  const double det = a * a - b * b;
  const double w0 = (a * y(0) - b * y(1)) / det, w1 = (a * y(1) - b * y(0)) / det;
  const double expected_mean = c * (w0 + w1);
  const double expected_variance = 1.0 - c * c * 2.0 * (a - b) / det;
  const Eigen::VectorXd query = Eigen::VectorXd::Constant(1, 0.5);
  EXPECT_NEAR(gp.Mean(query), expected_mean, 1e-14);
  EXPECT_NEAR(gp.Variance(query), expected_variance, 1e-14);
  EXPECT_DOUBLE_EQ(gp.noise_variance(), 0.01);
  EXPECT_EQ(gp.jitter(), 0.0);
}

TEST(GpPosteriorTest, MeanGradientMatchesFiniteDifferences) {
  const Eigen::MatrixXd x = UniformInputs(60, 3, 2.0, 3);
  const Eigen::VectorXd y = SmoothFunction(x);
  const SeArdHyperparameters hyper = Hyper(1.2, Eigen::Vector3d(0.9, 1.4, 2.2), 0.05);
  const Eigen::MatrixXd inducing = KMeansCentres(x, 15, 1);
  for (const GpPosterior& gp :
       {GpPosterior::Exact(x, y, hyper), GpPosterior::Fitc(x, y, inducing, hyper)}) {
    const Eigen::Vector3d at(0.3, -0.7, 1.1);
    Eigen::VectorXd gradient(3);
    const double mean = gp.MeanAndGradient(at, gradient);
    EXPECT_DOUBLE_EQ(mean, gp.Mean(at));
    const double step = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d plus = at, minus = at;
      plus(j) += step;
      minus(j) -= step;
      const double fd = (gp.Mean(plus) - gp.Mean(minus)) / (2.0 * step);
      // Central differences of an O(1) smooth function: error ~ 1e-16 / step + step^2.
      EXPECT_NEAR(gradient(j), fd, 1e-7) << "input " << j;
    }
  }
}

TEST(GpPosteriorTest, FitcWithInducingAtTrainingInputsEqualsExact) {
  const Eigen::MatrixXd x = UniformInputs(30, 2, 3.0, 5);
  const Eigen::VectorXd y = SmoothFunction(x);
  const SeArdHyperparameters hyper = Hyper(1.0, Eigen::Vector2d(0.8, 1.2), 0.1);
  const GpPosterior exact = GpPosterior::Exact(x, y, hyper);
  const GpPosterior sparse = GpPosterior::Fitc(x, y, x, hyper);
  EXPECT_EQ(sparse.basis_size(), 30);
  const Eigen::MatrixXd queries = UniformInputs(20, 2, 3.5, 6);
  for (Eigen::Index i = 0; i < queries.rows(); ++i) {
    const Eigen::VectorXd q = queries.row(i).transpose();
    // Same posterior in exact arithmetic; the difference is rounding through cond(Kuu).
    EXPECT_NEAR(sparse.Mean(q), exact.Mean(q), 1e-8);
    EXPECT_NEAR(sparse.Variance(q), exact.Variance(q), 1e-8);
  }
}

TEST(GpPosteriorTest, FitcWithFewInducingPointsApproximatesExact) {
  const Eigen::MatrixXd x = UniformInputs(400, 2, 3.0, 9);
  const Eigen::VectorXd y = SmoothFunction(x);
  const SeArdHyperparameters hyper = Hyper(1.0, Eigen::Vector2d(1.5, 2.0), 0.05);
  const GpPosterior exact = GpPosterior::Exact(x, y, hyper);
  const GpPosterior sparse = GpPosterior::Fitc(x, y, KMeansCentres(x, 40, 2), hyper);
  const Eigen::MatrixXd queries = UniformInputs(200, 2, 2.8, 10);
  double squared_error = 0.0;
  for (Eigen::Index i = 0; i < queries.rows(); ++i) {
    const Eigen::VectorXd q = queries.row(i).transpose();
    squared_error += std::pow(sparse.Mean(q) - exact.Mean(q), 2);
  }
  const double rms = std::sqrt(squared_error / static_cast<double>(queries.rows()));
  const double spread = std::sqrt((y.array() - y.mean()).square().mean());
  // 40 inducing points for a function with ~1.5-unit lengthscales over a 6x6 box: the sparse
  // mean stays within 5 % of the output spread of the exact mean.
  EXPECT_LT(rms, 0.05 * spread);
}

TEST(GpPosteriorTest, IndefiniteMatrixErrorNamesSizeAndJitter) {
  Eigen::Matrix2d indefinite;
  indefinite << 1.0, 2.0, 2.0, 1.0;
  try {
    RobustCholesky(indefinite, JitterOptions{1e-10, 1e-4});
    FAIL() << "an indefinite matrix was factorised";
  } catch (const GpError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("(2x2)"), std::string::npos) << what;
    EXPECT_NE(what.find("jitter 0.0001"), std::string::npos) << what;
    EXPECT_NE(what.find("not positive definite"), std::string::npos) << what;
  }
}

TEST(GpPosteriorTest, DuplicateInputsNeedJitter) {
  // Two identical inputs with negligible noise: K is exactly singular in double precision.
  Eigen::MatrixXd x(3, 1);
  x << 0.0, 0.0, 1.0;
  const Eigen::Vector3d y(1.0, 1.0, 0.0);
  const SeArdHyperparameters hyper = Hyper(1.0, Eigen::VectorXd::Ones(1), 1e-12);
  const GpPosterior gp = GpPosterior::Exact(x, y, hyper);
  EXPECT_GT(gp.jitter(), 0.0);
  EXPECT_NEAR(gp.Mean(Eigen::VectorXd::Zero(1)), 1.0, 1e-3);
  // Jitter capped below what double precision can represent on a unit diagonal: error.
  try {
    GpPosterior::Exact(x, y, hyper, JitterOptions{1e-20, 1e-18});
    FAIL() << "a singular kernel matrix was factorised";
  } catch (const GpError& error) {
    EXPECT_NE(std::string(error.what()).find("(3x3)"), std::string::npos) << error.what();
  }
}

TEST(GpPosteriorTest, RejectsBadInput) {
  const Eigen::MatrixXd x = UniformInputs(5, 2, 1.0, 1);
  EXPECT_THROW(
      GpPosterior::Exact(x, Eigen::VectorXd::Zero(4), Hyper(1.0, Eigen::Vector2d::Ones(), 0.1)),
      GpError);
  EXPECT_THROW(
      GpPosterior::Exact(x, Eigen::VectorXd::Zero(5), Hyper(1.0, Eigen::Vector3d::Ones(), 0.1)),
      GpError);
  EXPECT_THROW(
      GpPosterior::Exact(x, Eigen::VectorXd::Zero(5), Hyper(-1.0, Eigen::Vector2d::Ones(), 0.1)),
      GpError);
}

TEST(GpKMeansTest, DeterministicAndCoversClusters) {
  // Three well separated blobs: k = 3 must put one centre in each.
  Eigen::MatrixXd points = UniformInputs(90, 2, 0.2, 4);
  points.block(30, 0, 30, 1).array() += 10.0;
  points.block(60, 1, 30, 1).array() += 10.0;
  const Eigen::MatrixXd centres = KMeansCentres(points, 3, 7);
  ASSERT_EQ(centres.rows(), 3);
  EXPECT_EQ(centres, KMeansCentres(points, 3, 7));
  for (const Eigen::Vector2d& blob :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0), Eigen::Vector2d(0, 10)}) {
    double nearest = 1e9;
    for (int c = 0; c < 3; ++c) {
      nearest = std::min(nearest, (centres.row(c).transpose() - blob).norm());
    }
    EXPECT_LT(nearest, 0.2);
  }
  // More centres than distinct points: one centre per distinct point.
  Eigen::MatrixXd repeated(4, 1);
  repeated << 1.0, 1.0, 2.0, 2.0;
  EXPECT_EQ(KMeansCentres(repeated, 3, 1).rows(), 2);
}

}  // namespace
}  // namespace auvsim
