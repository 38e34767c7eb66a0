// The GP residual prediction model (eq. 54): nominal step plus GP mean on doubles, and exact
// first and second derivatives through the jets the MPC's NLP uses.

#include <array>
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "control/gp/seeded_uniform.h"
#include "control/gp_mpc/gp_residual_model.h"
#include "control/gp_mpc/residual_training.h"
#include "control/models/horizontal_model.h"
#include "control/models/jet.h"
#include "control/models/model_coefficients.h"
#include "control/models/tracking_model.h"

namespace auvsim {
namespace {

constexpr int kNb = HorizontalModel::kNx + HorizontalModel::kNu;

// A smooth synthetic residual on (u, v, r, thrust, rudder) with ~1 % noise, as measured data
// has (noise-free targets drive sn to its floor and make finite differences of the mean noisy).
std::shared_ptr<const GpModel> SyntheticResidual() {
  std::mt19937 generator(3);
  Eigen::MatrixXd z(150, 5), d(150, 3);
  for (int i = 0; i < 150; ++i) {
    z.row(i) << 0.5 + 1.5 * SeededUniform(&generator), 0.4 * SeededUniform(&generator) - 0.2,
        0.4 * SeededUniform(&generator) - 0.2, 4.4 * SeededUniform(&generator),
        SeededUniform(&generator) - 0.5;
    d.row(i) << 0.01 * z(i, 0) * z(i, 0) - 0.002 * z(i, 3), 0.005 * std::sin(3.0 * z(i, 4)),
        0.003 * z(i, 1) * z(i, 0);
    d.row(i) += 1e-4 * (Eigen::RowVector3d() << SeededUniform(&generator) - 0.5,
                        SeededUniform(&generator) - 0.5, SeededUniform(&generator) - 0.5)
                           .finished();
  }
  GpTrainingOptions options;
  options.inducing_points = 40;
  options.fit.restarts = 1;
  const ResidualLayout layout = ResidualLayoutFor(PredictionModel::kHorizontal);
  return std::make_shared<GpModel>(
      TrainGpModel(z, d, layout.input_names, layout.output_names, options));
}

TEST(GpResidualModelTest, AddsGpMeanAndExactDerivatives) {
  const HorizontalModel nominal(DensityScaled(Remus100Coefficients{}, 1030.0), 0.1);
  const ResidualLayout layout = ResidualLayoutFor(PredictionModel::kHorizontal);
  const std::shared_ptr<const GpModel> gp = SyntheticResidual();
  const GpResidualModel<HorizontalModel> model(nominal, gp, layout.gp_inputs,
                                               layout.velocity_indices);
  const Eigen::Matrix<double, kNb, 1> b =
      (Eigen::Matrix<double, kNb, 1>() << 1.2, 0.05, -0.03, 3.0, -2.0, 0.4, 2.5, 0.1).finished();
  double expected[6], actual[6];
  nominal.Step(b.data(), b.data() + 6, expected);
  model.Step(b.data(), b.data() + 6, actual);
  Eigen::VectorXd mean;
  gp->PredictMean((Eigen::VectorXd(5) << b[0], b[1], b[2], b[6], b[7]).finished(), &mean);
  for (int i = 0; i < 6; ++i) {
    const double added = i < 3 ? mean[i] : 0.0;
    EXPECT_DOUBLE_EQ(actual[i], expected[i] + added) << "state " << i;
  }

  // Jets over all of [x; u] against central differences of the double step.
  using J2 = Jet2<kNb>;
  J2 xs[kNb], next[6];
  for (int i = 0; i < kNb; ++i) xs[i] = J2::Variable(b[i], i);
  model.Step(xs, xs + 6, next);
  using J1 = Jet1<kNb>;
  J1 xs1[kNb], next1[6];
  for (int i = 0; i < kNb; ++i) xs1[i] = J1::Variable(b[i], i);
  model.Step(xs1, xs1 + 6, next1);
  auto step = [&](const Eigen::Matrix<double, kNb, 1>& v, int out) {
    double n[6];
    model.Step(v.data(), v.data() + 6, n);
    return n[out];
  };
  const double h = 1e-4;
  for (int out = 0; out < 3; ++out) {
    EXPECT_DOUBLE_EQ(next[out].v, actual[out]);
    for (int i = 0; i < kNb; ++i) {
      Eigen::Matrix<double, kNb, 1> plus = b, minus = b;
      plus[i] += h;
      minus[i] -= h;
      const double fd = (step(plus, out) - step(minus, out)) / (2.0 * h);
      // O(h^2) truncation with O(1) third derivatives; rounding 1e-16 / h.
      EXPECT_NEAR(next[out].g[i], fd, 1e-6) << "output " << out << " d/d" << i;
      EXPECT_NEAR(next1[out].g[i], next[out].g[i], 1e-12);  // same chain rule, other order
      for (int k = 0; k < kNb; ++k) {
        const double h2 = 1e-3;
        Eigen::Matrix<double, kNb, 1> pp = b, pm = b, mp = b, mm = b;
        pp[i] += h2, pp[k] += h2;
        pm[i] += h2, pm[k] -= h2;
        mp[i] -= h2, mp[k] += h2;
        mm[i] -= h2, mm[k] -= h2;
        const double fd2 =
            (step(pp, out) - step(pm, out) - step(mp, out) + step(mm, out)) / (4.0 * h2 * h2);
        // Second differences: truncation O(h2^2) ~ 1e-6, rounding ~ 1e-15 / h2^2 ~ 1e-9.
        EXPECT_NEAR(next[out].H(i, k), fd2, 1e-5) << "output " << out << " d2/d" << i << k;
      }
    }
  }
}

// The Lagrangian Hessian the NLP takes per stage (the nominal's jets over its own variables, each
// GP output's Hessian placed directly) equals the Jet2 step's state Hessians summed with the same
// multipliers bit for bit, so the NLP's iterates do not change.
template <class Nominal>
void ExpectLagrangianHessianOfJets(const GpResidualModel<Nominal>& model,
                                   const Eigen::Matrix<double, Nominal::kNx + Nominal::kNu, 1>& b,
                                   const Eigen::Matrix<double, Nominal::kNx, 1>& lambda) {
  constexpr int kNx = Nominal::kNx;
  constexpr int kN = Nominal::kNx + Nominal::kNu;
  using J2 = Jet2<kN>;
  J2 xs[kN], next[kNx];
  for (int i = 0; i < kN; ++i) xs[i] = J2::Variable(b[i], i);
  model.Step(xs, xs + kNx, next);
  Eigen::Matrix<double, kN, kN> expected = Eigen::Matrix<double, kN, kN>::Zero();
  for (int i = 0; i < kNx; ++i) expected += lambda[i] * next[i].Hessian();
  const Eigen::Matrix<double, kN, kN> actual =
      model.StepLagrangianHessian(b.data(), b.data() + kNx, lambda.data());
  ASSERT_GT(expected.norm(), 0.0);
  // The NLP reads the lower triangle only (Ipopt's Hessian entries, the eigen-solve of the QP's
  // convex part); the jets carry just that triangle.
  const Eigen::Matrix<double, kN, kN> actual_lower = actual.template triangularView<Eigen::Lower>();
  const Eigen::Matrix<double, kN, kN> expected_lower =
      expected.template triangularView<Eigen::Lower>();
  EXPECT_EQ(actual_lower, expected_lower);
}

TEST(GpResidualModelTest, LagrangianHessianMatchesTheJetStep) {
  const HorizontalModel nominal(DensityScaled(Remus100Coefficients{}, 1030.0), 0.1);
  const ResidualLayout layout = ResidualLayoutFor(PredictionModel::kHorizontal);
  const GpResidualModel<HorizontalModel> model(nominal, SyntheticResidual(), layout.gp_inputs,
                                               layout.velocity_indices);
  const Eigen::Matrix<double, kNb, 1> b =
      (Eigen::Matrix<double, kNb, 1>() << 1.2, 0.05, -0.03, 3.0, -2.0, 0.4, 2.5, 0.1).finished();
  // Both parts curved (the nominal's velocities and heading, the GP's outputs), one GP output's
  // multiplier zero.
  Eigen::Matrix<double, 6, 1> lambda;
  lambda << 0.8, 0.0, -1.7, 0.3, -0.6, 2.1;
  ExpectLagrangianHessianOfJets(model, b, lambda);
  // GP outputs unweighted: the nominal's curvature alone.
  lambda << 0.0, 0.0, 0.0, 0.3, -0.6, 2.1;
  ExpectLagrangianHessianOfJets(model, b, lambda);
}

TEST(GpResidualModelTest, RejectsMismatchedLayouts) {
  const HorizontalModel nominal(DensityScaled(Remus100Coefficients{}, 1030.0), 0.1);
  const std::shared_ptr<const GpModel> gp = SyntheticResidual();
  using Model = GpResidualModel<HorizontalModel>;
  EXPECT_THROW(Model(nominal, gp, {0, 1, 2, 6}, {0, 1, 2}), std::runtime_error);
  // x (index 3) enters the horizontal model linearly: not allowed as a GP input.
  EXPECT_THROW(Model(nominal, gp, {0, 1, 3, 6, 7}, {0, 1, 2}), std::runtime_error);
  EXPECT_THROW(Model(nominal, std::shared_ptr<const GpModel>(), {0, 1, 2, 6, 7}, {0, 1, 2}),
               std::runtime_error);
}

// The tracking model's inputs u' enter its step linearly, so the GP-MPC adds them to the
// nonlinear variables: the residual reads them and its Hessian over them is not zero.
TEST(GpResidualModelTest, TrackingResidualReadsTheAccelerationInputs) {
  using Model = GpResidualModel<TrackingModel>;
  const std::array<int, 15> expected = {0, 1, 2, 3, 4, 5, 9, 10, 11, 12, 13, 14, 15, 16, 17};
  EXPECT_EQ(Model::kActive, expected);
  // Horizontal: its inputs are already nonlinear variables; the set is unchanged.
  EXPECT_EQ(GpResidualModel<HorizontalModel>::kActive, HorizontalModel::kActive);

  // A residual on surge that depends on the surge acceleration input: d_u = 0.02 udot^2.
  const ResidualLayout layout = ResidualLayoutFor(PredictionModel::kTracking6Dof);
  std::mt19937 generator(5);
  Eigen::MatrixXd z(120, 12), d(120, 6);
  for (int i = 0; i < 120; ++i) {
    for (int j = 0; j < 12; ++j) z(i, j) = SeededUniform(&generator) - 0.5;
    d.row(i).setZero();
    d(i, 0) = 0.02 * z(i, 6) * z(i, 6) + 1e-4 * (SeededUniform(&generator) - 0.5);
    for (int j = 1; j < 6; ++j) d(i, j) = 1e-4 * (SeededUniform(&generator) - 0.5);
  }
  GpTrainingOptions options;
  options.inducing_points = 30;
  options.fit.restarts = 1;
  const auto gp = std::make_shared<const GpModel>(
      TrainGpModel(z, d, layout.input_names, layout.output_names, options));
  const Model model(TrackingModel(0.1), gp, layout.gp_inputs, layout.velocity_indices);
  constexpr int kN = 18;
  Eigen::Matrix<double, kN, 1> b;
  for (int i = 0; i < kN; ++i) b[i] = 0.1 * std::sin(1.0 + i);
  using J2 = Jet2<kN>;
  J2 xs[kN], next[12];
  for (int i = 0; i < kN; ++i) xs[i] = J2::Variable(b[i], i);
  model.Step(xs, xs + 12, next);
  auto surge = [&](Eigen::Matrix<double, kN, 1> v) {
    double n[12];
    model.Step(v.data(), v.data() + 12, n);
    return n[0];
  };
  const double h = 1e-3;
  Eigen::Matrix<double, kN, 1> plus = b, minus = b;
  plus[12] += h;
  minus[12] -= h;
  const double fd = (surge(plus) - surge(minus)) / (2.0 * h);
  const double fd2 = (surge(plus) - 2.0 * surge(b) + surge(minus)) / (h * h);
  EXPECT_NEAR(next[0].g[12], fd, 1e-6);
  EXPECT_NEAR(next[0].H(12, 12), fd2, 1e-4);
  EXPECT_GT(std::abs(next[0].H(12, 12)), 1e-3);  // the learned curvature (0.04) is seen
  Eigen::Matrix<double, 12, 1> lambda;
  for (int i = 0; i < 12; ++i) lambda[i] = std::cos(2.0 + i);
  ExpectLagrangianHessianOfJets(model, b, lambda);
}

}  // namespace
}  // namespace auvsim
