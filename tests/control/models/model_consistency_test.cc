// The MPC prediction models against the plant's 6-DOF Prestero model
// (engine/plant/remus100_model.h): with roll p = phi = 0, the generalized forces the horizontal
// and 3-D models use must equal the plant's F restricted to their degrees of freedom, i.e.
// M_sub * rates = F_sub. Tolerance 1e-9 relative (same arithmetic, different association).

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "control/models/horizontal_model.h"
#include "control/models/model_coefficients.h"
#include "control/models/three_d_model.h"
#include "control/models/tracking_model.h"
#include "engine/plant/remus100_model.h"

namespace auvsim {
namespace {

class ModelConsistencyTest : public ::testing::TestWithParam<double> {};

TEST_P(ModelConsistencyTest, ThreeDModelForcesMatchThePlant) {
  const double rho = GetParam();
  Remus100Coefficients c;
  c.B = 310.0;  // W != B so the hydrostatic terms are exercised
  const Remus100Model plant(c, rho, true);
  const ThreeDModel model(DensityScaled(c, rho), 0.1);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-0.5, 0.5);
  const int dof[5] = {0, 1, 2, 4, 5};
  for (int trial = 0; trial < 50; ++trial) {
    const double x[10] = {1.0 + U(rng), U(rng),    U(rng), U(rng), U(rng), 3, 4, 5,
                          U(rng),       2 * U(rng)};
    const double in[3] = {3 + 2 * U(rng), U(rng), U(rng)};
    double d[10];
    model.Rates(x, in, d);
    Vec6 nu;
    nu << x[0], x[1], x[2], 0, x[3], x[4];
    ActuatorValues act;
    act.thrust = in[0];
    act.rudder = in[1];
    act.stern = in[2];
    const Vec6 F = plant.Forces(nu, Vec3(0, x[8], x[9]), Vec3::Zero(), act);
    for (int i = 0; i < 5; ++i) {
      double lhs = 0.0;
      for (int j = 0; j < 5; ++j) lhs += plant.MassMatrix()(dof[i], dof[j]) * d[j];
      EXPECT_NEAR(lhs, F[dof[i]], 1e-9 * (1 + std::abs(F[dof[i]]))) << "dof " << dof[i];
    }
    // Kinematics with phi = 0.
    const double th = x[8], ps = x[9];
    EXPECT_NEAR(d[7], -std::sin(th) * x[0] + std::cos(th) * x[2], 1e-12);
    EXPECT_NEAR(d[9], x[4] / std::cos(th), 1e-12);
    EXPECT_NEAR(d[5],
                std::cos(ps) * std::cos(th) * x[0] - std::sin(ps) * x[1] +
                    std::cos(ps) * std::sin(th) * x[2],
                1e-12);
  }
}

TEST_P(ModelConsistencyTest, HorizontalForcesMatchThePlantInTheHorizontalPlane) {
  const double rho = GetParam();
  Remus100Coefficients c;
  const Remus100Model plant(c, rho, true);
  const HorizontalModel model(DensityScaled(c, rho), 0.1);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-0.5, 0.5);
  const int dof[3] = {0, 1, 5};
  for (int trial = 0; trial < 50; ++trial) {
    const double x[6] = {1.0 + U(rng), U(rng), U(rng), 1, 2, 3 * U(rng)};
    const double in[2] = {3 + 2 * U(rng), U(rng)};
    double d[6];
    model.Rates(x, in, d);
    Vec6 nu;
    nu << x[0], x[1], 0, 0, 0, x[2];
    ActuatorValues act;
    act.thrust = in[0];
    act.rudder = in[1];
    const Vec6 F = plant.Forces(nu, Vec3(0, 0, x[5]), Vec3::Zero(), act);
    for (int i = 0; i < 3; ++i) {
      double lhs = 0.0;
      for (int j = 0; j < 3; ++j) lhs += plant.MassMatrix()(dof[i], dof[j]) * d[j];
      EXPECT_NEAR(lhs, F[dof[i]], 1e-9 * (1 + std::abs(F[dof[i]]))) << "dof " << dof[i];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Densities, ModelConsistencyTest, ::testing::Values(1030.0, 1000.0));

TEST(ModelTrackingTest, StepIsThePapersEulerKinematics) {
  const TrackingModel model(0.1);
  const double x[12] = {1.0, 0.2, -0.1, 0.05, 0.1, -0.2, 3, 4, 5, 0.1, 0.2, 1.0};
  const double u[6] = {0.5, -0.1, 0.2, 0.0, 0.1, 0.3};
  double xn[12];
  model.Step(x, u, xn);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(xn[i], x[i] + 0.1 * u[i], 1e-15);
  // Position rate = R(phi, theta, psi) v via Eigen's zyx rotation.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(x[11], Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(x[10], Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(x[9], Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d pdot = R * Eigen::Vector3d(x[0], x[1], x[2]);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(xn[6 + i], x[6 + i] + 0.1 * pdot[i], 1e-14);
}

}  // namespace
}  // namespace auvsim
