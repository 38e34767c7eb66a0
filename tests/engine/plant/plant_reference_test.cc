// The plant against (1) the independent RK4 reference integrator and (2) the published
// REMUS 100 open-loop responses (docs/references.md#remus100: steady, rudder and stern steps).
//
// Tolerances:
//  * plant vs reference (same equations, different code and integrator): positions within 1 %
//    of the distance travelled and attitudes within 1 deg over the whole run (the issue's
//    demand). The plant's second-order scheme lands ~0.01 m / ~0.03 deg from the reference.
//  * published responses: the "model" columns of docs/references.md#remus100 reproduced by two
//    independent re-implementations (X and ours) agree to the digits shown; each band below is
//    about three times that spread (or the rounding of the printed digits, whichever is larger).

#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/plant/support/remus_scenarios.h"

namespace auvsim::testing {
namespace {

constexpr double kPhysicsRate = 200.0;  // the default physics.rate
constexpr double kReferenceStep = 0.0025;
constexpr double kSamplePeriod = 0.05;

struct Agreement {
  double max_position_error = 0;     // m
  double max_relative_position = 0;  // position error / distance travelled (after 1 m)
  double max_attitude_error = 0;     // rad
  double distance = 0;               // m
};

Agreement Compare(const std::vector<Sample>& plant, const std::vector<Sample>& reference) {
  EXPECT_EQ(plant.size(), reference.size());
  Agreement a;
  for (size_t i = 0; i < std::min(plant.size(), reference.size()); ++i) {
    EXPECT_NEAR(plant[i].t, reference[i].t, 1e-9);
    if (i > 0)
      a.distance += (reference[i].x.segment<3>(6) - reference[i - 1].x.segment<3>(6)).norm();
    const double position_error = (plant[i].x.segment<3>(6) - reference[i].x.segment<3>(6)).norm();
    a.max_position_error = std::max(a.max_position_error, position_error);
    if (a.distance > 1.0) {
      a.max_relative_position = std::max(a.max_relative_position, position_error / a.distance);
    }
    for (int k = 9; k < 12; ++k) {
      const double d = std::remainder(plant[i].x[k] - reference[i].x[k], 2 * M_PI);
      a.max_attitude_error = std::max(a.max_attitude_error, std::abs(d));
    }
  }
  return a;
}

void ExpectAgreement(const Scenario& s, const char* name) {
  const auto plant = RunPlant(s, kPhysicsRate, kSamplePeriod);
  const auto reference = RunReference(s, kReferenceStep, kSamplePeriod);
  for (const Sample& p : plant) ASSERT_TRUE(p.x.allFinite()) << name << " t=" << p.t;
  const Agreement a = Compare(plant, reference);
  ASSERT_GT(a.distance, 0.5 * s.duration) << name;  // it did travel (mean speed > 0.5 m/s)
  EXPECT_LE(a.max_relative_position, 0.01)
      << name << " max position error " << a.max_position_error << " m over " << a.distance;
  EXPECT_LE(a.max_attitude_error, 1.0 * kDeg)
      << name << " attitude error " << a.max_attitude_error / kDeg << " deg";
  ::testing::Test::RecordProperty(std::string(name) + "_max_position_error_m",
                                  std::to_string(a.max_position_error));
  ::testing::Test::RecordProperty(std::string(name) + "_max_attitude_error_deg",
                                  std::to_string(a.max_attitude_error / kDeg));
}

// From rest with full thrust: the roll transient from the propeller torque excites the
// open-loop unstable sway-yaw mode (+0.85 /s, docs/references.md#remus-steady), so this checks
// a real 3-D trajectory.
TEST(PlantVsReference, ThrustFromRest60s) {
  Scenario s = MakeScenario(0.0);
  s.vehicle.initial.u = 0.0;
  s.vehicle.initial.phi = 0.0;
  s.duration = 60.0;
  ExpectAgreement(s, "from_rest");
}

TEST(PlantVsReference, RudderSteps70s) { ExpectAgreement(RudderStepScenario(), "rudder"); }

TEST(PlantVsReference, SternPlaneUp60s) {
  Scenario s = SternStepScenario(-4.0 * kDeg, 2.26);
  ExpectAgreement(s, "stern_minus4");
}

TEST(PlantVsReference, SternPlaneDown60s) {
  Scenario s = SternStepScenario(8.0 * kDeg, -6.63);
  ExpectAgreement(s, "stern_plus8");
}

// The straight run is an exact but unstable equilibrium (sway-yaw root +0.85/s): rounding-level
// seeds reach 1e-3 after ~30 s, so the published steady values are checked over 0-20 s.
TEST(PublishedResponses, StraightRunSpeedAndRoll) {
  Scenario s = MakeScenario(0.0);
  s.duration = 20.0;
  const auto plant = RunPlant(s, kPhysicsRate, kSamplePeriod);
  EXPECT_NEAR(MeanOver(plant, kU, 10, 20), 1.5436, 1e-4);  // #remus-steady, 1.5436 m/s
  EXPECT_NEAR(MeanOver(plant, kPhi, 10, 20) / kDeg, -5.316, 0.01);
  EXPECT_NEAR(MeanOver(plant, kTheta, 10, 20) / kDeg, 0.0, 0.01);
  EXPECT_NEAR(SampleAt(plant, 20.0).x[kZ], 0.0, 1e-6);
  EXPECT_NEAR(SampleAt(plant, 20.0).x[kX], 20.0 * 1.5436, 2e-3);
}

TEST(PublishedResponses, RudderStepYawRateAndTurnSurge) {
  const auto plant = RunPlant(RudderStepScenario(), kPhysicsRate, kSamplePeriod);
  // #remus-rudder-step model: X / ours(phi0 = -5.32) / ours(phi0 = 0).
  EXPECT_NEAR(SampleAt(plant, 14.0).x[kR] / kDeg, -9.75, 0.3);  // -9.48 / -9.75 / -9.36
  EXPECT_NEAR(MeanOver(plant, kR, 25, 38) / kDeg, -8.99, 0.1);  // -8.98 / -9.00 / -8.97
  EXPECT_NEAR(MeanOver(plant, kR, 50, 68) / kDeg, 8.97, 0.1);   // 8.98 / 8.96 / 8.98
  EXPECT_NEAR(MeanOver(plant, kU, 25, 38), 1.372, 0.01);        // 1.371 / 1.375 / 1.370
  EXPECT_NEAR(MeanOver(plant, kV, 25, 38), 0.058, 0.005);       // +-0.058
  EXPECT_NEAR(MeanOver(plant, kV, 50, 68), -0.058, 0.005);
}

struct SternTargets {
  double theta[4];             // deg at t = 1, 2, 3, 3.8 s
  double q[4];                 // deg/s
  double depth, u, w, psi, r;  // at 3.8 s: m, m/s, m/s, deg, deg/s
};

void ExpectSternResponse(double stern_rad, double weight_minus_buoyancy, const SternTargets& e) {
  Scenario s = SternStepScenario(stern_rad, weight_minus_buoyancy);
  s.duration = 4.0;
  const auto plant = RunPlant(s, kPhysicsRate, kSamplePeriod);
  const double times[4] = {1.0, 2.0, 3.0, 3.8};
  for (int i = 0; i < 4; ++i) {
    const Vec12& x = SampleAt(plant, times[i]).x;
    EXPECT_NEAR(x[kTheta] / kDeg, e.theta[i], 0.2) << "t=" << times[i];
    EXPECT_NEAR(x[kQ] / kDeg, e.q[i], 0.15) << "t=" << times[i];
  }
  const Vec12& x = SampleAt(plant, 3.8).x;
  EXPECT_NEAR(x[kZ], e.depth, 0.015);
  EXPECT_NEAR(x[kU], e.u, 0.006);
  EXPECT_NEAR(x[kW], e.w, 0.006);
  EXPECT_NEAR(x[kPsi] / kDeg, e.psi, 0.25);
  EXPECT_NEAR(x[kR] / kDeg, e.r, 0.2);
}

// #remus-stern-step "model" columns (ours, phi0 = -5.32 deg; X agrees to its printed digits).
TEST(PublishedResponses, SternPlaneMinus4DegPitchUp) {
  ExpectSternResponse(
      -4.0 * kDeg, 2.26,
      {{0.90, 4.85, 11.84, 18.26}, {2.46, 4.99, 7.65, 7.68}, -0.345, 1.460, 0.131, 4.1, 4.3});
}

TEST(PublishedResponses, SternPlanePlus8DegPitchDown) {
  ExpectSternResponse(8.0 * kDeg, -6.63,
                      {{-2.26, -9.55, -19.86, -28.13},
                       {-5.50, -8.06, -10.18, -9.16},
                       0.462,
                       1.267,
                       -0.208,
                       -8.6,
                       -6.3});
}

}  // namespace
}  // namespace auvsim::testing
