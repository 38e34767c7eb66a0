// Cautious constraints (control/gp_mpc/plan_uncertainty.h): the linearized covariance propagation
// along a plan, against the closed form for a double integrator driven by GP noise.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "control/gp/gp_model.h"
#include "control/gp_mpc/plan_uncertainty.h"
#include "control/gp_mpc/residual_training.h"

namespace auvsim {
namespace {

// A 1-input, 1-output GP fitted on data around 0; queried far away its latent variance is the
// prior sf^2, the same at every stage.
GpModel FarAwayGp() {
  Eigen::MatrixXd x(40, 1), y(40, 1);
  for (int i = 0; i < 40; ++i) {
    x(i, 0) = -1.0 + 2.0 * i / 39.0;
    y(i, 0) = 0.1 * std::sin(3.0 * x(i, 0)) + 1e-3 * std::cos(17.0 * i);
  }
  GpTrainingOptions options;
  options.approximation = GpApproximation::kExact;
  options.fit.restarts = 1;
  return TrainGpModel(x, y, {"v"}, {"dv"}, options);
}

// x = [p, v]: p' = p + T v, v' = v + w with w ~ N(0, q) from the GP. With Sigma_0 = 0,
// Var(p_k) = q T^2 sum_{j=1}^{k-1} j^2 = q T^2 (k-1) k (2k-1) / 6.
TEST(PlanUncertaintyTest, DoubleIntegratorMatchesTheClosedForm) {
  const GpModel gp = FarAwayGp();
  ResidualLayout layout;
  layout.velocity_indices = {1};
  layout.gp_inputs = {1};
  const double T = 0.1, far = 50.0;
  const int p = 12;
  std::vector<PlanStage> stages(p);
  for (PlanStage& s : stages) {
    s.x = Eigen::Vector2d(0.0, far);
    s.u = Eigen::VectorXd(0);
    s.A = (Eigen::Matrix2d() << 1.0, T, 0.0, 1.0).finished();
  }
  const double q = gp.PredictVariance(Eigen::VectorXd::Constant(1, far), false)[0];
  ASSERT_GT(q, 0.0);
  const std::vector<double> std_m = PositionStdAlongPlan(stages, gp, layout, {0});
  ASSERT_EQ(std_m.size(), stages.size() + 1);
  for (int k = 0; k <= p; ++k) {
    const double expected = std::sqrt(q * T * T * (k - 1.0) * k * (2.0 * k - 1.0) / 6.0);
    EXPECT_NEAR(std_m[k], k == 0 ? 0.0 : expected, 1e-12 + 1e-9 * expected) << "stage " << k;
  }
}

// Two position coordinates, noise on one axis only: the std is that of the noisy axis (the
// largest eigenvalue), and a plan in the GP's data region spreads less than one far from it.
TEST(PlanUncertaintyTest, UsesTheWorstDirectionAndTheGpVariance) {
  const GpModel gp = FarAwayGp();
  ResidualLayout layout;
  layout.velocity_indices = {3};
  layout.gp_inputs = {3};
  const double T = 0.1;
  auto plan = [&](double v) {
    std::vector<PlanStage> stages(10);
    for (PlanStage& s : stages) {
      s.x = Eigen::Vector4d(0.0, 0.0, 0.0, v);  // [x, y, vx, vy]
      s.u = Eigen::VectorXd(0);
      s.A = Eigen::Matrix4d::Identity();
      s.A(0, 2) = T;
      s.A(1, 3) = T;
    }
    return PositionStdAlongPlan(stages, gp, layout, {0, 1});
  };
  const std::vector<double> far = plan(50.0), near = plan(0.0);
  const double q = gp.PredictVariance(Eigen::VectorXd::Constant(1, 50.0), false)[0];
  EXPECT_NEAR(far[3], std::sqrt(q * T * T * 5.0), 1e-12);  // sum j^2, j = 1..2
  EXPECT_GT(far.back(), 3.0 * near.back());
  EXPECT_GT(near.back(), 0.0);
}

}  // namespace
}  // namespace auvsim
