// Remus100Model: mass matrix, equilibrium, fin signs, density scaling, and agreement with the
// independently written reference equations at random states (tolerance: 1e-9 relative, i.e.
// rounding only, since both evaluate the same physics).

#include "engine/plant/remus100_model.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <stdexcept>

#include "tests/engine/plant/support/reference_remus.h"
#include "tests/engine/plant/support/remus_scenarios.h"

namespace auvsim {
namespace {

using testing::EquilibriumRoll;
using testing::EquilibriumSpeed;

TEST(Remus100Model, MassMatrixMatchesPrestero) {
  const Remus100Model model(Remus100Coefficients{}, 1030.0, true);
  const Mat6& M = model.MassMatrix();
  const double m = 299.0 / 9.81;
  EXPECT_NEAR(model.mass(), 30.48, 0.005);
  EXPECT_NEAR(M(0, 0), m + 0.930, 1e-12);
  EXPECT_NEAR(M(1, 1), 65.98, 0.01);  // m - Yvd, docs/references.md#remus-conventions
  EXPECT_NEAR(M(5, 5), 8.33, 1e-12);
  EXPECT_NEAR(M(3, 3), 0.177 + 0.0704, 1e-12);
  EXPECT_NEAR(M(0, 4), m * 0.0196, 1e-12);
  EXPECT_NEAR(M(1, 3), -m * 0.0196, 1e-12);
  EXPECT_NEAR(M(1, 5), -1.93, 1e-12);
  EXPECT_NEAR(M(2, 4), 1.93, 1e-12);
  EXPECT_TRUE(M.isApprox(M.transpose(), 1e-14));  // symmetric with Appendix-B numbers (X)
  EXPECT_TRUE((M * model.InverseMassMatrix()).isApprox(Mat6::Identity(), 1e-12));
}

TEST(Remus100Model, StraightRunEquilibriumHasZeroAcceleration) {
  Remus100Coefficients c;
  c.B = c.W;
  const Remus100Model model(c, 1030.0, true);
  Vec6 nu = Vec6::Zero();
  nu[0] = EquilibriumSpeed(c);
  ActuatorValues a;
  a.thrust = c.Xprop;
  const Vec6 nu_dot = model.Accelerations(nu, Vec3(EquilibriumRoll(c), 0, 0), Vec3::Zero(), a);
  EXPECT_LT(nu_dot.cwiseAbs().maxCoeff(), 1e-12) << nu_dot.transpose();
}

TEST(Remus100Model, FinSignsFollowPrestero) {
  const Remus100Model model(Remus100Coefficients{}, 1030.0, false);
  Vec6 nu = Vec6::Zero();
  nu[0] = 1.5;
  ActuatorValues rudder, stern, none;
  rudder.rudder = 0.1;
  stern.stern = 0.1;
  const Vec3 level = Vec3::Zero(), still = Vec3::Zero();
  const Vec6 f0 = model.Forces(nu, level, still, none);
  const Vec6 fr = model.Forces(nu, level, still, rudder) - f0;
  const Vec6 fs = model.Forces(nu, level, still, stern) - f0;
  EXPECT_NEAR(fr[1], 9.64 * 2.25 * 0.1, 1e-12);   // + rudder: Y > 0
  EXPECT_NEAR(fr[5], -6.15 * 2.25 * 0.1, 1e-12);  // nose to port
  EXPECT_NEAR(fs[2], -9.64 * 2.25 * 0.1, 1e-12);  // + stern plane: tail pushed up
  EXPECT_NEAR(fs[4], -6.15 * 2.25 * 0.1, 1e-12);  // nose down
  EXPECT_LT((model.Accelerations(nu, level, still, rudder) -
             model.Accelerations(nu, level, still, none))[5],
            0.0);
  EXPECT_LT((model.Accelerations(nu, level, still, stern) -
             model.Accelerations(nu, level, still, none))[4],
            0.0);
}

TEST(Remus100Model, NoSpuriousPitchMomentFromBuoyancy) {
  // The xb pitfall (docs/references.md#remus-pitfalls) would add -0.611 B ~ -188 N m at rest.
  const Remus100Model model(Remus100Coefficients{}, 1030.0, true);
  const Vec6 f = model.Forces(Vec6::Zero(), Vec3::Zero(), Vec3::Zero(), ActuatorValues{});
  EXPECT_NEAR(f[4], 0.0, 1e-12);
  EXPECT_NEAR(f[2], 299.0 - 306.0, 1e-12);  // net buoyancy 7 N up
}

TEST(Remus100Model, DensityScalesHydrodynamicsAndBuoyancyOnly) {
  Remus100Coefficients c;
  const Remus100Model base(c, 1030.0, true), dense(c, 2060.0, true);
  Vec6 nu = Vec6::Zero();
  nu[0] = 1.0;
  ActuatorValues a;
  a.thrust = 2.0;
  const Vec6 f1 = base.Forces(nu, Vec3::Zero(), Vec3::Zero(), a);
  const Vec6 f2 = dense.Forces(nu, Vec3::Zero(), Vec3::Zero(), a);
  EXPECT_NEAR(f1[0], c.Xuu + 2.0, 1e-12);
  EXPECT_NEAR(f2[0], 2.0 * c.Xuu + 2.0, 1e-12);  // drag doubles, thrust does not
  EXPECT_NEAR(f2[2], c.W - 2.0 * c.B, 1e-12);    // buoyancy doubles, weight does not
  EXPECT_NEAR(f2[3], f1[3], 1e-15);              // propeller torque unchanged
  EXPECT_NEAR(dense.MassMatrix()(1, 1), base.mass() - 2.0 * c.Yvd, 1e-12);
  EXPECT_NEAR(dense.MassMatrix()(3, 3), c.Ixx - 2.0 * c.Kpd, 1e-12);
  EXPECT_DOUBLE_EQ(dense.mass(), base.mass());
}

TEST(Remus100Model, DriftingWithTheCurrentFeelsNoHydrodynamics) {
  Remus100Coefficients c;
  c.B = c.W;
  const Remus100Model model(c, 1030.0, true);
  Vec6 nu = Vec6::Zero();
  nu.head<3>() = Vec3(0.4, -0.3, 0.1);
  const Vec6 nu_dot = model.Accelerations(nu, Vec3::Zero(), nu.head<3>(), ActuatorValues{});
  EXPECT_LT(nu_dot.cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Remus100Model, AgreesWithIndependentReferenceAtRandomStates) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (double density : {1030.0, 1000.0, 1025.0}) {
    Remus100Coefficients c;
    c.B = 300.0 + 4.0 * unit(rng);
    for (bool torque : {true, false}) {
      const Remus100Model model(c, density, torque);
      const Vec3 current_ned(0.3 * unit(rng), 0.3 * unit(rng), 0.05 * unit(rng));
      const testing::ReferenceRemus reference(c, density, torque, current_ned);
      for (int trial = 0; trial < 100; ++trial) {
        Vec12 x;
        x << 1.5 + 0.5 * unit(rng), 0.2 * unit(rng), 0.2 * unit(rng), 0.5 * unit(rng),
            0.3 * unit(rng), 0.3 * unit(rng), 10 * unit(rng), 10 * unit(rng), 5 * unit(rng),
            0.5 * unit(rng), 0.6 * unit(rng), 3.0 * unit(rng);
        testing::ReferenceInputs in;
        in.thrust = 4.0 + 3.0 * unit(rng);
        in.rudder = 0.2 * unit(rng);
        in.stern = 0.2 * unit(rng);
        for (int k = 0; k < 6; ++k) in.tau[k] = 2.0 * unit(rng);
        ActuatorValues a{in.thrust, in.rudder, in.stern, in.tau};

        const VehicleState s = FromVec12(x);
        // Body-frame current for the model, from the same zyx convention as the plant.
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(s.euler[2], Vec3::UnitZ()) *
                                   Eigen::AngleAxisd(s.euler[1], Vec3::UnitY()) *
                                   Eigen::AngleAxisd(s.euler[0], Vec3::UnitX()))
                                      .toRotationMatrix();
        const Vec6 expected = reference.Derivative(x, in).head<6>();
        const Vec6 got = model.Accelerations(s.nu, s.euler, R.transpose() * current_ned, a);
        EXPECT_LT((got - expected).norm(), 1e-9 * (1.0 + expected.norm()))
            << "density " << density << " trial " << trial << "\n got " << got.transpose()
            << "\n ref " << expected.transpose();
      }
    }
  }
}

TEST(Remus100Model, RejectsBadParameters) {
  EXPECT_THROW(Remus100Model(Remus100Coefficients{}, 0.0, true), std::invalid_argument);
  EXPECT_THROW(Remus100Model(Remus100Coefficients{}, std::nan(""), true), std::invalid_argument);
  Remus100Coefficients singular;
  singular.zg = 0.0;  // decouples roll, whose effective inertia Ixx - Kpd is then zero
  singular.Ixx = 0.1;
  singular.Kpd = 0.1;
  EXPECT_THROW(Remus100Model(singular, 1030.0, true), std::invalid_argument);
  Remus100Coefficients no_prop;
  no_prop.Xprop = 0.0;
  EXPECT_THROW(Remus100Model(no_prop, 1030.0, true), std::invalid_argument);
  EXPECT_NO_THROW(Remus100Model(no_prop, 1030.0, false));
}

}  // namespace
}  // namespace auvsim
