#pragma once
// The auvsim binary of this build as the end-to-end tests drive it: an argument vector (no
// shell), its stdout and stderr into a log file, the exit code back.

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace auvsim::testing {

// The whole file, or "" when it cannot be read (the assertion that follows says what is missing).
std::string ReadAll(const std::filesystem::path& file);
// A file of the source tree (e.g. "tests/app/data/noisy_turn.yaml"), whole; throws
// std::runtime_error naming it when it cannot be read.
std::string SourceFileText(const std::string& relative);

// Starts auvsim with `args` in `cwd` (the test's own folder when empty), its stdout and
// stderr into `log`; returns the pid.
pid_t SpawnAuvsim(const std::vector<std::string>& args, const std::filesystem::path& log,
                  const std::filesystem::path& cwd = {});
// The exit code of `pid` once it ends, or 128 + the signal that ended it.
int WaitForExit(pid_t pid);
// SpawnAuvsim and WaitForExit.
int RunAuvsim(const std::vector<std::string>& args, const std::filesystem::path& log,
              const std::filesystem::path& cwd = {});

}  // namespace auvsim::testing
