#include "app/run_world.h"

#include <exception>

#include "app/controller_factory.h"
#include "engine/sim/run_folder.h"
#include "engine/sim/simulation.h"

namespace auvsim {

RunResult RunWorld(const World& world, const RunOptions& options) {
  Simulation simulation(world);
  try {
    simulation.SetController(MakeController(world));
  } catch (const std::exception& e) {
    simulation.Fault(std::string("internal failure: ") + e.what());
  }
  ProgressReporter progress(options.progress, simulation.duration());
  while (!simulation.done()) {
    if (options.stop_requested != nullptr && options.stop_requested->load()) {
      simulation.Interrupt();
      break;
    }
    simulation.Step();
    progress.Update(simulation.time());
  }
  RunResult result;
  result.metrics = simulation.Finish();
  progress.Finish(result.metrics.sim_time_s);
  WriteRunFolder(simulation, options.out_dir);
  if (result.metrics.stop_reason == "interrupted") {
    result.exit_code = kExitInterrupted;
  } else if (result.metrics.fault_time_s) {
    result.exit_code = kExitInternalFailure;
  } else if (!result.metrics.AllExpectationsHold()) {
    result.exit_code = kExitExpectationFailed;
  }
  return result;
}

}  // namespace auvsim
