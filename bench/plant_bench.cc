// Plant throughput: the full open-loop plant at 200 Hz with 20 Hz outputs (simulated seconds per
// wall second), the bare hydrodynamic model evaluation, and an empty Bullet step for reference.

#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstdio>

#include "engine/plant/plant.h"
#include "engine/plant/remus100_model.h"

namespace auvsim {
namespace {

constexpr double kSimulatedSeconds = 10.0;

void BM_PlantOpenLoopWithOutputs(benchmark::State& state) {
  VehicleSpec vehicle;
  vehicle.initial.u = 1.5;
  PhysicsSpec physics;  // 200 Hz substeps, 20 Hz outputs
  const int substeps_per_output = static_cast<int>(std::lround(physics.rate / physics.output_rate));
  const int outputs = static_cast<int>(std::lround(kSimulatedSeconds * physics.output_rate));
  char row[256];
  size_t bytes = 0;
  // Constructed once: a run builds one plant, so construction is not part of the throughput.
  Plant plant(vehicle, EnvironmentSpec{}, physics, 1);
  for (auto _ : state) {
    for (int k = 0; k < outputs; ++k) {
      plant.SetCommand(Eigen::Vector3d(3.86, 0.1 * std::sin(0.05 * k), 0.02));
      plant.Advance(substeps_per_output);
      const VehicleState s = plant.State();
      bytes += std::snprintf(row, sizeof row, "%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                             plant.time(), s.position.x(), s.position.y(), s.position.z(),
                             s.euler.x(), s.euler.y(), s.euler.z(), s.nu[0], s.nu[5]);
      benchmark::DoNotOptimize(row);
    }
  }
  benchmark::DoNotOptimize(bytes);
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(kSimulatedSeconds * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["us_per_substep"] =
      benchmark::Counter(kSimulatedSeconds * physics.rate * state.iterations() * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PlantOpenLoopWithOutputs)->Unit(benchmark::kMillisecond);

void BM_ModelAccelerations(benchmark::State& state) {
  const Remus100Model model(Remus100Coefficients{}, 1030.0, true);
  Vec6 nu;
  nu << 1.5, 0.05, -0.02, 0.1, 0.03, -0.1;
  const Vec3 euler(0.05, -0.1, 0.7), current(0.1, -0.05, 0.0);
  ActuatorValues a;
  a.thrust = 3.86;
  a.rudder = 0.05;
  for (auto _ : state) {
    benchmark::DoNotOptimize(nu);
    const Vec6 nu_dot = model.Accelerations(nu, euler, current, a);
    benchmark::DoNotOptimize(nu_dot);
    nu[1] += 1e-12 * nu_dot[1];  // a dependency chain so calls are not hoisted
  }
}
BENCHMARK(BM_ModelAccelerations)->Unit(benchmark::kNanosecond);

// One rigid body, no forces, no callback: the floor the plant's substep builds on.
void BM_EmptyBulletStep(benchmark::State& state) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, 0));
  btCapsuleShapeX shape(0.0955, 1.33 - 0.191);
  btRigidBody::btRigidBodyConstructionInfo info(30.48, nullptr, &shape,
                                                btVector3(0.177, 3.45, 3.45));
  btRigidBody body(info);
  body.setActivationState(DISABLE_DEACTIVATION);
  body.setLinearVelocity(btVector3(1.5, 0, 0));
  world.addRigidBody(&body);
  for (auto _ : state) world.stepSimulation(0.005, 1, 0.005);
  world.removeRigidBody(&body);
}
BENCHMARK(BM_EmptyBulletStep)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace auvsim

BENCHMARK_MAIN();
