// Route planning (control/planning/route_planner.h) on the planning worlds: the time of one
// Plan() from the vehicle's initial pose around the world's obstacles, the route's length over
// the straight line, and the closed loop's real-time factor with the planner against the same
// scene's MPC without it (the `_no_planner` twin).
//   build/bench/planning_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
//   (add --benchmark_counters_tabular=true for a table)
// (medians reported). Targets (issue 16): planning <= 100 ms per world with the default planner;
// the closed loop with planning >= 0.9 x the MPC's own real-time factor.

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "control/mpc/mpc_controller.h"
#include "control/planning/route_planner.h"
#include "control/planning/turning_radius.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

World LoadPlanningWorld(const std::string& name) {
  return CompileWorld(
      LoadWorldFile(std::string(AUVSIM_SOURCE_DIR) + "/worlds/planning/" + name + ".yaml"));
}

// One search per iteration with the steady full-rudder turn radius (the radius the route
// follower starts from; the controller's yaw-rate bound can only widen it).
void Plan(benchmark::State& state, const std::string& name) {
  const World world = LoadPlanningWorld(name);
  const InitialStateSpec& initial = world.spec.vehicle.initial;
  const RoutePlanner planner(world, MeasureSteadyTurn(world.spec).radius, false);
  const ObstacleStates obstacles = RoutePlanner::StaticObstacles(world);
  PlanOutcome out;
  for (auto _ : state) {
    out = planner.Plan(Vec3(initial.x, initial.y, initial.z), initial.psi,
                       world.spec.mission.goal->position, obstacles);
  }
  state.counters["planning_ms"] = out.planning_ms;
  state.counters["found"] = out.found ? 1.0 : 0.0;
  state.counters["iterations"] = static_cast<double>(out.iterations);
  state.counters["time_capped"] = out.time_capped ? 1.0 : 0.0;
  if (out.found) {
    state.counters["route_m"] = out.route.length();
    state.counters["length_ratio"] = out.route.length() / out.straight_line_m;
    state.counters["route_min_clearance_m"] = out.route_min_clearance_m;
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
  for (const char* name : {"pillar_wall", "u_barrier", "no_route"}) {
    benchmark::RegisterBenchmark((std::string("Plan/") + name).c_str(), Plan, std::string(name))
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  // no_route has no closed loop to compare: its mission ends at t = 0.
  for (const char* name : {"pillar_wall", "u_barrier"}) {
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
