#pragma once
// `auvsim run` without the command line: the world's built-in controller on the closed loop,
// progress for people, a clean stop on request, and the run folder written at the end.

#include <atomic>
#include <filesystem>

#include "app/exit_codes.h"
#include "app/progress.h"
#include "engine/record/metrics.h"
#include "engine/world/world.h"

namespace auvsim {

struct RunOptions {
  std::filesystem::path out_dir;  // must exist and be writable
  ProgressMode progress = ProgressMode::kAuto;
  // Set asynchronously (e.g. by a SIGINT handler) to stop the run cleanly.
  const std::atomic<bool>* stop_requested = nullptr;
};

struct RunResult {
  RunMetrics metrics;
  int exit_code = kExitOk;
};

// Simulates `world` and writes its run folder. A controller that cannot be built is a fault of
// the run (exit 3, files written). Throws only for I/O failures of the output files themselves.
RunResult RunWorld(const World& world, const RunOptions& options);

}  // namespace auvsim
