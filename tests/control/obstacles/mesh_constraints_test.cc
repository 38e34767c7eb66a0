// Mesh obstacles as MPC constraints: the inflated oriented pieces, and their horizontal shadows
// (the planar constraint), contain every mesh vertex grown by the hull-ball radius plus margin
// (soundness, level <= 1 + 1e-9), selection respects range, cap, order and the depth band, and a
// closed loop past a rock keeps the real hull off it.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control/mpc/mpc_controller.h"
#include "control/obstacles/inflation.h"
#include "control/obstacles/mesh_constraints.h"
#include "engine/collision/hull_clearance.h"
#include "engine/geometry/pose.h"
#include "engine/sim/controller.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

std::string Asset(const std::string& name) {
  return std::string(AUVSIM_SOURCE_DIR) + "/assets/" + name;
}

World MeshWorld(const std::string& obstacles) {
  return CompileWorld(LoadWorldString("obstacles:\n" + obstacles, "mesh_constraints_test"));
}

double Level(const PlacedMeshPiece& p, const Vec3& x) { return p.piece->Level(p.center, x); }

// The level of x's horizontal position in the piece's planar constraint (its shadow).
double PlanarLevel(const PlacedMeshPiece& p, const Vec3& x) {
  const Vec3 q = p.piece->planar_axes.transpose() * (x - p.center);
  return q.head<2>().cwiseQuotient(p.piece->planar_radii.head<2>()).squaredNorm();
}

// Unit directions: the 26 of the 3 x 3 x 3 grid (axes, face and space diagonals).
std::vector<Vec3> Directions() {
  std::vector<Vec3> out;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k)
        if (i || j || k) out.push_back(Vec3(i, j, k).normalized());
  return out;
}

TEST(MeshConstraintsTest, InflatedPiecesContainEveryVertexGrownByTheHullBall) {
  const World world =
      MeshWorld("  - mesh: {file: " + Asset("rock_a.obj") +
                ", position: [10, -3, 20], orientation: [0.3, -0.2, 0.9], scale: [1.5, 1, 1.2]}\n"
                "  - mesh: {file: " +
                Asset("wreck.obj") +
                ", position: [40, 5, 30], orientation: [0, 0.1, 2.2]}\n"
                "  - mesh: {file: " +
                Asset("terrain.obj") + ", position: [0, 0, 50]}\n");
  const HullCover cover = CoverCapsule(world.spec.vehicle.hull, 3);
  const double grow = cover.radius + 0.3;
  const MeshConstraintSet set(world, grow);
  ASSERT_FALSE(set.empty());
  std::vector<Vec3> positions(world.spec.obstacles.size());
  for (size_t i = 0; i < positions.size(); ++i)
    positions[i] = std::get<MeshSpec>(world.spec.obstacles[i]).position;
  const std::vector<Vec3> directions = Directions();
  // The check has teeth: the uninflated pieces miss some vertex grown by the hull ball.
  const MeshConstraintSet bare(world, 0.0);
  bool bare_misses = false;
  for (size_t i = 0; i < world.spec.obstacles.size() && !bare_misses; ++i) {
    const MeshSpec& spec = std::get<MeshSpec>(world.spec.obstacles[i]);
    for (const Vec3& v : world.meshes[i]->vertices) {
      const Vec3 ned = RotationFromEuler(spec.orientation) * v + spec.position;
      for (const Vec3& d : directions) {
        double best = kInf;
        for (const MeshConstraintPiece& p : bare.pieces())
          if (p.obstacle == static_cast<int>(i))
            best = std::min(best, Level({&p, spec.position + p.offset}, ned + grow * d));
        bare_misses = bare_misses || best > 1.0 + 1e-9;
      }
    }
  }
  EXPECT_TRUE(bare_misses);
  for (size_t i = 0; i < world.spec.obstacles.size(); ++i) {
    const MeshSpec& spec = std::get<MeshSpec>(world.spec.obstacles[i]);
    const Mat3 rotation = RotationFromEuler(spec.orientation);
    std::vector<PlacedMeshPiece> pieces;
    for (const MeshConstraintPiece& p : set.pieces())
      if (p.obstacle == static_cast<int>(i)) pieces.push_back({&p, spec.position + p.offset});
    ASSERT_FALSE(pieces.empty());
    for (const Vec3& v : world.meshes[i]->vertices) {
      const Vec3 ned = rotation * v + spec.position;
      for (const Vec3& d : directions) {
        double best = kInf, best_planar = kInf;
        for (const PlacedMeshPiece& p : pieces) {
          best = std::min(best, Level(p, ned + grow * d));
          best_planar = std::min(best_planar, PlanarLevel(p, ned + grow * d));
        }
        ASSERT_LE(best, 1.0 + 1e-9) << "obstacle " << i << " vertex " << v.transpose();
        ASSERT_LE(best_planar, 1.0 + 1e-9) << "obstacle " << i << " vertex " << v.transpose();
      }
    }
  }
}

TEST(MeshConstraintsTest, SelectionHonoursRangeCapOrderAndDepthBand) {
  const World world =
      MeshWorld("  - mesh: {file: " + Asset("pipeline.obj") + ", position: [0, 0, 10]}\n");
  const MeshConstraintSet set(world, 0.8);
  ASSERT_GE(set.pieces().size(), 3u);
  const std::vector<Vec3> positions = {Vec3(0, 0, 10)};
  // A path crossing over the pipeline's middle, 3 m above it.
  const std::vector<Vec3> path = {Vec3(0, -6, 7), Vec3(0, 0, 7), Vec3(0, 6, 7)};
  const auto all = set.Select(positions, path, 100.0, 1000, false);
  EXPECT_EQ(all.size(), set.pieces().size());
  const auto capped = set.Select(positions, path, 100.0, 2, false);
  ASSERT_EQ(capped.size(), 2u);
  // Nearest first: the capped set is the head of the full ordering.
  EXPECT_EQ(capped[0].piece, all[0].piece);
  EXPECT_EQ(capped[1].piece, all[1].piece);
  // The nearest piece encloses the point of the pipeline under the path.
  EXPECT_LE(Level(all[0], Vec3(0, 0, 10)), 1.0);
  // Nothing within 1 m of a path 50 m away.
  EXPECT_TRUE(set.Select(positions, {Vec3(0, 0, -40)}, 1.0, 10, false).empty());
  // Depth band: a horizontal-model path at 3 m depth is above every inflated piece.
  for (const auto& p : set.Select(positions, path, 100.0, 100, true))
    EXPECT_LE(std::abs(path[0].z() - p.center.z()), p.piece->planar_radii.z());
  EXPECT_TRUE(set.Select(positions, {Vec3(0, 0, 3)}, 100.0, 100, true).empty());
}

TEST(MeshConstraintsTest, RejectsAMeshTheWorldDidNotLoad) {
  World world;
  world.spec.obstacles.push_back(MeshSpec{});
  world.meshes.resize(1);
  EXPECT_THROW(MeshConstraintSet(world, 0.5), std::invalid_argument);
}

// Closed loop, horizontal model: a rock straddles the straight line to the goal; the exact
// clearance monitor (FCL on the mesh) must stay positive and the goal must be reached.
TEST(MeshConstraintsTest, HorizontalMpcPassesARockWithoutContact) {
  const World world = CompileWorld(LoadWorldString(R"(
vehicle:
  coefficients: {B: 299.0}
  actuation:
    kind: underactuated
    thrust: {min: 0, max: 4.4}
    rudder: {min: -0.5236, max: 0.5236}
  initial: {x: 0, y: 0, z: 5, u: 1.5}
obstacles:
  - mesh: {file: )" + Asset("rock_b.obj") + R"(, position: [15, 0.3, 6], scale: [1.5, 1.5, 2]}
mission:
  duration: 45
  goal: {position: [30, 0, 5], tolerance: 1.0}
controller:
  kind: mpc
  period: 0.1
  mpc:
    model: horizontal
    horizon: 30
    Q: [1e-6, 1e-6, 1e-6, 10, 10, 0.1]
    R: [1e-3, 1e-3]
    S: [1e-6, 1e-6]
    input_min: [0, -0.5236]
    input_max: [4.4, 0.5236]
    state_min: [0, -0.9, -0.4363, -.inf, -.inf, -.inf]
    state_max: [2, 0.9, 0.4363, .inf, .inf, .inf]
    obstacle_selection: {mode: nearest, dir: 6}
    slack_penalty: 1e5
    cbf_gamma: 0.3
physics: {rate: 200}
)",
                                                   "mesh_closed_loop"));
  Simulation simulation(world, MakeMpcController(world));
  const HullClearance clearance(world);
  double min_clearance = kInf;
  bool constrained = false;
  while (!simulation.done()) {
    min_clearance = std::min(
        min_clearance, clearance.Measure(simulation.state(), simulation.obstacles()).clearance);
    simulation.Step();
    ASSERT_TRUE(simulation.last_result().command.allFinite());
    constrained = constrained || !simulation.last_result().constraints.empty();
  }
  const bool goal = simulation.goal_reached();
  EXPECT_TRUE(goal);
  EXPECT_TRUE(constrained);
  EXPECT_GT(min_clearance, 0.0);
}

}  // namespace
}  // namespace auvsim
