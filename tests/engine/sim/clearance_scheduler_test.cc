// ClearanceScheduler (engine/sim/clearance_scheduler.h): measuring only when the travel budget
// is used up never misses a contact that a check at every substep would see, and far from
// obstacles it measures far less often than every substep.

#include "engine/sim/clearance_scheduler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "engine/collision/hull_clearance.h"
#include "engine/geometry/pose.h"

namespace auvsim {
namespace {

constexpr double kObstacleSpeed = 0.5;  // m/s, the bound the scheduler reads from the spec

World ObstacleWorld(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  World world;
  world.spec.vehicle.hull.length = 1.33;
  world.spec.vehicle.hull.diameter = 0.191;
  world.spec.vehicle.hull.center_offset = 0.1;
  world.spec.environment.seabed_depth = 12.0;
  for (int i = 0; i < 6; ++i) {
    EllipsoidSpec e;
    e.position = Vec3(4.0 * i - 10, 3.0 * unit(rng), 6 + 2 * unit(rng));
    e.radii = Vec3(1.5, 1.0, 0.8);
    e.motion.velocity = Vec3(kObstacleSpeed, 0, 0);  // only its speed matters here
    world.spec.obstacles.push_back(e);
  }
  world.meshes.resize(world.spec.obstacles.size());
  return world;
}

// Vehicle pose at time t moving with constant world velocity v and angular velocity omega.
VehicleState PoseAt(const VehicleState& start, const Vec3& v, const Vec3& omega, double t) {
  const Mat3 r0 = RotationFromEuler(start.euler);
  const Mat3 r =
      omega.norm() > 0
          ? Mat3(Eigen::AngleAxisd(omega.norm() * t, omega.normalized()).toRotationMatrix() * r0)
          : r0;
  VehicleState s;
  s.position = start.position + v * t;
  s.euler = r.eulerAngles(2, 1, 0).reverse();
  s.nu.head<3>() = r.transpose() * v;
  s.nu.tail<3>() = r.transpose() * omega;
  return s;
}

TEST(ClearanceSchedulerTest, NeverMissesAContactThatEverySubstepWouldSee) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double h = 0.005, duration = 3.0;
  int runs_with_contact = 0, substeps_total = 0, checks_total = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const World world = ObstacleWorld(rng);
    const HullClearance exact(world);
    ClearanceScheduler scheduler(world);
    VehicleState start;
    start.position = Vec3(-14 + 28 * (0.5 + 0.5 * unit(rng)), 3.0 * unit(rng), 6 + 3 * unit(rng));
    start.euler = Vec3(0.2 * unit(rng), 0.3 * unit(rng), M_PI * unit(rng));
    const Vec3 v = Vec3(unit(rng), unit(rng), 0.3 * unit(rng)).normalized() * 2.0;
    const Vec3 omega = Vec3(unit(rng), unit(rng), unit(rng)).normalized() * 0.6;
    std::vector<Vec3> obstacle_velocity;
    ObstacleStates states;
    for (int i = 0; i < 6; ++i) {
      ObstacleState st;
      st.id = i;
      st.position = std::get<EllipsoidSpec>(world.spec.obstacles[i]).position;
      states.push_back(st);
      obstacle_velocity.push_back(Vec3(unit(rng), unit(rng), unit(rng)).normalized() *
                                  kObstacleSpeed);
    }
    VehicleState before = PoseAt(start, v, omega, 0.0);
    scheduler.Measure(0.0, before, states);
    bool contact = exact.Measure(before, states).clearance <= 0.0;
    for (int k = 1; k * h <= duration; ++k) {
      const double t = k * h;
      // Obstacles move during the substep; the scheduler sees their new positions.
      for (int i = 0; i < 6; ++i) states[i].position += obstacle_velocity[i] * h;
      const VehicleState after = PoseAt(start, v, omega, t);
      scheduler.AfterSubstep(t, h, before, after, states);
      contact = contact || exact.Measure(after, states).clearance <= 0.0;
      before = after;
      ++substeps_total;
    }
    RunMetrics metrics;
    scheduler.Report(&metrics);
    checks_total += metrics.clearance_checks;
    if (contact) {
      ++runs_with_contact;
      EXPECT_GE(metrics.collisions, 1) << "trial " << trial << ": contact missed";
      ASSERT_TRUE(metrics.min_clearance_m.has_value());
      EXPECT_LE(*metrics.min_clearance_m, 0.0) << "trial " << trial;
    }
  }
  EXPECT_GE(runs_with_contact, 10);         // the test has power
  EXPECT_LT(checks_total, substeps_total);  // and the schedule does skip
}

TEST(ClearanceSchedulerTest, FarFromEverythingItMeasuresRarely) {
  World world;
  world.spec.vehicle.hull.length = 1.33;
  world.spec.vehicle.hull.diameter = 0.191;
  EllipsoidSpec far;
  far.position = Vec3(0, 200, 5);
  world.spec.obstacles.push_back(far);
  world.meshes.resize(1);
  ClearanceScheduler scheduler(world);
  ObstacleStates states(1);
  states[0].position = far.position;
  VehicleState before;
  before.position = Vec3(0, 0, 5);
  before.nu[0] = 1.5;
  scheduler.Measure(0.0, before, states);
  const double h = 0.005;
  for (int k = 1; k <= 2000; ++k) {  // 10 s at 1.5 m/s: 15 m of 200
    VehicleState after = before;
    after.position.x() += 1.5 * h;
    scheduler.AfterSubstep(k * h, h, before, after, states);
    before = after;
  }
  RunMetrics metrics;
  scheduler.Report(&metrics);
  EXPECT_EQ(metrics.clearance_checks, 1);
  EXPECT_EQ(metrics.collisions, 0);
}

TEST(ClearanceSchedulerTest, InactiveWithoutObstaclesOrSeabed) {
  World world;
  ClearanceScheduler scheduler(world);
  EXPECT_FALSE(scheduler.active());
  EXPECT_TRUE(std::isinf(scheduler.Measure(0.0, VehicleState{}, {})));
  RunMetrics metrics;
  scheduler.Report(&metrics);
  EXPECT_EQ(metrics.clearance_checks, 0);
  EXPECT_FALSE(metrics.min_clearance_m.has_value());
}

}  // namespace
}  // namespace auvsim
