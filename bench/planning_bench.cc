// Route planning (control/planning/route_planner.h) on the planning worlds: the time of the
// controller's first plan (the run's planning_ms.first) from the vehicle's initial pose, the
// route's length over the straight line, and the closed loop's real-time factor with the planner
// against the same scene's MPC without it (the `_no_planner` twin).
//   build/bench/planning_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
//   (add --benchmark_counters_tabular=true for a table)
// (medians reported). Targets (issue 16): planning <= 100 ms per world with the default planner;
// the closed loop with planning >= 0.9 x the MPC's own real-time factor.

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <map>
#include <string>

#include "control/mpc/mpc_controller.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

World LoadPlanningWorld(const std::string& name) {
  return CompileWorld(
      LoadWorldFile(std::string(AUVSIM_SOURCE_DIR) + "/worlds/planning/" + name + ".yaml"));
}

double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// The controller's first plan, as a run makes it (the route follower's Dubins radius, 3-D where
// the prediction model has depth, from the first control period's measured pose), one per
// iteration; the figures are the run's own planner metrics.
void Plan(benchmark::State& state, const std::string& name) {
  const World world = LoadPlanningWorld(name);
  std::map<std::string, double> planner;
  double first_period_cpu_ms = 0.0;
  for (auto _ : state) {
    Simulation simulation(world, MakeMpcController(world));
    const double cpu_before = ThreadCpuMs();
    simulation.AdvanceTo(world.spec.controller.period);
    first_period_cpu_ms = ThreadCpuMs() - cpu_before;
    planner = simulation.Finish().controller_metrics.at("planner");
  }
  state.counters["planning_ms"] = planner.at("planning_ms.first");
  // The plan plus one MPC solve on this thread's CPU clock: on a loaded machine the wall-clock
  // planning_ms also counts the time other processes held the core.
  state.counters["first_period_cpu_ms"] = first_period_cpu_ms;
  state.counters["found"] = planner.at("route_found");
  state.counters["iterations"] = planner.at("iterations");
  state.counters["time_capped"] = planner.at("time_capped");
  if (planner.at("route_found") > 0.0) {
    state.counters["route_m"] = planner.at("route_length_m");
    state.counters["length_ratio"] = planner.at("length_ratio");
    state.counters["route_min_clearance_m"] = planner.at("route_min_clearance_m");
  }
}

// Simulated over wall time of one whole run (until the goal, a collision's end or the
// mission's duration) of `world`.
double RealTimeFactor(const World& world) {
  Simulation simulation(world, MakeMpcController(world));
  const auto start = std::chrono::steady_clock::now();
  simulation.AdvanceTo(world.spec.mission.duration);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return simulation.time() / wall;
}

void ClosedLoop(benchmark::State& state, const std::string& name) {
  const World planned = LoadPlanningWorld(name);
  const World unplanned = LoadPlanningWorld(name + "_no_planner");
  double with_planner = 0.0, without = 0.0;
  for (auto _ : state) {
    with_planner = RealTimeFactor(planned);
    without = RealTimeFactor(unplanned);
  }
  state.counters["realtime_factor_planner"] = with_planner;
  state.counters["realtime_factor_mpc"] = without;
  state.counters["realtime_ratio"] = with_planner / without;
}

void RegisterAll() {
  for (const char* name : {"pillar_wall", "u_barrier", "harbour", "wreck_pass", "no_route"}) {
    benchmark::RegisterBenchmark((std::string("Plan/") + name).c_str(), Plan, std::string(name))
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  // no_route has no closed loop to compare: its mission ends at t = 0.
  for (const char* name : {"pillar_wall", "u_barrier", "harbour", "wreck_pass"}) {
    benchmark::RegisterBenchmark((std::string("ClosedLoop/") + name).c_str(), ClosedLoop,
                                 std::string(name))
        ->Unit(benchmark::kSecond)
        ->Iterations(1);
  }
}

}  // namespace
}  // namespace auvsim

int main(int argc, char** argv) {
  auvsim::RegisterAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
