#include "app/sweep_command.h"

#include <cstdio>
#include <map>
#include <thread>

#include "app/exit_codes.h"
#include "sweep/expansion.h"
#include "sweep/local_executor.h"
#include "sweep/report.h"
#include "sweep/slurm_executor.h"
#include "sweep/sweep_dir.h"

namespace auvsim {
namespace {

int ExitCodeOf(const ExecutionSummary& s) {
  if (s.interrupted) return kExitInterrupted;
  if (s.incomplete > 0) return kExitInternalFailure;
  if (s.failed > 0) return kExitExpectationFailed;
  return kExitOk;
}

// The local executor as the command line sets it up; -j overrides `default_jobs`.
LocalExecutorOptions LocalOptions(const CommandLine& cl, const std::atomic<bool>& stop_requested,
                                  int default_jobs) {
  LocalExecutorOptions options;
  options.program = CurrentExecutable();
  options.jobs = cl.jobs.value_or(default_jobs);
  options.quiet = cl.quiet;
  options.stop_requested = &stop_requested;
  return options;
}

int Execute(const SweepDir& dir, const CommandLine& cl, const std::atomic<bool>& stop_requested) {
  const ExecutionSummary s = RunSweepLocally(
      dir, LocalOptions(cl, stop_requested,
                        static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))));
  if (!cl.quiet) {
    std::printf(
        "sweep %s: %zu run(s): %zu done before, %zu succeeded, %zu failed, %zu incomplete%s "
        "in %.1f s%s\n",
        dir.root.c_str(), s.total, s.already_done, s.succeeded, s.failed, s.incomplete,
        s.busy_elsewhere ? (", " + std::to_string(s.busy_elsewhere) + " running elsewhere").c_str()
                         : "",
        s.wall_s, s.interrupted ? " (interrupted: `auvsim sweep resume` continues)" : "");
  }
  return ExitCodeOf(s);
}

// The array task's share: its chunk, run one after another unless it has several CPUs. Runs
// that fail are recorded as failed; the task itself fails only when a run was left incomplete.
int RunChunk(const SweepDir& dir, const CommandLine& cl, const std::atomic<bool>& stop_requested) {
  LocalExecutorOptions options = LocalOptions(cl, stop_requested, 1);
  options.only = ChunkIndices(dir.manifest.runs.size(), *cl.slurm.chunk, *cl.slurm.chunk_size);
  if (options.only.empty()) return kExitOk;
  const ExecutionSummary s = RunSweepLocally(dir, options);
  const int code = ExitCodeOf(s);
  return code == kExitExpectationFailed ? kExitOk : code;
}

int SubmitSlurm(const SweepDir& dir, const CommandLine& cl) {
  SlurmSubmitOptions options;
  options.program = CurrentExecutable();
  options.partition = cl.slurm.partition;
  options.account = cl.slurm.account;
  options.time = cl.slurm.time;
  options.qos = cl.slurm.qos;
  options.sbatch_args = cl.slurm.sbatch_args;
  options.chunk_size = cl.slurm.chunk_size;
  options.max_parallel = cl.slurm.max_parallel;
  options.cpus_per_task = cl.jobs;
  options.dry_run = cl.slurm.dry_run;
  SlurmSubmission s;
  try {
    s = SubmitToSlurm(dir, options);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitInternalFailure;
  }
  for (const std::string& w : s.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (s.tasks.empty()) {
    std::printf("sweep %s: every run is done; nothing to submit\n", dir.root.c_str());
    return kExitOk;
  }
  auto print_argv = [](const char* what, const std::vector<std::string>& argv) {
    std::printf("%s:", what);
    for (const std::string& a : argv) std::printf(" %s", a.c_str());
    std::printf("\n");
  };
  if (cl.slurm.dry_run || !cl.quiet) {
    print_argv(cl.slurm.dry_run ? "would run" : "submitted", s.array_argv);
    print_argv(cl.slurm.dry_run ? "would run" : "submitted", s.report_argv);
  }
  if (!cl.slurm.dry_run && !cl.quiet) {
    std::printf(
        "sweep %s: array job %s (%zu task(s) of %d run(s)), report job %s; "
        "`auvsim sweep status %s` follows it\n",
        dir.root.c_str(), s.array_job_id.c_str(), s.tasks.size(), s.chunk_size,
        s.report_job_id.c_str(), dir.root.c_str());
  }
  return kExitOk;
}

int Status(const SweepDir& dir) {
  std::map<RunState, size_t> counts;
  std::map<std::string, size_t> reasons;
  for (const Manifest::Run& run : dir.manifest.runs) {
    const RunStatus status = ReadRunStatus(dir, run.id);
    ++counts[status.state];
    if (status.state == RunState::kFailed) ++reasons[status.reason];
  }
  std::printf("%s: %zu run(s): %zu succeeded, %zu failed, %zu running, %zu pending\n",
              dir.root.c_str(), dir.manifest.runs.size(), counts[RunState::kSucceeded],
              counts[RunState::kFailed], counts[RunState::kRunning], counts[RunState::kPending]);
  for (const auto& [reason, n] : reasons) std::printf("  failed: %zu x %s\n", n, reason.c_str());
  for (const std::string& line : SlurmQueueState(dir)) std::printf("  %s\n", line.c_str());
  return kExitOk;
}

int Report(const SweepDir& dir, const CommandLine& cl) {
  ReportOptions options;
  options.by = cl.by;
  ReportFiles files;
  try {
    files = WriteSweepReport(dir, options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
  for (const std::string& w : files.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (!cl.quiet) {
    std::printf("report of %zu run(s): %s, %s, %zu plot file(s), %s\n", files.rows,
                files.results.c_str(), files.summary.c_str(), files.plots.size(),
                files.page.c_str());
  }
  return kExitOk;
}

}  // namespace

int SweepCommand(const CommandLine& cl, const std::atomic<bool>& stop_requested) {
  const std::string& first = cl.positional[0];
  try {
    if (first == "status") return Status(OpenSweepDir(cl.positional[1]));
    if (first == "report") return Report(OpenSweepDir(cl.positional[1]), cl);
    if (first == "run-chunk") return RunChunk(OpenSweepDir(cl.positional[1]), cl, stop_requested);
    if (first == "resume") {
      const SweepDir dir = OpenSweepDir(cl.positional[1]);
      return cl.executor == "slurm" ? SubmitSlurm(dir, cl) : Execute(dir, cl, stop_requested);
    }
    // Everything is expanded and checked against the world before the folder is touched.
    const SweepSpec spec = ReadSweepFile(first);
    const Manifest manifest = ExpandSweep(spec);
    ValidateAgainstWorld(spec, manifest);
    const SweepDir dir = CreateSweepDir(*cl.out, spec, manifest);
    if (!cl.quiet) {
      std::printf("sweep %s: %zu run(s) of %s, manifest %s\n", first.c_str(), manifest.runs.size(),
                  dir.world.c_str(), (dir.root / "manifest.csv").c_str());
    }
    return cl.executor == "slurm" ? SubmitSlurm(dir, cl) : Execute(dir, cl, stop_requested);
  } catch (const SweepDirError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace auvsim
