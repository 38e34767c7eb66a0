// Plant throughput: the open-loop simulation at 200 Hz with 20 Hz outputs (simulated seconds per
// wall second), the bare hydrodynamic model evaluation, and an empty Bullet step for reference.
// Each also runs on two threads at once (independent objects, wall time): the rate the machine
// gives two threads of this work is the ceiling for anything that steps simulations in parallel
// (python's VectorEnv, sweeps' local pool); counters are summed over the threads.

#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <string>

#include "engine/plant/remus100_model.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

constexpr double kSimulatedSeconds = 10.0;

// The open-loop closed loop as a run steps it (engine/sim/simulation.h): plant at 200 Hz,
// commands every 0.1 s from outside, trajectory rows at 20 Hz kept in memory. A reset (a fresh
// Bullet world) per 10 s pass is included.
void BM_OpenLoopSimulation(benchmark::State& state) {
  const World world =
      CompileWorld(LoadWorldFile(std::string(AUVSIM_SOURCE_DIR) + "/worlds/remus_straight.yaml",
                                 {"mission.duration=" + std::to_string(kSimulatedSeconds)}));
  Simulation simulation(world);
  long substeps = 0;
  for (auto _ : state) {
    simulation.Reset(1);
    for (int k = 0; !simulation.done(); ++k) {
      simulation.Step(Eigen::Vector3d(3.86, 0.1 * std::sin(0.05 * k), 0.02));
    }
    substeps += simulation.metrics().steps;
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(kSimulatedSeconds * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["us_per_substep"] = benchmark::Counter(
      substeps * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_OpenLoopSimulation)
    ->Unit(benchmark::kMillisecond)
    ->Threads(1)
    ->Threads(2)
    ->UseRealTime();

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
BENCHMARK(BM_ModelAccelerations)
    ->Unit(benchmark::kNanosecond)
    ->Threads(1)
    ->Threads(2)
    ->UseRealTime();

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
BENCHMARK(BM_EmptyBulletStep)->Unit(benchmark::kNanosecond)->Threads(1)->Threads(2)->UseRealTime();

}  // namespace
}  // namespace auvsim

BENCHMARK_MAIN();
