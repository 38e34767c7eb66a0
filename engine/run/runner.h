#pragma once
// The run loop: plant, obstacle motion, clearance monitoring and the controller stepped on
// fixed time grids, with every output file of the run directory written atomically.

#include <atomic>
#include <filesystem>

#include "engine/run/metrics.h"
#include "engine/run/progress.h"
#include "engine/world/world.h"

namespace auvsim {

struct RunOptions {
  std::filesystem::path out_dir;  // must exist and be writable
  ProgressMode progress = ProgressMode::kAuto;
  // Set asynchronously (e.g. by a SIGINT handler) to stop the run cleanly.
  const std::atomic<bool>* stop_requested = nullptr;
};

// Exit codes of `auvsim run`.
enum ExitCode : int {
  kExitOk = 0,
  kExitExpectationFailed = 1,
  kExitBadInput = 2,
  kExitInternalFailure = 3,
  kExitInterrupted = 130,
};

struct RunResult {
  RunMetrics metrics;
  int exit_code = kExitOk;
};

// Simulates `world` and writes trajectory.csv, plan.csv, constraints.csv, obstacles.csv,
// metrics.json and run.log into options.out_dir (world.resolved.yaml is the caller's).
// Throws only for I/O failures of the output files themselves.
RunResult RunSimulation(const World& world, const RunOptions& options);

}  // namespace auvsim
