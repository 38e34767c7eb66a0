// Clearance query cost for one vehicle in showcase-like scenes, the cost per simulated second
// with the skip-ahead schedule, and the mesh -> ellipsoid conversion cost per control step.
//   build-*/bench/clearance_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
// (median reported; target <= 50 us per query).

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "control/obstacles/inflation.h"
#include "control/obstacles/mesh_constraints.h"
#include "control/obstacles/mesh_ellipsoids.h"
#include "engine/collision/hull_clearance.h"
#include "engine/geometry/mesh_loader.h"
#include "engine/geometry/pose.h"
#include "engine/sim/clearance_scheduler.h"

namespace auvsim {
namespace {

std::filesystem::path Asset(const char* name) {
  return std::filesystem::path(AUVSIM_SOURCE_DIR) / "assets" / name;
}

struct Scene {
  World world;
  ObstacleStates states;
};

void AddMesh(Scene* s, const char* file, const Vec3& position, const Vec3& orientation) {
  MeshSpec m;
  m.file = file;
  m.position = position;
  m.orientation = orientation;
  s->world.spec.obstacles.push_back(m);
  s->world.meshes.push_back(LoadTriangleMesh(Asset(file), Vec3::Ones()));
  ObstacleState st;
  st.id = static_cast<int>(s->states.size());
  st.kind = ObstacleKind::kMesh;
  st.position = position;
  s->states.push_back(st);
}

void AddEllipsoid(Scene* s, const Vec3& c, const Vec3& r) {
  EllipsoidSpec e;
  e.position = c;
  e.radii = r;
  s->world.spec.obstacles.push_back(e);
  s->world.meshes.push_back(nullptr);
  ObstacleState st;
  st.id = static_cast<int>(s->states.size());
  st.position = c;
  s->states.push_back(st);
}

void AddCylinder(Scene* s, const Vec3& c, const Eigen::Vector2d& r, double height) {
  CylinderSpec cy;
  cy.position = c;
  cy.radii = r;
  cy.height = height;
  s->world.spec.obstacles.push_back(cy);
  s->world.meshes.push_back(nullptr);
  ObstacleState st;
  st.id = static_cast<int>(s->states.size());
  st.kind = ObstacleKind::kCylinder;
  st.position = c;
  s->states.push_back(st);
}

// 0: paper-like (ellipsoids + cylinders), 1: rock field, 2: wreck, 3: pipeline on terrain.
Scene MakeScene(int which) {
  Scene s;
  s.world.spec.environment.seabed_depth = 30.0;
  if (which == 0) {
    for (int i = 0; i < 6; ++i) AddEllipsoid(&s, Vec3(8.0 * i, 2.0 * (i % 2), 10), Vec3(2, 1.5, 1));
    for (int i = 0; i < 4; ++i) AddCylinder(&s, Vec3(8.0 * i + 4, -3, 10), {1.5, 2.0}, 20);
  } else if (which == 1) {
    const char* rocks[] = {"rock_a.obj", "rock_b.obj", "rock_c.obj"};
    for (int i = 0; i < 12; ++i)
      AddMesh(&s, rocks[i % 3], Vec3(5.0 * i, 3.0 * std::sin(i), 30), Vec3(0, 0, 0.7 * i));
  } else if (which == 2) {
    AddMesh(&s, "wreck.obj", Vec3(20, 0, 30), Vec3(0.15, 0, 0.4));
  } else {
    AddMesh(&s, "terrain.obj", Vec3(20, 0, 30), Vec3::Zero());
    AddMesh(&s, "pipeline.obj", Vec3(20, 0, 28.0), Vec3(0, 0, 1.2));
  }
  return s;
}

const char* kSceneNames[] = {"paper_shapes", "rock_field", "wreck", "pipeline_terrain"};

// Vehicle on a straight pass at 1.5 m/s, 1.5-4 m above/beside the obstacles.
VehicleState PoseAt(int which, double t) {
  VehicleState s;
  const double z = which == 0 ? 11.5 : which == 2 ? 22.0 : 26.0;  // wreck funnel top: z 23.4
  s.position = Vec3(-5 + 1.5 * t, 1.0 * std::sin(0.2 * t), z);
  s.euler = Vec3(0, 0.05 * std::sin(0.3 * t), 0.2 * std::sin(0.2 * t));
  s.nu << 1.5, 0, 0, 0, 0, 0.04;
  return s;
}

void BM_ClearanceQuery(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const Scene scene = MakeScene(which);
  const HullClearance monitor(scene.world);
  double t = 0.0, sink = 0.0;
  for (auto _ : state) {
    sink += monitor.Measure(PoseAt(which, t), scene.states, t).clearance;
    t = std::fmod(t + 0.137, 40.0);
  }
  benchmark::DoNotOptimize(sink);
  state.SetLabel(kSceneNames[which]);
}
BENCHMARK(BM_ClearanceQuery)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// One simulated 40 s pass at 200 Hz physics with the run's schedule (ClearanceScheduler: a
// measurement only when the travel budget since the last one is used up); reports checks.
void BM_ClearancePerSimulatedSecond(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const Scene scene = MakeScene(which);
  const double h = 0.005, duration = 40.0;
  int checks = 0;
  for (auto _ : state) {
    ClearanceScheduler scheduler(scene.world);
    VehicleState before = PoseAt(which, 0.0);
    scheduler.Measure(0.0, before, scene.states);
    for (int k = 1; k * h <= duration; ++k) {
      const VehicleState after = PoseAt(which, k * h);
      scheduler.AfterSubstep(k * h, h, before, after, scene.states);
      before = after;
    }
    RunMetrics metrics;
    scheduler.Report(&metrics);
    checks = metrics.clearance_checks;
  }
  state.counters["checks_per_s"] = checks / duration;
  state.counters["every_substep_per_s"] = 1.0 / h;
  state.SetLabel(std::string(kSceneNames[which]) + " (time per 40 s pass)");
}
BENCHMARK(BM_ClearancePerSimulatedSecond)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// Per control step: move the precomputed pieces to the current pose and pick those near a
// 20-point predicted path.
void BM_MeshPiecesPerControlStep(benchmark::State& state) {
  const auto mesh = LoadTriangleMesh(Asset("wreck.obj"), Vec3::Ones());
  const MeshEllipsoids pieces = DecomposeMesh(*mesh);
  const Mat3 r = RotationFromEuler(Vec3(0.15, 0, 0.4));
  std::vector<Vec3> path;
  for (int k = 0; k < 20; ++k) path.emplace_back(10 + 0.15 * k, 1.0, 25.0);
  size_t sink = 0;
  for (auto _ : state)
    sink += PiecesNearPath(pieces.pieces, r, Vec3(20, 0, 30), path, 5.0, 8).size();
  benchmark::DoNotOptimize(sink);
  state.counters["pieces"] = static_cast<double>(pieces.pieces.size());
}
BENCHMARK(BM_MeshPiecesPerControlStep)->Unit(benchmark::kMicrosecond);

// What the MPC does per control step for mesh obstacles (MeshConstraintSet::Select: translate
// the cached inflated oriented pieces, pick the nearest to the 11-stage plan, cap 4) in scenes
// 1-3. Counter: the pieces cached.
void BM_MeshConstraintsPerControlStep(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const Scene scene = MakeScene(which);
  const double grow = CoverCapsule(HullSpec{}, 3).radius + 0.3;
  const MeshConstraintSet set(scene.world, grow);
  std::vector<Vec3> positions;
  for (const ObstacleState& o : scene.states) positions.push_back(o.position);
  std::vector<Vec3> path;
  double t = 0.0;
  size_t sink = 0;
  for (auto _ : state) {
    path.clear();
    for (int k = 0; k <= 10; ++k) path.push_back(PoseAt(which, t + 0.2 * k).position);
    sink += set.Select(positions, path, 30.0, 4, false).size();
    t = std::fmod(t + 0.137, 40.0);
  }
  benchmark::DoNotOptimize(sink);
  state.counters["pieces"] = static_cast<double>(set.pieces().size());
  state.SetLabel(kSceneNames[which]);
}
BENCHMARK(BM_MeshConstraintsPerControlStep)->DenseRange(1, 3)->Unit(benchmark::kMicrosecond);

// Once at load: decomposition of each asset.
void BM_DecomposeMesh(benchmark::State& state) {
  const char* files[] = {"rock_a.obj", "wreck.obj", "pipeline.obj", "terrain.obj"};
  const auto mesh = LoadTriangleMesh(Asset(files[state.range(0)]), Vec3::Ones());
  MeshEllipsoids out;
  for (auto _ : state) out = DecomposeMesh(*mesh);
  double worst = 0.0, overhang = 0.0;
  for (double c : out.conservatism) worst = std::max(worst, c);
  for (double o : out.overhang) overhang = std::max(overhang, o);
  state.counters["pieces"] = static_cast<double>(out.pieces.size());
  state.counters["worst_conservatism"] = worst;
  state.counters["worst_overhang_m"] = overhang;
  state.SetLabel(files[state.range(0)]);
}
BENCHMARK(BM_DecomposeMesh)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace auvsim

BENCHMARK_MAIN();
