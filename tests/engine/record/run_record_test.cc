#include "engine/record/run_record.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/record/csv_table.h"
#include "tests/support/run_fixture.h"

namespace auvsim {
namespace {

using ::testing::HasSubstr;

TEST(CsvTable, LooksColumnsUpByName) {
  const CsvTable table = CsvTable::Parse("b,a,s\n1,2,x\n3,inf,y\n", "mem.csv", {"s"});
  EXPECT_EQ(table.rows(), 2);
  EXPECT_EQ(table.Numbers("a")[0], 2.0);
  EXPECT_TRUE(std::isinf(table.Numbers("a")[1]));
  EXPECT_EQ(table.Texts("s")[1], "y");
  EXPECT_FALSE(table.Has("c"));
  EXPECT_THAT([&] { table.Numbers("c"); },
              ::testing::ThrowsMessage<CsvError>(HasSubstr("missing column 'c'")));
}

TEST(CsvTable, MalformedInputNamesFileAndLine) {
  EXPECT_THAT([] { CsvTable::Parse("t,x\n0,1\n0.1,abc\n", "traj.csv"); },
              ::testing::ThrowsMessage<CsvError>(HasSubstr("traj.csv:3: column 'x'")));
  EXPECT_THAT([] { CsvTable::Parse("t,x\n0,1\n0.1\n", "traj.csv"); },
              ::testing::ThrowsMessage<CsvError>(HasSubstr("traj.csv:3: expected 2 fields")));
  EXPECT_THAT([] { CsvTable::Parse("", "empty.csv"); },
              ::testing::ThrowsMessage<CsvError>(HasSubstr("empty.csv:1")));
}

TEST(RunRecord, ReadsEveryFileOfARunDirectory) {
  const auto dir = testing::FreshTestDir();
  testing::WriteTestRun(dir, 4.0, 10.0);
  const RunRecord record = ReadRunRecord(dir);
  EXPECT_EQ(record.trajectory.rows(), 41);
  EXPECT_EQ(record.trajectory.input_names, (std::vector<std::string>{"thrust", "rudder", "stern"}));
  EXPECT_TRUE(record.trajectory.has_reference());
  ASSERT_EQ(record.plan.size(), 41u);
  EXPECT_EQ(record.plan[3].points.size(), 5u);
  ASSERT_EQ(record.constraints.size(), 41u);
  EXPECT_EQ(record.constraints[0].shells[1].shape, "cylinder");
  EXPECT_EQ(record.obstacle_tracks.size(), 2u);
  EXPECT_NEAR(record.ObstaclePositionAt(1, 2.05, Vec3::Zero()).y(), -3 + 0.2 * 2.05, 1e-9);
  EXPECT_EQ(record.ObstaclePositionAt(7, 1.0, Vec3(1, 2, 3)), Vec3(1, 2, 3));
  EXPECT_EQ(record.PlanAt(-1.0), nullptr);
  EXPECT_DOUBLE_EQ(record.PlanAt(0.25)->t, 0.2);
  EXPECT_TRUE(record.routes.empty());  // no route.csv: the run had no planner
  EXPECT_EQ(record.RouteAt(1.0), nullptr);
}

// route.csv holds every route the planner made, each at the time it was planned; the one in
// force at t is the last planned at or before t.
TEST(RunRecord, ReadsEveryRouteAndFindsTheOneInForce) {
  const auto dir = testing::FreshTestDir();
  testing::WriteTestRun(dir, 4.0, 10.0);
  testing::WriteFile(dir / "route.csv",
                     "t,index,x,y,z,psi\n0,0,0,0,5,0\n0,1,10,2,5,0.2\n"
                     "2.5,0,4,0,5,0\n2.5,1,6,3,5,0.9\n2.5,2,12,3,6,0\n");
  const RunRecord record = ReadRunRecord(dir);
  ASSERT_EQ(record.routes.size(), 2u);
  EXPECT_EQ(record.routes[0].points.size(), 2u);
  ASSERT_EQ(record.routes[1].points.size(), 3u);
  EXPECT_EQ(record.routes[1].points[2], Vec3(12, 3, 6));
  EXPECT_EQ(record.RouteAt(-0.1), nullptr);
  EXPECT_EQ(record.RouteAt(0.0), &record.routes[0]);
  EXPECT_EQ(record.RouteAt(2.4), &record.routes[0]);
  EXPECT_EQ(record.RouteAt(2.5), &record.routes[1]);
  EXPECT_EQ(record.RouteAt(100.0), &record.routes[1]);
}

TEST(RunRecord, ReadsSolvesAndRejectsABadFlag) {
  const auto dir = testing::FreshTestDir();
  testing::WriteTestRun(dir, 4.0, 10.0);
  EXPECT_TRUE(ReadRunRecord(dir).solves.empty());  // no solves.csv: nothing solved
  testing::WriteFile(dir / "solves.csv",
                     "t,solve_ms,iterations,failed,nominal_fallback\n0,12.5,14,0,0\n"
                     "0.1,250,3000,1,0\n0.2,30,9,0,1\n");
  const RunRecord record = ReadRunRecord(dir);
  ASSERT_EQ(record.solves.size(), 3u);
  EXPECT_EQ(record.solves[0].solve_ms, 12.5);
  EXPECT_EQ(record.solves[1].iterations, 3000);
  EXPECT_TRUE(record.solves[1].failed);
  EXPECT_FALSE(record.solves[1].nominal_fallback);
  EXPECT_TRUE(record.solves[2].nominal_fallback);
  testing::WriteFile(dir / "solves.csv",
                     "t,solve_ms,iterations,failed,nominal_fallback\n0,12.5,14,2,0\n");
  EXPECT_THAT([&] { ReadSolves(dir / "solves.csv"); },
              ::testing::ThrowsMessage<CsvError>(
                  HasSubstr("solves.csv:2: column 'failed' must be 0 or 1, got 2")));
  testing::WriteFile(dir / "solves.csv",
                     "t,solve_ms,iterations,failed,nominal_fallback\n0,-1,14,0,0\n");
  EXPECT_THAT([&] { ReadSolves(dir / "solves.csv"); },
              ::testing::ThrowsMessage<CsvError>(HasSubstr("solves.csv:2: column 'solve_ms'")));
}

TEST(RunRecord, InterpolatesStatesAndWrapsAngles) {
  const auto dir = testing::FreshTestDir();
  testing::WriteFile(dir / "trajectory.csv",
                     "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,tau_x,tau_y,tau_z,tau_k,tau_m,tau_n\n"
                     "0,0,0,0,0,0,3.1,1,0,0,0,0,0,0,0,0,0,0,0\n"
                     "1,2,0,0,0,0,-3.1,3,0,0,0,0,0,6,0,0,0,0,0\n");
  const TrajectoryRecord t = ReadTrajectory(dir / "trajectory.csv");
  EXPECT_EQ(t.input_names.size(), 6u);
  EXPECT_FALSE(t.has_reference());
  EXPECT_TRUE(std::isinf(t.clearance[0]));  // no clearance column
  const VehicleState mid = t.StateAt(0.5);
  EXPECT_NEAR(mid.position.x(), 1.0, 1e-12);
  EXPECT_NEAR(mid.nu[0], 2.0, 1e-12);
  // 3.1 -> -3.1 crosses +-pi; the short way passes through pi, not 0.
  EXPECT_NEAR(std::abs(mid.euler.z()), std::numbers::pi, 1e-9);
  EXPECT_NEAR(t.InputsAt(0.25)[0], 1.5, 1e-12);
  EXPECT_EQ(t.StateAt(5.0).position.x(), 2.0);  // clamped
}

TEST(RunRecord, RejectsTimeGoingBackwards) {
  const auto dir = testing::FreshTestDir();
  testing::WriteFile(dir / "plan.csv", "t,stage,x,y,z\n0,0,0,0,0\n1,0,0,0,0\n0.5,0,0,0,0\n");
  EXPECT_THAT([&] { ReadPlan(dir / "plan.csv"); },
              ::testing::ThrowsMessage<CsvError>(HasSubstr("plan.csv:4: column 't' decreases")));
  testing::WriteFile(dir / "constraints.csv",
                     "t,obstacle,shape,cx,cy,cz,ax,ay,az\n0,0,cube,0,0,0,1,1,1\n");
  EXPECT_THAT([&] { ReadConstraints(dir / "constraints.csv"); },
              ::testing::ThrowsMessage<CsvError>(HasSubstr("constraints.csv:2: column 'shape'")));
  EXPECT_THAT([&] { ReadRunRecord(dir); },
              ::testing::ThrowsMessage<CsvError>(HasSubstr("trajectory.csv: not found")));
}

// A file from before oriented shells (no qw..qz) reads as axis-aligned; a partial quaternion or
// one that is not a unit quaternion is rejected with its line.
TEST(RunRecord, ConstraintOrientationDefaultsToIdentityAndMustBeUnit) {
  const auto dir = testing::FreshTestDir();
  const auto file = dir / "constraints.csv";
  testing::WriteFile(file, "t,obstacle,shape,cx,cy,cz,ax,ay,az\n0,0,ellipsoid,1,2,3,4,5,6\n");
  const std::vector<ConstraintStep> old = ReadConstraints(file);
  ASSERT_EQ(old.size(), 1u);
  EXPECT_TRUE(old[0].shells[0].orientation.toRotationMatrix().isIdentity(0.0));
  testing::WriteFile(
      file, "t,obstacle,shape,cx,cy,cz,ax,ay,az,qw,qx,qy\n0,0,ellipsoid,1,2,3,4,5,6,1,0,0\n");
  EXPECT_THAT([&] { ReadConstraints(file); },
              ::testing::ThrowsMessage<CsvError>(HasSubstr("missing column 'qz'")));
  testing::WriteFile(file,
                     "t,obstacle,shape,cx,cy,cz,ax,ay,az,qw,qx,qy,qz\n"
                     "0,0,ellipsoid,1,2,3,4,5,6,0.7071068,0,0,0.7071068\n"
                     "0,1,ellipsoid,1,2,3,4,5,6,1,0,0.5,0\n");
  EXPECT_THAT([&] { ReadConstraints(file); },
              ::testing::ThrowsMessage<CsvError>(
                  HasSubstr("constraints.csv:3: columns 'qw,qx,qy,qz' must be a unit quaternion")));
  testing::WriteFile(file,
                     "t,obstacle,shape,cx,cy,cz,ax,ay,az,qw,qx,qy,qz\n"
                     "0,0,ellipsoid,1,2,3,4,5,6,0.7071068,0,0,0.7071068\n");
  const Eigen::Quaterniond q = ReadConstraints(file)[0].shells[0].orientation;
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);                                    // normalized
  EXPECT_NEAR((q * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-12);  // a quarter turn about z
}

}  // namespace
}  // namespace auvsim
