// MPC solve times on the closed loop (engine/sim/simulation.h: the 6-DOF plant, the world's
// obstacles and noise; warm-started Ipopt, one solve per control period), for the three prediction
// models on the paper's worlds. Reports the solve-time median, p95 and max, iterations and the
// closed-loop real-time factor (simulated / wall time).
//   build-*/mpc_bench --benchmark_counters_tabular=true
// Targets (brief): horizontal p=15 <= 3 ms, 3-D p=10 <= 5 ms, 6-DOF p=20 <= 10 ms median,
// closed loop >= 50x real time. MUMPS is not thread-safe: benchmarks run one at a time.

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "control/mpc/mpc_controller.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

void ClosedLoop(benchmark::State& state, const std::string& world_file, double seconds) {
  const LoadedWorld loaded = LoadWorldFile(std::string(AUVSIM_SOURCE_DIR) + "/" + world_file);
  const World world = CompileWorld(loaded);
  std::map<std::string, double> mpc;
  double wall = 0.0, simulated = 0.0;
  for (auto _ : state) {
    Simulation simulation(world, MakeMpcController(world));
    const auto start = std::chrono::steady_clock::now();
    simulation.AdvanceTo(seconds);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated += simulation.time();
    mpc = simulation.Finish().controller_metrics.at("mpc");
  }
  state.counters["solve_ms_median"] = mpc["solve_ms.median"];
  state.counters["solve_ms_p95"] = mpc["solve_ms.p95"];
  state.counters["solve_ms_max"] = mpc["solve_ms.max"];
  state.counters["iterations_median"] = mpc["iterations_median"];
  state.counters["failures"] = mpc["failures"];
  state.counters["solves"] = mpc["solves"];
  state.counters["realtime_factor"] = simulated / wall;
}

BENCHMARK_CAPTURE(ClosedLoop, horizontal_p15_static_c, "worlds/paper/static_c.yaml", 60.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(ClosedLoop, model3d_p10_3d_a, "worlds/paper/3d_a.yaml", 60.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(ClosedLoop, tracking6dof_p20_spiral_feasible,
                  "worlds/paper/track_spiral_feasible.yaml", 40.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace auvsim

BENCHMARK_MAIN();
