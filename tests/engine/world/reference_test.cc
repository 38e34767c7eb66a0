#include "engine/world/reference.h"

#include <cmath>

#include <gtest/gtest.h>

namespace auvsim {
namespace {

// Velocity must be the time derivative of position (central differences, O(h^2) error).
void ExpectVelocityIsDerivative(const Reference& ref, double t) {
  const double h = 1e-5;
  const Vec3 fd = (ref.Position(t + h) - ref.Position(t - h)) / (2 * h);
  EXPECT_LT((fd - ref.Velocity(t)).norm(), 1e-6) << "t = " << t;
}

TEST(Reference, PaperSpiralEq57) {
  ReferenceSpec spec;
  spec.kind = "spiral";
  spec.radius = 10;
  spec.omega = 0.2;
  spec.phase = 15;
  spec.climb = 0.08;
  spec.z0 = 5;
  const Reference ref(spec);
  EXPECT_NEAR(ref.Position(0).x(), 10 * std::cos(15.0), 1e-12);
  EXPECT_NEAR(ref.Position(10).y(), 10 * std::sin(17.0), 1e-12);
  EXPECT_NEAR(ref.Position(10).z(), 5.8, 1e-12);
  // 2 m/s horizontally: faster than the paper's own state bounds allow.
  EXPECT_NEAR(ref.Velocity(3).head<2>().norm(), 2.0, 1e-12);
  for (double t : {0.0, 7.3, 40.0}) ExpectVelocityIsDerivative(ref, t);
}

TEST(Reference, PaperSinusoidEq58) {
  ReferenceSpec spec;
  spec.kind = "sinusoid";
  spec.amplitude = 15;
  spec.omega = 0.2;
  spec.vy = 0.3;
  spec.vz = 0.3;
  spec.z0 = 0;
  const Reference ref(spec);
  EXPECT_NEAR(ref.Position(5).x(), 15 * std::cos(1.0), 1e-12);
  EXPECT_NEAR(ref.Position(5).y(), 1.5, 1e-12);
  EXPECT_NEAR(ref.Position(5).z(), 1.5, 1e-12);
  for (double t : {0.0, 12.0, 33.3}) ExpectVelocityIsDerivative(ref, t);
}

TEST(Reference, WaypointsAtConstantSpeed) {
  ReferenceSpec spec;
  spec.kind = "waypoints";
  spec.points = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 10, 0)};
  spec.speed = 2.0;
  const Reference ref(spec);
  EXPECT_TRUE(ref.active());
  EXPECT_EQ(ref.Position(2.5), Vec3(5, 0, 0));
  EXPECT_EQ(ref.Position(7.5), Vec3(10, 5, 0));
  EXPECT_EQ(ref.Position(100), Vec3(10, 10, 0));
  EXPECT_EQ(ref.Velocity(6.0), Vec3(0, 2, 0));
  EXPECT_NEAR(ref.Heading(6.0), M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace auvsim
