// Multi-output GP model: training with standardisation, accuracy on held-out points,
// Jacobian in caller units against finite differences, input validation.

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "control/gp/gp_error.h"
#include "control/gp/gp_model.h"
#include "control/gp/seeded_uniform.h"

namespace auvsim {
namespace {

// Inputs on very different scales (a speed ~1, an rpm ~1000, an angle ~0.1) to exercise the
// standardisation; two outputs.
Eigen::MatrixXd Inputs(int n, unsigned seed) {
  std::mt19937 generator(seed);
  Eigen::MatrixXd x(n, 3);
  for (int i = 0; i < n; ++i) {
    x(i, 0) = 0.5 + 1.5 * SeededUniform(&generator);
    x(i, 1) = 1500.0 * SeededUniform(&generator);
    x(i, 2) = 0.26 * (2.0 * SeededUniform(&generator) - 1.0);
  }
  return x;
}

// Smooth targets plus (when `noise_seed` != 0) uniform noise of ~1 % of their spread, as
// measured data would have.
Eigen::MatrixXd Outputs(const Eigen::MatrixXd& x, unsigned noise_seed = 0) {
  std::mt19937 generator(noise_seed);
  Eigen::MatrixXd y(x.rows(), 2);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    y(i, 0) = 0.01 * std::sin(2.0 * x(i, 0)) + 1e-5 * x(i, 1);
    y(i, 1) = 3.0 * x(i, 2) * x(i, 0) - 2.0;
    if (noise_seed != 0) {
      y(i, 0) += 2e-4 * (SeededUniform(&generator) - 0.5);
      y(i, 1) += 1e-2 * (SeededUniform(&generator) - 0.5);
    }
  }
  return y;
}

class GpModelTest : public ::testing::TestWithParam<GpApproximation> {};

TEST_P(GpModelTest, LearnsSmoothOutputsAndTheirJacobian) {
  const Eigen::MatrixXd x = Inputs(300, 1);
  const Eigen::MatrixXd y = Outputs(x, 3);
  GpTrainingOptions options;
  options.approximation = GetParam();
  options.inducing_points = 60;
  options.max_fit_points = 200;
  GpTrainingReport report;
  const GpModel model = TrainGpModel(x, y, {"u", "n", "delta"}, {"a", "b"}, options, &report);
  ASSERT_EQ(report.fits.size(), 2u);
  EXPECT_EQ(report.fit_points, 200);
  EXPECT_EQ(report.inducing_points, GetParam() == GpApproximation::kFitc ? 60 : 0);
  EXPECT_EQ(model.input_dimension(), 3);
  EXPECT_EQ(model.output_dimension(), 2);

  const Eigen::MatrixXd test_x = Inputs(100, 2);
  const Eigen::MatrixXd test_y = Outputs(test_x);
  Eigen::VectorXd mean;
  Eigen::MatrixXd jacobian;
  Eigen::Vector2d squared_error = Eigen::Vector2d::Zero();
  for (Eigen::Index i = 0; i < test_x.rows(); ++i) {
    model.PredictMean(test_x.row(i).transpose(), &mean);
    squared_error += (mean - test_y.row(i).transpose()).array().square().matrix();
  }
  for (int o = 0; o < 2; ++o) {
    const double spread = std::sqrt((y.col(o).array() - y.col(o).mean()).square().mean());
    // Smooth targets, ~1 % noise: held-out RMS error below 2 % of the output spread.
    EXPECT_LT(std::sqrt(squared_error(o) / 100.0), 0.02 * spread) << "output " << o;
  }

  const Eigen::Vector3d at(1.1, 700.0, 0.05);
  model.PredictMean(at, &mean, &jacobian);
  ASSERT_EQ(jacobian.rows(), 2);
  ASSERT_EQ(jacobian.cols(), 3);
  const Eigen::Vector3d step(1.5e-3, 1.5, 5e-4);  // 1e-3 of each input's range
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d plus = at, minus = at;
    plus(j) += step(j);
    minus(j) -= step(j);
    Eigen::VectorXd mean_plus, mean_minus;
    model.PredictMean(plus, &mean_plus);
    model.PredictMean(minus, &mean_minus);
    const Eigen::VectorXd fd = (mean_plus - mean_minus) / (2.0 * step(j));
    for (int o = 0; o < 2; ++o) {
      // Truncation ~ (1e-3 range / lengthscale)^2 relative; rounding of a mean with
      // cond(K) ~ 1e6 over the step ~ 1e-5. A wrong chain rule through the standardisation
      // would be off by factors of the input scales (1e-1..1e3).
      EXPECT_NEAR(jacobian(o, j), fd(o), 1e-4 * std::max(1.0, std::abs(fd(o))))
          << "output " << o << " input " << j;
    }
  }
  // The learned slopes are the true ones to a few percent (d b / d delta = 3 u).
  EXPECT_NEAR(jacobian(1, 2), 3.0 * at(0), 0.05 * 3.0 * at(0));

  const Eigen::VectorXd latent = model.PredictVariance(at, false);
  const Eigen::VectorXd observed = model.PredictVariance(at, true);
  for (int o = 0; o < 2; ++o) {
    EXPECT_GE(latent(o), 0.0);
    EXPECT_GT(observed(o), latent(o));
  }
}

INSTANTIATE_TEST_SUITE_P(Approximations, GpModelTest,
                         ::testing::Values(GpApproximation::kExact, GpApproximation::kFitc));

TEST(GpModelValidationTest, RejectsBadNamesAndSizes) {
  const Eigen::MatrixXd x = Inputs(20, 3);
  const Eigen::MatrixXd y = Outputs(x);
  GpTrainingOptions options;
  EXPECT_THROW(TrainGpModel(x, y, {"u", "n"}, {"a", "b"}, options), GpError);
  EXPECT_THROW(TrainGpModel(x, y, {"u", "n", "de lta"}, {"a", "b"}, options), GpError);
  EXPECT_THROW(TrainGpModel(x, y.topRows(10), {"u", "n", "delta"}, {"a", "b"}, options), GpError);
  const GpModel model = TrainGpModel(x, y, {"u", "n", "delta"}, {"a", "b"}, options);
  Eigen::VectorXd mean;
  EXPECT_THROW(model.PredictMean(Eigen::Vector2d::Zero(), &mean), GpError);
  EXPECT_THROW(model.PredictVariance(Eigen::Vector4d::Zero(), true), GpError);
}

}  // namespace
}  // namespace auvsim
