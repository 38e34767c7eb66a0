#include "render/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/camera.h"
#include "tests/support/run_fixture.h"

namespace auvsim {
namespace {

int Count(const Scene& scene, const std::shared_ptr<const TriangleMesh>& mesh, Material m) {
  int n = 0;
  for (const SceneMesh& item : scene.meshes) n += item.mesh == mesh && item.material == m;
  return n;
}

class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::FreshTestDir();
    testing::WriteTestRun(dir_, 4.0, 10.0);
    record_ = ReadRunRecord(dir_);
  }
  std::filesystem::path dir_;
  World world_ = testing::MakeTestWorld();
  RunRecord record_;
};

TEST_F(SceneTest, HoldsVehicleObstaclesSeabedAndMissionMarkers) {
  const SceneBuilder builder(world_, record_);
  const Scene scene = builder.Build(2.0);
  const PrimitiveMeshes& p = builder.primitives();
  EXPECT_EQ(Count(scene, p.hull, Material::kLit), 1);
  EXPECT_EQ(Count(scene, p.fin, Material::kLit), 4);
  EXPECT_EQ(Count(scene, p.blade, Material::kLit), 3);
  EXPECT_EQ(Count(scene, p.quad, Material::kSeabed), 1);
  EXPECT_EQ(Count(scene, p.cylinder, Material::kLit), 1);
  EXPECT_EQ(Count(scene, p.cylinder, Material::kShell), 1);  // constraint shell
  EXPECT_EQ(Count(scene, p.sphere, Material::kShell), 2);    // constraint + goal tolerance
  // The cylinder stands where obstacles.csv puts it at t = 2 s, with height along z.
  for (const SceneMesh& item : scene.meshes) {
    if (item.mesh != p.cylinder || item.material != Material::kLit) continue;
    EXPECT_NEAR(item.pose.translation().y(), -3 + 0.2 * 2.0, 1e-9);
    EXPECT_NEAR((item.pose.linear() * Vec3::UnitZ()).z(), 8.0, 1e-12);
  }
  // Trail (up to now), plan (5 stages) and the reference path.
  ASSERT_EQ(scene.lines.size(), 3u);
  EXPECT_EQ(scene.lines[0].points.size(), 21u);
  EXPECT_NEAR(scene.lines[0].points.back().x(), 3.0, 1e-9);
  EXPECT_EQ(scene.lines[1].points.size(), 5u);
  ASSERT_EQ(scene.overlay.size(), 8u);  // 4 lines, the gauge, the attitude indicator's 3 labels
  EXPECT_THAT(scene.overlay[0].text, ::testing::HasSubstr("2.00 s"));
  EXPECT_THAT(scene.overlay[3].text, ::testing::HasSubstr("9.60 m"));
  // The gauge saturates above its 5 m full scale and is green far from the 0.3 m margin.
  EXPECT_EQ(scene.overlay[4].text, "[################]");
  EXPECT_GT(scene.overlay[4].color.g, 0.9f);
  EXPECT_THAT(scene.overlay[5].text, ::testing::HasSubstr("heading"));
  EXPECT_FALSE(scene.overlay_lines.empty());
}

TEST_F(SceneTest, ClearanceGaugeFillsWithClearanceAndTurnsRedInsideTheMargin) {
  world_.spec.controller.mpc.safety_margin = 12.0;  // the fixture's 9.6 m at t = 2 s is inside
  const Scene inside = SceneBuilder(world_, record_).Build(2.0);
  EXPECT_EQ(inside.overlay[4].text, "[################]");
  EXPECT_GT(inside.overlay[4].color.r, 0.9f);
  EXPECT_LT(inside.overlay[4].color.g, 0.3f);
  world_.spec.controller.mpc.safety_margin = 0.3;
  record_.trajectory.clearance.assign(record_.trajectory.clearance.size(), 2.5);
  const Scene half = SceneBuilder(world_, record_).Build(2.0);  // 2.5 of 5 m: half full
  EXPECT_EQ(half.overlay[4].text, "[########........]");
}

TEST_F(SceneTest, PropellerTurnsUnderThrust) {
  const SceneBuilder builder(world_, record_);
  const auto first_blade = [&](double t) {
    const Scene scene = builder.Build(t);
    Eigen::Affine3d body = Eigen::Affine3d::Identity(), blade = body;
    for (const SceneMesh& item : scene.meshes) {
      if (item.mesh == builder.primitives().hull) body = item.pose;
    }
    for (const SceneMesh& item : scene.meshes) {
      if (item.mesh == builder.primitives().blade) {
        blade = body.inverse() * item.pose;
        break;
      }
    }
    return blade;
  };
  const Eigen::Affine3d a = first_blade(0.0), b = first_blade(0.5);
  // Just behind the tail cone (0.72 m aft of the CB), on the axis, turned between the times.
  EXPECT_NEAR(a.translation().x(), 0.611 - 1.3327 - 0.01, 1e-3);
  EXPECT_NEAR(a.translation().tail<2>().norm(), 0.0, 1e-12);
  EXPECT_GT((a.linear() - b.linear()).norm(), 0.5);
}

TEST_F(SceneTest, FinsFollowTheRecordedRudder) {
  const SceneBuilder builder(world_, record_);
  const auto fin_poses = [&](double t) {
    // Fin poses relative to the hull, so the heading change does not count.
    const Scene scene = builder.Build(t);
    Eigen::Affine3d body = Eigen::Affine3d::Identity();
    for (const SceneMesh& item : scene.meshes) {
      if (item.mesh == builder.primitives().hull) body = item.pose;
    }
    std::vector<Eigen::Affine3d> poses;
    for (const SceneMesh& item : scene.meshes) {
      if (item.mesh == builder.primitives().fin) poses.push_back(body.inverse() * item.pose);
    }
    return poses;
  };
  // rudder = 0.2 sin(0.5 t): zero at t = 0, positive at t = 3.
  const auto at_zero = fin_poses(0.0), at_three = fin_poses(3.0);
  ASSERT_EQ(at_zero.size(), 4u);
  EXPECT_GT((at_zero[0].linear() - at_three[0].linear()).norm(), 0.1);   // upper rudder turned
  EXPECT_LT((at_zero[2].linear() - at_three[2].linear()).norm(), 1e-9);  // stern = 0 throughout
}

// The planner's route in force is drawn from the time it was planned: none before the first,
// the replanned one after a replan.
TEST_F(SceneTest, DrawsTheRouteInForce) {
  PlanStep first{0.5, {Vec3(0, 0, 5), Vec3(10, 2, 5)}};
  PlanStep replanned{2.5, {Vec3(4, 0, 5), Vec3(6, 3, 5), Vec3(12, 3, 6)}};
  record_.routes = {first, replanned};
  const SceneBuilder builder(world_, record_);
  using Lines = std::vector<std::vector<Vec3>>;
  const auto routes_drawn = [&](double time) {
    Lines drawn;
    for (const ScenePolyline& line : builder.Build(time).lines) {
      if (line.points == first.points || line.points == replanned.points) {
        drawn.push_back(line.points);
      }
    }
    return drawn;
  };
  EXPECT_EQ(routes_drawn(0.2), Lines{});
  EXPECT_EQ(routes_drawn(1.0), Lines{first.points});
  EXPECT_EQ(routes_drawn(3.0), Lines{replanned.points});
}

// The first shell drawn centred at `center`, or null.
const SceneMesh* ShellAt(const Scene& scene, const Vec3& center) {
  for (const SceneMesh& item : scene.meshes) {
    if (item.material == Material::kShell && item.pose.translation().isApprox(center)) return &item;
  }
  return nullptr;
}

// An oriented shell (a mesh piece's) is drawn turned: every vertex of the drawn sphere lies on
// the recorded ellipsoid, whose extent along each NED axis is the rotated one, not the
// semi-axes'; a turned cylinder's rim and caps stay on the recorded cylinder.
TEST_F(SceneTest, ConstraintShellsAreDrawnInTheirOrientation) {
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.6, Vec3::UnitZ()) *
                                Eigen::AngleAxisd(0.4, Vec3::UnitY()));
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(-0.8, Vec3::UnitZ()));
  for (ConstraintStep& step : record_.constraints) {
    step.shells[0].axes = Vec3(4.0, 1.5, 1.0);
    step.shells[0].orientation = turn;
    step.shells[1].orientation = yaw;
  }
  const SceneBuilder builder(world_, record_);
  const Scene scene = builder.Build(2.0);
  const ConstraintShell& ellipsoid = record_.ConstraintsAt(2.0)->shells[0];
  const SceneMesh* drawn = ShellAt(scene, ellipsoid.center);
  ASSERT_NE(drawn, nullptr);
  const Mat3 r = turn.toRotationMatrix();
  Vec3 low = Vec3::Constant(kInf), high = -low;
  for (const Vec3& unit : drawn->mesh->vertices) {
    const Vec3 p = drawn->pose * unit;
    const Vec3 local = r.transpose() * (p - ellipsoid.center);
    EXPECT_NEAR(local.cwiseQuotient(ellipsoid.axes).squaredNorm(), unit.squaredNorm(), 1e-9);
    low = low.cwiseMin(p - ellipsoid.center);
    high = high.cwiseMax(p - ellipsoid.center);
  }
  // Half extent of the rotated ellipsoid along axis i: the norm of row i of R diag(axes).
  const Vec3 extent = (r * ellipsoid.axes.asDiagonal()).rowwise().norm();
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(high[i], extent[i] + 1e-9);
    EXPECT_GE(high[i], 0.9 * extent[i]) << i;  // the low-poly sphere falls short a little
    EXPECT_NEAR(low[i], -high[i], 1e-9);
  }
  EXPECT_GT(extent.y(), 1.5 * ellipsoid.axes.y());  // an axis-aligned drawing is far narrower

  const ConstraintShell& cylinder = record_.ConstraintsAt(2.0)->shells[1];
  const SceneMesh* drawn_cylinder = ShellAt(scene, cylinder.center);
  ASSERT_NE(drawn_cylinder, nullptr);
  ASSERT_EQ(drawn_cylinder->mesh, builder.primitives().cylinder);
  for (const Vec3& unit : drawn_cylinder->mesh->vertices) {
    const Vec3 local =
        yaw.toRotationMatrix().transpose() * (drawn_cylinder->pose * unit - cylinder.center);
    EXPECT_NEAR(local.head<2>().cwiseQuotient(cylinder.axes.head<2>()).squaredNorm(),
                unit.head<2>().squaredNorm(), 1e-9);
    EXPECT_NEAR(local.z(), 2.0 * cylinder.axes.z() * unit.z(), 1e-9);
  }
}

TEST_F(SceneTest, NoSeabedWhenInfiniteAndOptionalLayers) {
  world_.spec.environment.seabed_depth = kInf;
  SceneOptions options;
  options.overlay = false;
  options.plan = false;
  options.constraint_shells = false;
  const SceneBuilder builder(world_, record_, options);
  const Scene scene = builder.Build(1.0);
  EXPECT_EQ(Count(scene, builder.primitives().quad, Material::kSeabed), 0);
  EXPECT_EQ(Count(scene, builder.primitives().cylinder, Material::kShell), 0);
  EXPECT_TRUE(scene.overlay.empty());
  EXPECT_TRUE(scene.overlay_lines.empty());
  EXPECT_EQ(scene.lines.size(), 2u);  // trail + reference
}

// The chase view's heading is the recorded yaw low-pass filtered over the past: yaw jitter
// averages out, a turn is followed with a lag, and rows after the frame's time do not count.
TEST_F(SceneTest, ViewHeadingFiltersYawJitterAndFollowsTurns) {
  TrajectoryRecord& trajectory = record_.trajectory;  // 10 Hz rows over 4 s
  for (int i = 0; i < trajectory.rows(); ++i) {
    trajectory.states[i].euler.z() = 0.6 + (i % 2 ? 0.12 : -0.12);
  }
  const Scene jittery = SceneBuilder(world_, record_).Build(3.0);
  EXPECT_NEAR(std::abs(jittery.vehicle.euler.z() - 0.6), 0.12, 1e-9);
  EXPECT_NEAR(jittery.view_heading, 0.6, 0.02);

  // A turn from 0 to 1 rad between t = 0.5 and 1 s: lagging at 1 s, settled 3 s later.
  for (int i = 0; i < trajectory.rows(); ++i) {
    trajectory.states[i].euler.z() = std::clamp(2.0 * (trajectory.t[i] - 0.5), 0.0, 1.0);
  }
  const SceneBuilder turning(world_, record_);
  EXPECT_GT(turning.Build(1.0).view_heading, 0.1);
  EXPECT_LT(turning.Build(1.0).view_heading, 0.7);
  EXPECT_NEAR(turning.Build(4.0).view_heading, 1.0, 0.03);
  // The chase camera sits behind the vehicle along the view heading, not the yaw now.
  const Scene lagging = turning.Build(1.0);
  const Vec3 back = lagging.vehicle.position - MakeCameraView({"chase"}, lagging, 1.5).eye;
  EXPECT_NEAR(std::atan2(back.y(), back.x()), lagging.view_heading, 1e-9);

  // Causal: a record cut just after the frame's time gives the same heading.
  RunRecord cut = record_;
  const int keep = 11;  // rows t = 0 .. 1.0 s
  cut.trajectory.t.resize(keep);
  cut.trajectory.states.resize(keep);
  cut.trajectory.inputs.resize(keep);
  cut.trajectory.clearance.resize(keep);
  cut.trajectory.reference.resize(keep);
  EXPECT_DOUBLE_EQ(SceneBuilder(world_, cut).Build(1.0).view_heading, lagging.view_heading);
}

TEST_F(SceneTest, CamerasLookAtTheVehicleOrFitTheRun) {
  const SceneBuilder builder(world_, record_);
  const Scene scene = builder.Build(2.0);
  const CameraView chase = MakeCameraView({"chase"}, scene, 1.5);
  EXPECT_LT(chase.eye.x(), scene.vehicle.position.x());  // behind (heading ~ +x)
  EXPECT_LT(chase.eye.z(), scene.vehicle.position.z());  // above (NED)
  const CameraView top = MakeCameraView({"top"}, scene, 1.5);
  EXPECT_TRUE(top.orthographic);
  // The fitted half height covers the run's north extent (goal at x = 30 + 1.5, origin at 0).
  EXPECT_GE(top.ortho_half_height, 0.5 * 31.5);
  const CameraView fixed = MakeCameraView({"fixed", Vec3(1, 2, 3), Vec3(4, 5, 6)}, scene, 1.5);
  EXPECT_EQ(fixed.eye, Vec3(1, 2, 3));
  EXPECT_THAT([&] { MakeCameraView({"drone"}, scene, 1.5); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("unknown camera 'drone'")));
}

}  // namespace
}  // namespace auvsim
