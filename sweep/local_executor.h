#pragma once
// The local executor: a pool of `auvsim run` child processes, at most `jobs` at once, over the
// runs of a sweep folder that are not done. Each child gets an argument vector (posix_spawn,
// never a shell) and its overrides as `--set key=value` arguments, so no value is ever
// interpreted as a command. A run is taken only under its lock (DIR/runs/<id>.lock), so two
// executors on one folder never run the same run at once. On a stop request no new run starts;
// the children got the terminal's Ctrl-C themselves, those that did not (a signal sent to this
// process alone) get SIGINT after a grace period, and every child is waited for.

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep/sweep_dir.h"

namespace auvsim {

struct LocalExecutorOptions {
  std::filesystem::path program;  // the auvsim binary the children run
  int jobs = 1;
  bool quiet = false;
  std::FILE* progress = stderr;
  const std::atomic<bool>* stop_requested = nullptr;
  // The manifest indices to run (a Slurm array task's chunk); all runs when empty.
  std::vector<size_t> only;
};

struct ExecutionSummary {
  size_t total = 0;           // runs considered
  size_t already_done = 0;    // had a complete metrics.json before we started
  size_t succeeded = 0;       // finished now
  size_t failed = 0;          // finished now with a failure reason
  size_t incomplete = 0;      // exited without a complete metrics.json (redone by resume)
  size_t busy_elsewhere = 0;  // locked by another executor
  bool interrupted = false;
  double wall_s = 0.0;
};

// The argument vector of run `index` (program first).
std::vector<std::string> RunArguments(const SweepDir& dir, size_t index,
                                      const std::filesystem::path& program);

ExecutionSummary RunSweepLocally(const SweepDir& dir, const LocalExecutorOptions& options);

// The program running now (/proc/self/exe), for children and batch scripts.
std::filesystem::path CurrentExecutable();

}  // namespace auvsim
