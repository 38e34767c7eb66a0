#pragma once
// The Slurm executor: one job array over chunks of the manifest, each array task running its
// chunk with the local executor (`auvsim sweep run-chunk DIR --chunk K --chunk-size S`), then an
// aggregation job (`auvsim sweep report DIR`) chained with --dependency=afterany. sbatch gets
// argument vectors; the batch scripts written into DIR/slurm/ name no sweep value at all (they
// run "$@" as sbatch passed it), so nothing of a sweep file passes through a shell. The sweep
// folder must be on a filesystem every node sees.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep/sweep_dir.h"

namespace auvsim {

struct SlurmSubmitOptions {
  std::filesystem::path program;  // the auvsim binary the tasks run (must be on every node)
  std::optional<std::string> partition, account, time, qos;
  std::vector<std::string> sbatch_args;
  std::optional<int> chunk_size;     // runs per task; default: about kTaskTargetSeconds of runs
  std::optional<int> max_parallel;   // %P
  std::optional<int> cpus_per_task;  // --cpus-per-task (the chunk's -j); default 1
  bool dry_run = false;
  std::string sbatch = "sbatch";
};

// A task should last minutes: long enough that Slurm's per-task cost is amortised, short enough
// that a killed task loses little.
inline constexpr double kTaskTargetSeconds = 300.0;

struct SlurmSubmission {
  int chunk_size = 1;
  std::vector<int> tasks;  // array indices (all chunks, or those with runs not done)
  std::vector<std::string> array_argv, report_argv;  // sbatch argument vectors
  std::string array_job_id, report_job_id;           // empty in a dry run
  std::vector<std::string> warnings;                 // e.g. a local filesystem
};

// The chunk size for runs of `sim_seconds` simulated each (estimated at 10x real time), at least
// enough that the array stays within `max_array_size` tasks.
int DefaultChunkSize(size_t runs, double sim_seconds, size_t max_array_size = 1000);

// Writes DIR/slurm/{task,report}.sh and submits (unless dry_run). Throws std::runtime_error
// when sbatch fails, with its message. Only chunks with runs not yet done are submitted.
SlurmSubmission SubmitToSlurm(const SweepDir& dir, const SlurmSubmitOptions& options);

// Indices of the manifest rows of chunk `chunk` of size `chunk_size`.
std::vector<size_t> ChunkIndices(size_t runs, int chunk, int chunk_size);

// A warning when `path` is on a filesystem other nodes do not see (ext4, xfs, tmpfs, ...), or
// an empty string for NFS, Lustre, GPFS, BeeGFS, CephFS, CIFS and the like.
std::string SharedFilesystemWarning(const std::filesystem::path& path);

// Lines of `squeue` for the sweep's jobs (empty when none are queued or Slurm is unreachable).
std::vector<std::string> SlurmQueueState(const SweepDir& dir);

}  // namespace auvsim
