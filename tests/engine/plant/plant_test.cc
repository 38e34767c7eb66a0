// Plant mechanics: the Bullet coupling reproduces the model's accelerations exactly, stays
// stable with added mass far beyond the explicit-scheme limit, is deterministic, honours actuator
// limits and rates, and produces the right current statistics and free motions.

#include "engine/plant/plant.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "engine/plant/remus100_model.h"
#include "tests/engine/plant/support/remus_scenarios.h"

namespace auvsim {
namespace {

using testing::kDeg;

Mat3 Rotation(const Vec3& e) {
  return (Eigen::AngleAxisd(e[2], Vec3::UnitZ()) * Eigen::AngleAxisd(e[1], Vec3::UnitY()) *
          Eigen::AngleAxisd(e[0], Vec3::UnitX()))
      .toRotationMatrix();
}

// World-frame linear and angular accelerations the plant should integrate, from the model.
Vec6 WorldAcceleration(const Remus100Model& model, const VehicleState& s, const ActuatorValues& a) {
  const Mat3 R = Rotation(s.euler);
  const Vec6 nu_dot = model.Accelerations(s.nu, s.euler, Vec3::Zero(), a);
  Vec6 out;
  out.head<3>() = R * (nu_dot.head<3>() + s.nu.tail<3>().cross(s.nu.head<3>()));
  out.tail<3>() = R * nu_dot.tail<3>();
  return out;
}
Vec6 WorldVelocity(const VehicleState& s) {
  const Mat3 R = Rotation(s.euler);
  Vec6 out;
  out << R * s.nu.head<3>(), R * s.nu.tail<3>();
  return out;
}

VehicleSpec AggressiveStart() {
  VehicleSpec v;
  v.initial.u = 1.5;
  v.initial.v = 0.8;  // large sway velocity: the added-mass-dominated direction
  v.initial.w = -0.3;
  v.initial.p = 0.6;
  v.initial.q = -0.2;
  v.initial.r = 0.4;
  v.initial.phi = 0.3;
  v.initial.theta = -0.2;
  v.initial.psi = 1.0;
  return v;
}

// Bullet's velocity update equals h * the model's acceleration, to rounding. The reported
// full-step velocity follows v_{n+1} - v_n = h (3/2 a_n - 1/2 a_{n-1}) (first step: h a_0),
// because Bullet's own velocity is the half-step one (see plant.cc).
TEST(Plant, SubstepVelocityChangeIsTheModelAcceleration) {
  const VehicleSpec vehicle = AggressiveStart();
  Plant plant(vehicle, EnvironmentSpec{}, PhysicsSpec{}, 1);
  plant.SetCommand(Eigen::Vector3d(5.0, 0.1, -0.05));
  const Remus100Model model(vehicle.coefficients, 1030.0, true);
  ActuatorValues a;
  a.thrust = 5.0;
  a.rudder = 0.1;
  a.stern = -0.05;
  const double h = plant.substep();
  VehicleState before = plant.State();
  Vec6 previous_accel = Vec6::Zero();
  for (int n = 0; n < 5; ++n) {
    const Vec6 accel = WorldAcceleration(model, before, a);
    plant.Advance(1);
    const VehicleState after = plant.State();
    const Vec6 change = WorldVelocity(after) - WorldVelocity(before);
    const Vec6 expected = n == 0 ? Vec6(h * accel) : Vec6(h * (1.5 * accel - 0.5 * previous_accel));
    ASSERT_GT(expected.norm(), 1e-3);
    EXPECT_LT((change - expected).norm(), 1e-12 * expected.norm())
        << "substep " << n << "\n change   " << change.transpose() << "\n expected "
        << expected.transpose();
    previous_accel = accel;
    before = after;
  }
}

// Added mass 100x the body mass (explicit -M_A a_prev would diverge at once) stays bounded and
// still matches the reference integrator.
TEST(Plant, HugeAddedMassStaysBoundedAndAccurate) {
  testing::Scenario s = testing::RudderStepScenario();
  Remus100Coefficients& c = s.vehicle.coefficients;
  c.Yvd = c.Zwd = -3000.0;
  c.Mqd = c.Nrd = -400.0;
  c.Kpd = -20.0;
  c.Yrd = 50.0;
  c.Nvd = 50.0;
  const auto plant = testing::RunPlant(s, 200.0, 0.05);
  const auto reference = testing::RunReference(s, 0.0025, 0.05);
  ASSERT_EQ(plant.size(), reference.size());
  double max_speed = 0.0, max_position_error = 0.0, max_attitude_error = 0.0;
  for (size_t i = 0; i < plant.size(); ++i) {
    ASSERT_TRUE(plant[i].x.allFinite());
    max_speed = std::max(max_speed, plant[i].x.head<3>().norm());
    max_position_error = std::max(max_position_error,
                                  (plant[i].x.segment<3>(6) - reference[i].x.segment<3>(6)).norm());
    for (int k = 9; k < 12; ++k) {
      max_attitude_error =
          std::max(max_attitude_error,
                   std::abs(std::remainder(plant[i].x[k] - reference[i].x[k], 2 * M_PI)));
    }
  }
  EXPECT_LT(max_speed, 2.0);
  EXPECT_LT(max_position_error, 0.01 * 1.5 * s.duration);
  EXPECT_LT(max_attitude_error, 1.0 * kDeg);
}

EnvironmentSpec TurbulentCurrent() {
  EnvironmentSpec e;
  e.current.velocity = Vec3(0.2, -0.1, 0.0);
  e.current.gauss_markov.time_constant = 2.0;
  e.current.gauss_markov.sigma = 0.1;
  return e;
}

TEST(Plant, IdenticalRunsAreBitIdentical) {
  const VehicleSpec vehicle = AggressiveStart();
  Plant a(vehicle, TurbulentCurrent(), PhysicsSpec{}, 42),
      b(vehicle, TurbulentCurrent(), PhysicsSpec{}, 42);
  int callbacks = 0;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d command(3.0 + 0.01 * k, 0.1 * std::sin(0.1 * k), -0.05);
    a.SetCommand(command);
    b.SetCommand(command);
    a.Advance(10);
    b.Advance(10, [&] { ++callbacks; });
    const Vec12 xa = ToVec12(a.State()), xb = ToVec12(b.State());
    ASSERT_EQ(std::memcmp(xa.data(), xb.data(), sizeof(double) * 12), 0) << "step " << k;
    ASSERT_EQ(a.Current(), b.Current());
  }
  EXPECT_EQ(callbacks, 1000);
  EXPECT_DOUBLE_EQ(a.time(), 5.0);
  Plant other_seed(vehicle, TurbulentCurrent(), PhysicsSpec{}, 43);
  other_seed.Advance(10);
  EXPECT_NE(other_seed.Current(), a.Current());
}

// vehicle.payload_fraction is the table with W, B and the inertias scaled, nothing else: the
// plant it builds moves exactly as one built from the scaled table, and slower than the
// unladen vehicle under the same thrust.
TEST(Plant, PayloadIsTheTableWithMassBuoyancyAndInertiaScaled) {
  VehicleSpec laden = AggressiveStart();
  laden.payload_fraction = 0.25;
  VehicleSpec scaled = AggressiveStart();
  scaled.coefficients = WithPayload(scaled.coefficients, 0.25);
  EXPECT_DOUBLE_EQ(scaled.coefficients.W, 1.25 * Remus100Coefficients{}.W);
  EXPECT_DOUBLE_EQ(scaled.coefficients.Iyy, 1.25 * Remus100Coefficients{}.Iyy);
  EXPECT_EQ(scaled.coefficients.Xud, Remus100Coefficients{}.Xud);
  EXPECT_EQ(scaled.coefficients.Xuu, Remus100Coefficients{}.Xuu);

  VehicleSpec unladen;
  laden.initial = unladen.initial;
  scaled.initial = unladen.initial;
  Plant a(laden, EnvironmentSpec{}, PhysicsSpec{}, 1),
      b(scaled, EnvironmentSpec{}, PhysicsSpec{}, 1),
      c(unladen, EnvironmentSpec{}, PhysicsSpec{}, 1);
  for (Plant* plant : {&a, &b, &c}) {
    plant->SetCommand(Eigen::Vector3d(10.0, 0.0, 0.0));
    plant->Advance(400);
  }
  const Vec12 xa = ToVec12(a.State()), xb = ToVec12(b.State()), xc = ToVec12(c.State());
  EXPECT_EQ(std::memcmp(xa.data(), xb.data(), sizeof(double) * 12), 0);
  EXPECT_GT(xa[6], 0.1);
  EXPECT_LT(xa[6], xc[6] - 0.01) << "the laden vehicle accelerates less from rest";
}

TEST(Plant, ActuatorsAreClampedAndRateLimited) {
  VehicleSpec vehicle;
  vehicle.actuation.rudder = {-0.2374, 0.2374, 0.1};  // 0.1 rad/s
  vehicle.actuation.thrust = {0.0, 9.0, 0.0};
  Plant plant(vehicle, EnvironmentSpec{}, PhysicsSpec{}, 1);
  plant.SetCommand(Eigen::Vector3d(20.0, 1.0, -1.0));
  plant.Advance(1);
  Eigen::VectorXd applied = plant.Actuators();
  EXPECT_DOUBLE_EQ(applied[0], 9.0);            // clamped, no rate limit
  EXPECT_NEAR(applied[1], 0.1 * 0.005, 1e-15);  // one substep of rate limit
  EXPECT_DOUBLE_EQ(applied[2], -0.2374);        // clamped, no rate limit
  plant.Advance(199);
  EXPECT_NEAR(plant.Actuators()[1], 0.1, 1e-12);  // 1 s at 0.1 rad/s
  plant.Advance(400);
  EXPECT_DOUBLE_EQ(plant.Actuators()[1], 0.2374);  // reaches the limit and stays
  plant.SetCommand(Eigen::Vector3d(-5.0, 0.0, 0.0));
  plant.Advance(1);
  EXPECT_DOUBLE_EQ(plant.Actuators()[0], 0.0);
}

TEST(Plant, FullyActuatedTauIsClamped) {
  VehicleSpec vehicle;
  vehicle.actuation.kind = "fully_actuated";
  Plant plant(vehicle, EnvironmentSpec{}, PhysicsSpec{}, 1);
  Vec6 tau;
  tau << 100, -100, 10, 1, -30, 5;
  plant.SetCommand(tau);
  plant.Advance(1);
  Vec6 expected;
  expected << 50, -50, 10, 1, -20, 5;
  EXPECT_EQ(Vec6(plant.Actuators()), expected);
  EXPECT_THROW(plant.SetCommand(Eigen::Vector3d(1, 2, 3)), std::invalid_argument);
}

TEST(Plant, RejectsBadInput) {
  Plant plant(VehicleSpec{}, EnvironmentSpec{}, PhysicsSpec{}, 1);
  EXPECT_THROW(plant.SetCommand(Eigen::VectorXd::Zero(6)), std::invalid_argument);
  EXPECT_THROW(plant.SetCommand(Eigen::Vector3d(std::nan(""), 0, 0)), std::invalid_argument);
  EXPECT_THROW(plant.Advance(-1), std::invalid_argument);
}

// A spec the loader would reject is a bug by the time it reaches the plant: an invariant fails.
TEST(Plant, AssertsTheLoadersInvariants) {
  VehicleSpec bad_limits;
  bad_limits.actuation.rudder = {0.3, -0.3, 0.0};
  EXPECT_THROW(Plant(bad_limits, EnvironmentSpec{}, PhysicsSpec{}, 1), std::logic_error);
  VehicleSpec bad_kind;
  bad_kind.actuation.kind = "sail";
  EXPECT_THROW(Plant(bad_kind, EnvironmentSpec{}, PhysicsSpec{}, 1), std::logic_error);
}

// First-order Gauss-Markov: stationary std sigma and lag correlation exp(-lag / tc).
// 2e5 substeps = 1000 s = 500 time constants; the sample std is then within ~6 % (3 sigma) and
// the lag-1 s correlation within ~0.1.
TEST(Plant, GaussMarkovCurrentHasTheSpecifiedStatistics) {
  Plant plant(VehicleSpec{}, TurbulentCurrent(), PhysicsSpec{}, 5);
  const int n = 200000, lag = 200;  // lag = 1 s
  std::vector<double> east(n);
  for (int i = 0; i < n; ++i) {
    plant.Advance(1);
    east[i] = plant.Current()[1] - (-0.1);
  }
  double mean = 0, var = 0, cov = 0;
  for (double e : east) mean += e / n;
  for (int i = 0; i < n; ++i) var += (east[i] - mean) * (east[i] - mean) / n;
  for (int i = 0; i + lag < n; ++i) cov += (east[i] - mean) * (east[i + lag] - mean) / (n - lag);
  EXPECT_NEAR(std::sqrt(var), 0.1, 0.006 + 0.1 * 0.1);  // sampling error of a correlated series
  EXPECT_NEAR(cov / var, std::exp(-1.0 / 2.0), 0.1);
  EXPECT_NEAR(mean, 0.0, 0.03);
}

TEST(Plant, NeutralVehicleAtRestStaysAtRest) {
  VehicleSpec vehicle;
  vehicle.coefficients.B = vehicle.coefficients.W;
  vehicle.initial.x = 3.0;
  vehicle.initial.psi = 0.7;
  Plant plant(vehicle, EnvironmentSpec{}, PhysicsSpec{}, 1);
  plant.Advance(12000);  // 60 s
  const VehicleState s = plant.State();
  EXPECT_LT((s.position - Vec3(3.0, 0, 0)).norm(), 1e-9);
  EXPECT_LT((s.euler - Vec3(0, 0, 0.7)).norm(), 1e-9);
  EXPECT_LT(s.nu.norm(), 1e-9);
}

TEST(Plant, CoastingDeceleratesMonotonically) {
  VehicleSpec vehicle;
  vehicle.coefficients.B = vehicle.coefficients.W;
  vehicle.initial.u = 1.5;
  Plant plant(vehicle, EnvironmentSpec{}, PhysicsSpec{}, 1);
  double previous = 1.5;
  for (int k = 0; k < 600; ++k) {
    plant.Advance(20);
    const double u = plant.State().nu[0];
    ASSERT_LT(u, previous) << "t=" << plant.time();
    ASSERT_GT(u, 0.0);
    previous = u;
  }
  // Nearly pure quadratic drag, u(t) = u0 / (1 + u0 |Xuu| t / (m - Xud)); the CG below the CB
  // couples surge to pitch (m zg terms), which the 1-D formula lacks: 0.5 % allowed for that.
  const double m11 = 299.0 / 9.81 + 0.93;
  EXPECT_NEAR(previous, 1.5 / (1.0 + 1.5 * 1.62 * 60.0 / m11), 0.005 * previous);
  testing::Scenario s = testing::MakeScenario(0.0);
  s.vehicle = vehicle;
  s.inputs = [](double) { return testing::ReferenceInputs{}; };
  const auto reference = testing::RunReference(s, 0.0025, 60.0);
  EXPECT_NEAR(previous, reference.back().x[kU], 1e-5);
}

// Small-amplitude free decay at rest, W = B: periods from upward zero crossings.
double FreeDecayPeriod(int angle_index, double amplitude) {
  VehicleSpec vehicle;
  vehicle.coefficients.B = vehicle.coefficients.W;
  vehicle.actuation.propeller_torque = false;
  (angle_index == kPhi ? vehicle.initial.phi : vehicle.initial.theta) = amplitude;
  Plant plant(vehicle, EnvironmentSpec{}, PhysicsSpec{}, 1);
  std::vector<double> crossings;
  double previous = amplitude;
  while (crossings.size() < 3 && plant.time() < 60.0) {
    plant.Advance(1);
    const double angle = ToVec12(plant.State())[angle_index];
    if (previous < 0.0 && angle >= 0.0) {
      crossings.push_back(plant.time() - plant.substep() * angle / (angle - previous));
    }
    previous = angle;
  }
  EXPECT_EQ(crossings.size(), 3u);
  return crossings.size() == 3 ? (crossings[2] - crossings[0]) / 2.0 : 0.0;
}

TEST(Plant, FreeDecayPeriodsMatchPublished) {
  // docs/references.md#remus-steady (X): roll 1.278 s, pitch 7.47 s. Small amplitudes keep the
  // quadratic damping's period shift below 0.3 %; tolerance 1 %.
  EXPECT_NEAR(FreeDecayPeriod(kPhi, 1.0 * kDeg), 1.278, 0.013);
  EXPECT_NEAR(FreeDecayPeriod(kTheta, 0.2 * kDeg), 7.47, 0.075);
}

}  // namespace
}  // namespace auvsim
