// MPC solve times on the closed loop (engine/sim/simulation.h: the 6-DOF plant, the world's
// obstacles and noise; warm-started Ipopt, one solve per control period), for the three prediction
// models on the paper's worlds. Reports the solve-time median, p95 and max, iterations and the
// closed-loop real-time factor (simulated / wall time). With --profile, also the split of a mean
// solve (ms) into our TNLP callbacks (f, grad f, g, Jacobian, Hessian), the linear solver (MUMPS)
// and Ipopt itself (rest); for sqp_rti into building the QP (linearize), solving it (qp) and the
// step's bookkeeping (rest). ClosedLoop/gp_mpc_* runs the GP-MPC of the 6-DOF case's
// world (worlds/gp/track_spiral_feasible_gp_mpc.yaml: the spiral of the GP issue's headline, the
// same plant and MPC configuration plus the world's residual GP, trained once outside the timing)
// next to its MPC.
//   build-*/mpc_bench --benchmark_counters_tabular=true [--profile] [--linear_solver=mumps|ldlt]
// Targets (issue 14): Ipopt horizontal p=15 <= 3 ms, 3-D p=10 <= 5 ms, 6-DOF p=20 <= 5 ms median,
// closed loop >= 30x real time, GP-MPC <= 1.5x its MPC; sqp_rti horizontal <= 0.3 ms,
// 3-D <= 0.5 ms, >= 300x real time.
// MUMPS is not thread-safe: benchmarks run one at a time.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "control/gp_mpc/gp_mpc_controller.h"
#include "control/gp_mpc/gp_residual_model.h"
#include "control/mpc/mpc_controller.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

bool g_profile = false;  // --profile
// --linear_solver=mumps|ldlt: controller.mpc.ipopt.linear_solver for every world (else the
// world's own).
std::string g_linear_solver;

// The residual GP of a GP-MPC world, trained (or loaded) once per world: Google Benchmark runs
// a benchmark once per repetition, and training is not what is measured.
std::shared_ptr<const ResidualGpSlot> CachedResidual(const std::string& world_file,
                                                     const World& world) {
  static std::map<std::string, std::shared_ptr<const ResidualGpSlot>> cache;
  std::shared_ptr<const ResidualGpSlot>& slot = cache[world_file];
  if (!slot)
    slot = std::make_shared<const ResidualGpSlot>(ResidualGpSlot{ObtainResidualGp(world).model});
  return slot;
}

// `with_gp`: the world is a GP-MPC one (controller.kind gp_mpc), run with its residual GP.
void ClosedLoop(benchmark::State& state, const std::string& world_file, double seconds,
                const std::string& solver, bool with_gp) {
  std::vector<std::string> overrides = {"controller.mpc.solver=" + solver};
  if (!g_linear_solver.empty()) {
    overrides.push_back("controller.mpc.ipopt.linear_solver=" + g_linear_solver);
  }
  const LoadedWorld loaded =
      LoadWorldFile(std::string(AUVSIM_SOURCE_DIR) + "/" + world_file, overrides);
  const World world = CompileWorld(loaded);
  const std::shared_ptr<const ResidualGpSlot> residual =
      with_gp ? CachedResidual(world_file, world) : nullptr;
  std::map<std::string, double> mpc, profile;
  double wall = 0.0, simulated = 0.0;
  for (auto _ : state) {
    Simulation simulation(
        world, with_gp ? MakeResidualMpcController(world, residual) : MakeMpcController(world));
    const auto start = std::chrono::steady_clock::now();
    simulation.AdvanceTo(seconds);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated += simulation.time();
    const auto metrics = simulation.Finish().controller_metrics;
    mpc = metrics.at("mpc");
    profile = metrics.at("mpc_profile");
  }
  state.counters["solve_ms_median"] = mpc["solve_ms.median"];
  state.counters["solve_ms_p95"] = mpc["solve_ms.p95"];
  state.counters["solve_ms_max"] = mpc["solve_ms.max"];
  state.counters["iterations_median"] = mpc["iterations_median"];
  state.counters["failures"] = mpc["failures"];
  state.counters["solves"] = mpc["solves"];
  state.counters["realtime_factor"] = simulated / wall;
  if (g_profile) {
    for (const char* key : {"f_ms", "grad_f_ms", "g_ms", "jac_g_ms", "h_ms", "linear_solver_ms",
                            "linearize_ms", "qp_ms", "rest_ms", "wall_ms"}) {
      state.counters[std::string("mean_") + key] = profile.at(key);
    }
  }
}

// The three models' loops and the GP-MPC one, each with Ipopt to convergence and with one SQP
// step per period on the structured QP (controller.mpc.solver); registered as
// ClosedLoop/<name> and ClosedLoop/sqp_rti_<name>.
struct Case {
  const char* name;
  const char* world;
  double seconds;
  bool with_gp;
};
constexpr Case kCases[] = {
    {"horizontal_p15_static_c", "worlds/paper/static_c.yaml", 60.0, false},
    {"model3d_p10_3d_a", "worlds/paper/3d_a.yaml", 60.0, false},
    {"tracking6dof_p20_spiral_feasible", "worlds/paper/track_spiral_feasible.yaml", 40.0, false},
    {"gp_mpc_tracking6dof_p20_spiral_feasible", "worlds/gp/track_spiral_feasible_gp_mpc.yaml", 40.0,
     true},
};

void RegisterClosedLoops() {
  const std::pair<const char*, const char*> solvers[] = {{"ipopt", ""}, {"sqp_rti", "sqp_rti_"}};
  for (const auto& [solver, prefix] : solvers) {
    for (const Case& c : kCases) {
      benchmark::RegisterBenchmark((std::string("ClosedLoop/") + prefix + c.name).c_str(),
                                   ClosedLoop, std::string(c.world), c.seconds, std::string(solver),
                                   c.with_gp)
          ->Iterations(1)
          ->Unit(benchmark::kSecond);
    }
  }
}

}  // namespace
}  // namespace auvsim

int main(int argc, char** argv) {
  // Our switch first: Google Benchmark rejects flags it does not know.
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--profile") == 0) {
      auvsim::g_profile = true;
    } else if (std::strncmp(argv[i], "--linear_solver=", 16) == 0) {
      auvsim::g_linear_solver = argv[i] + 16;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  auvsim::RegisterClosedLoops();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
