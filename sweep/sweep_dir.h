#pragma once
// The folder of one sweep:
//   DIR/sweep.json       the base world, render flag and run count (what resume needs)
//   DIR/manifest.csv     the runs and their overrides, written before anything runs
//   DIR/runs/<id>/       each run's `auvsim run` folder; metrics.json is its commit mark
//   DIR/runs/<id>.lock   held (flock) by whoever runs <id>, so nothing runs twice at once
//   DIR/logs/<id>.log    the run's stdout and stderr; <id>.exit its last exit code
// A run is done when its metrics.json is complete and not from an interrupted run.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "sweep/expansion.h"

namespace auvsim {

// A sweep folder that cannot be created, opened or does not match (exit 2).
class SweepDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SweepDir {
  std::filesystem::path root;
  std::filesystem::path world;  // absolute
  std::filesystem::path sweep_file;
  bool render = false;
  Manifest manifest;

  std::filesystem::path RunDir(const std::string& id) const { return root / "runs" / id; }
  std::filesystem::path LockFile(const std::string& id) const {
    return root / "runs" / (id + ".lock");
  }
  std::filesystem::path LogFile(const std::string& id) const {
    return root / "logs" / (id + ".log");
  }
  std::filesystem::path ExitFile(const std::string& id) const {
    return root / "logs" / (id + ".exit");
  }
};

// Writes sweep.json and manifest.csv atomically into `root` (created). A folder that already
// holds the same manifest is reused as is (a second `sweep` continues like `resume`); one with
// a different manifest is an error.
SweepDir CreateSweepDir(const std::filesystem::path& root, const SweepSpec& spec,
                        const Manifest& manifest);
SweepDir OpenSweepDir(const std::filesystem::path& root);

enum class RunState { kPending, kRunning, kSucceeded, kFailed };
const char* RunStateName(RunState state);

struct RunStatus {
  RunState state = RunState::kPending;
  // kFailed: "fault: ...", "collision", "goal not reached", "expectation: ...";
  // kPending after an attempt that left no metrics: "exit 3 (see logs/<id>.log)".
  std::string reason;
};

// From the run folder and its lock. Done runs (succeeded or failed) have a complete
// metrics.json; a run whose lock is held is running. With `metrics`, a done run's metrics.json
// is handed back parsed, so its reader (the results) need not read the file again.
RunStatus ReadRunStatus(const SweepDir& dir, const std::string& id,
                        nlohmann::ordered_json* metrics = nullptr);
// Whether a parsed metrics.json marks a finished run, and its failure reason ("" = success).
// Anything but an object with a stop_reason (a truncated file parses to "discarded") is not.
bool MetricsMarkDone(const nlohmann::ordered_json& metrics, std::string* failure_reason);

// An exclusive flock on a run's lock file, released on destruction or when the process dies.
class RunLock {
 public:
  static std::optional<RunLock> TryAcquire(const std::filesystem::path& file);
  RunLock(RunLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  RunLock& operator=(RunLock&& other) noexcept;
  ~RunLock();

 private:
  explicit RunLock(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace auvsim
