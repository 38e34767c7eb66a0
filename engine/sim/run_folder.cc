#include "engine/sim/run_folder.h"

#include <string>

#include "engine/record/atomic_file.h"
#include "engine/record/run_schema.h"
#include "engine/spec/load_world.h"

namespace auvsim {

void WriteRunFolder(const Simulation& simulation, const std::filesystem::path& dir) {
  using namespace run_schema;
  WriteFileAtomically(dir / kTrajectoryFile, simulation.trajectory().ToCsv());
  if (simulation.closed_loop()) {
    WriteFileAtomically(dir / kPlanFile, simulation.plan_csv());
    WriteFileAtomically(dir / kConstraintsFile, simulation.constraints_csv());
  }
  if (simulation.solved()) WriteFileAtomically(dir / kSolvesFile, simulation.solves_csv());
  if (simulation.routed()) WriteFileAtomically(dir / kRouteFile, simulation.route_csv());
  if (simulation.moving_obstacles()) {
    WriteFileAtomically(dir / kObstaclesFile, simulation.obstacles_csv());
  }
  WriteFileAtomically(dir / kMetricsFile, MetricsToJson(simulation.metrics()));
  WriteFileAtomically(dir / kLogFile, simulation.log());
  WriteFileAtomically(dir / kResolvedWorldFile, WriteWorldYaml(simulation.world().spec));
}

}  // namespace auvsim
