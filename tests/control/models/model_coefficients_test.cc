// What the controller believes the vehicle is: the plant's table with its payload when the world
// states no nominal model, the stated nominal table otherwise; and the density scaling of both.

#include "control/models/model_coefficients.h"

#include <gtest/gtest.h>

namespace auvsim {
namespace {

TEST(NominalCoefficients, ArePlantsTableWithItsPayloadUnlessANominalIsStated) {
  WorldSpec spec;
  spec.vehicle.coefficients.Xuu = -3.0;
  spec.vehicle.payload_fraction = 0.2;
  const Remus100Coefficients knows = NominalCoefficients(spec);
  EXPECT_DOUBLE_EQ(knows.W, 1.2 * Remus100Coefficients{}.W);
  EXPECT_DOUBLE_EQ(knows.B, 1.2 * Remus100Coefficients{}.B);
  EXPECT_DOUBLE_EQ(knows.Izz, 1.2 * Remus100Coefficients{}.Izz);
  EXPECT_EQ(knows.Xuu, -3.0);

  spec.controller.mpc.nominal_coefficients = Remus100Coefficients{};
  const Remus100Coefficients believes = NominalCoefficients(spec);
  EXPECT_EQ(believes.W, Remus100Coefficients{}.W) << "the stated nominal ignores the payload";
  EXPECT_EQ(believes.Xuu, Remus100Coefficients{}.Xuu);
}

TEST(DensityScaled, ScalesHydrodynamicTermsAndBuoyancyButNotTheRigidBody) {
  const Remus100Coefficients c;
  const Remus100Coefficients fresh = DensityScaled(c, 1000.0);
  const double ratio = 1000.0 / 1030.0;
  EXPECT_DOUBLE_EQ(fresh.Xuu, ratio * c.Xuu);
  EXPECT_DOUBLE_EQ(fresh.Yvd, ratio * c.Yvd);
  EXPECT_DOUBLE_EQ(fresh.B, ratio * c.B);
  EXPECT_EQ(fresh.W, c.W);
  EXPECT_EQ(fresh.Iyy, c.Iyy);
}

}  // namespace
}  // namespace auvsim
