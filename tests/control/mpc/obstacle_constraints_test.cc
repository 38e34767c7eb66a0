#include "control/mpc/obstacle_constraints.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "control/mpc/mpc_nlp_impl.h"
#include "engine/geometry/pose.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

constexpr int kHorizon = 4;

World Compile(const std::string& obstacles, const std::string& model = "horizontal") {
  const std::string sizes = model == "3d" ? "    Q: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n"
                                            "    R: [1, 1, 1]\n    S: [1, 1, 1]\n"
                                          : "    Q: [1, 1, 1, 1, 1, 1]\n"
                                            "    R: [1, 1]\n    S: [1, 1]\n";
  return CompileWorld(LoadWorldString("obstacles:\n" + obstacles +
                                          "controller:\n  kind: mpc\n  mpc:\n    model: " + model +
                                          "\n    horizon: 4\n    safety_margin: 0.5\n" + sizes,
                                      "w.yaml"));
}

struct Filled {
  MpcParameters par;
  std::vector<ActiveConstraint> active;
};

Filled Fill(const World& world, const VehicleState& s, const std::vector<Vec3>& plan,
            const ObstacleStates* states = nullptr, double growth = 0.0) {
  ObstacleConstraints constraints(world);
  ControlRequest request;
  request.measured = s;
  request.obstacles = states;
  Filled out;
  constraints.Fill(request, plan, std::vector<double>(kHorizon + 1, growth), kHorizon, &out.par,
                   &out.active);
  return out;
}

const char* const kEllipsoid = "  - ellipsoid: {position: [20, 0, 0], radii: [2, 3, 1]}\n";

TEST(ObstacleConstraints, NoObstaclesNoSlots) {
  const World world = Compile("  []\n");
  EXPECT_EQ(ObstacleConstraints(world).slots(), 0);
  const Filled f = Fill(world, VehicleState{}, {});
  EXPECT_EQ(f.par.obstacles.size(), static_cast<size_t>(kHorizon + 1));
  EXPECT_TRUE(f.par.slot_ids.empty());
  EXPECT_TRUE(f.active.empty());
}

TEST(ObstacleConstraints, EllipsoidInflatedOnceAndGrownPerStage) {
  const World world = Compile(kEllipsoid);
  ObstacleConstraints constraints(world);
  ASSERT_EQ(constraints.slots(), 1);
  EXPECT_EQ(constraints.layout().ball_offsets.size(), 3u);  // hull_balls default
  const Filled f =
      Fill(world, VehicleState{}, std::vector<Vec3>(kHorizon + 1, Vec3::Zero()), nullptr, 0.25);
  ASSERT_EQ(f.active.size(), 1u);
  EXPECT_EQ(f.par.slot_ids, (std::vector<int>{0}));
  const Vec3 inflated = f.active[0].radii;
  EXPECT_GT(inflated.x(), 2.5);  // grown by at least the margin
  for (int k = 0; k <= kHorizon; ++k) {
    const StageObstacle& so = f.par.obstacles[k][0];
    EXPECT_TRUE(so.enabled);
    EXPECT_TRUE(so.planar);  // the horizontal model constrains x, y only
    EXPECT_EQ(so.center, Vec3(20, 0, 0));
    EXPECT_EQ(so.radii, Vec3(inflated.array() + 0.25));
  }
}

TEST(ObstacleConstraints, PlanarModelSkipsObstaclesOutsideTheDepthBand) {
  const World world = Compile(kEllipsoid);
  VehicleState deep;
  deep.position << 0, 0, 10;
  const Filled f = Fill(world, deep, std::vector<Vec3>(kHorizon + 1, deep.position));
  EXPECT_TRUE(f.active.empty());
  EXPECT_EQ(f.par.slot_ids, (std::vector<int>{-1}));
  EXPECT_FALSE(f.par.obstacles[0][0].enabled);
}

TEST(ObstacleConstraints, ThreeDimensionalModelConstrainsAllAxes) {
  const World world = Compile(kEllipsoid, "3d");
  const Filled f = Fill(world, VehicleState{}, std::vector<Vec3>(kHorizon + 1, Vec3::Zero()));
  ASSERT_EQ(f.active.size(), 1u);
  EXPECT_FALSE(f.par.obstacles[0][0].planar);
}

TEST(ObstacleConstraints, RestingObstacleMovesFromTheStageThePlanTriggersIt) {
  const World world = Compile(
      "  - ellipsoid: {position: [20, 0, 0], radii: [1, 1, 1],\n"
      "                motion: {velocity: [0, 2, 0], trigger_distance: 10}}\n");
  ObstacleStates states(1);
  states[0].id = 0;
  states[0].position = Vec3(20, 0, 0);
  states[0].motion_velocity = Vec3(0, 2, 0);
  // The plan comes within 10 m of the obstacle at stage 2.
  std::vector<Vec3> plan;
  for (int k = 0; k <= kHorizon; ++k) plan.emplace_back(5.0 + 3.0 * k, 0, 0);
  const Filled f = Fill(world, VehicleState{}, plan, &states);
  ASSERT_EQ(f.active.size(), 1u);
  const double period = world.spec.controller.period;
  for (int k = 0; k <= kHorizon; ++k) {
    const double moved = k > 2 ? 2.0 * (k - 2) * period : 0.0;
    EXPECT_EQ(f.par.obstacles[k][0].center, Vec3(20, moved, 0)) << "stage " << k;
  }
}

TEST(ObstacleConstraints, MovingObstacleIsPredictedWithItsVelocity) {
  const World world = Compile(kEllipsoid);
  ObstacleStates states(1);
  states[0].id = 0;
  states[0].position = Vec3(18, 1, 0);
  states[0].velocity = Vec3(-1, 0, 0);
  states[0].moving = true;
  const Filled f =
      Fill(world, VehicleState{}, std::vector<Vec3>(kHorizon + 1, Vec3::Zero()), &states);
  const double period = world.spec.controller.period;
  for (int k = 0; k <= kHorizon; ++k) {
    EXPECT_EQ(f.par.obstacles[k][0].center, Vec3(18, 1, 0) + Vec3(-1, 0, 0) * (k * period));
  }
  EXPECT_EQ(f.active[0].center, Vec3(18, 1, 0));
}

// A rock turned about every axis and stretched unevenly, so its pieces' axes are far from NED's.
std::string TurnedRock() {
  return "  - mesh: {file: " + std::string(AUVSIM_SOURCE_DIR) +
         "/assets/rock_a.obj, position: [3, 0, 0], orientation: [0.3, -0.2, 0.9],"
         " scale: [2.5, 1, 1.2]}\n";
}

// Mesh pieces reach the solvers' constraint function (ObstacleValue) oriented: every vertex of a
// turned and tilted rock lies inside some constrained piece, in the 3-D model (oriented
// ellipsoids) and in the horizontal one (their shadows).
TEST(ObstacleConstraints, MeshPiecesEnterTheStageConstraintOriented) {
  const std::string rock = TurnedRock();
  for (const std::string model : {"3d", "horizontal"}) {
    const World world = Compile(rock, model);
    const Filled f = Fill(world, VehicleState{}, std::vector<Vec3>(kHorizon + 1, Vec3::Zero()));
    const MeshSpec& spec = std::get<MeshSpec>(world.spec.obstacles[0]);
    int constrained = 0;
    for (const StageObstacle& so : f.par.obstacles[0]) constrained += so.enabled;
    ASSERT_GT(constrained, 0) << model;
    bool turned = false;
    for (const Vec3& v : world.meshes[0]->vertices) {
      const Vec3 p = RotationFromEuler(spec.orientation) * v + spec.position;
      const double pose[5] = {p.x(), p.y(), p.z(), 0.0, 0.0};
      double best = kInf;
      for (const StageObstacle& so : f.par.obstacles[0]) {
        if (!so.enabled) continue;
        best = std::min(best, ObstacleValue(pose, 0.0, so));
        turned = turned || !so.axes.isIdentity(1e-6);
      }
      ASSERT_LE(best, 1e-9) << model << ": vertex " << v.transpose() << " outside every piece";
    }
    EXPECT_TRUE(turned) << model;
  }
}

// The recorded constraints (constraints.csv, the frames' shells) are the stage-0 constraints the
// solvers get: same centre and semi-axes, and an orientation giving the same ellipsoid (the
// pieces' axes may form a left-handed frame; the recorded rotation is proper).
TEST(ObstacleConstraints, RecordedMeshPiecesCarryTheirOrientation) {
  const std::string rock = TurnedRock();
  for (const std::string model : {"3d", "horizontal"}) {
    const World world = Compile(rock, model);
    const Filled f = Fill(world, VehicleState{}, std::vector<Vec3>(kHorizon + 1, Vec3::Zero()));
    ASSERT_FALSE(f.active.empty()) << model;
    bool turned = false;
    for (size_t n = 0; n < f.active.size(); ++n) {
      const ActiveConstraint& a = f.active[n];
      const StageObstacle& so = f.par.obstacles[0][n];
      ASSERT_TRUE(so.enabled) << model << " " << n;
      EXPECT_EQ(a.center, so.center);
      EXPECT_EQ(a.radii, so.radii);
      const Mat3 r = a.orientation.toRotationMatrix();
      EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
      const Mat3 inverse_square = a.radii.cwiseProduct(a.radii).cwiseInverse().asDiagonal();
      const Mat3 recorded = r * inverse_square * r.transpose();
      const Mat3 imposed = so.axes * inverse_square * so.axes.transpose();
      EXPECT_LT((recorded - imposed).cwiseAbs().maxCoeff(), 1e-12) << model << " " << n;
      turned = turned || !r.isIdentity(1e-6);
    }
    EXPECT_TRUE(turned) << model;
  }
}

}  // namespace
}  // namespace auvsim
