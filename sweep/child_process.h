#pragma once
// Child processes of the executors (`auvsim run` children, sbatch, squeue, sacct): argument
// vectors handed to posix_spawn, never a shell, so no sweep value is ever read as a command.

#include <sys/types.h>

#include <string>
#include <vector>

namespace auvsim {

// Starts `args` (args[0] a path, or with `search_path` a name looked up on PATH) with stdin
// from /dev/null and stdout and stderr both on `output_fd`; returns its pid. Throws
// std::runtime_error naming args[0] when it cannot start.
pid_t SpawnProcess(const std::vector<std::string>& args, int output_fd, bool search_path);

}  // namespace auvsim
