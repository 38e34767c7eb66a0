#pragma once
// Writes a simulation's run record as a run folder (engine/record/run_schema.h): every file
// `auvsim run` writes, each atomically, so a folder never holds a half-written file.

#include <filesystem>

#include "engine/sim/simulation.h"

namespace auvsim {

// Writes trajectory.csv, plan.csv / constraints.csv (closed loop), solves.csv (a controller
// that solved), route.csv (a planned route), obstacles.csv (moving obstacles), metrics.json
// (Finish() figures, or those so far), run.log and world.resolved.yaml into `dir`, which must
// exist. Throws std::runtime_error naming the file on an I/O failure.
void WriteRunFolder(const Simulation& simulation, const std::filesystem::path& dir);

}  // namespace auvsim
