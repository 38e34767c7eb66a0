#include "sweep/slurm_executor.h"

#include <fcntl.h>
#include <sys/statfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "engine/record/atomic_file.h"
#include "engine/record/file_text.h"
#include "sweep/child_process.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

// Each task runs the chunk given by its array index; the arguments come from sbatch's argv.
constexpr const char* kTaskScript = R"(#!/bin/sh
# Written by auvsim sweep --executor slurm. Arguments (from sbatch's argument vector):
# PROGRAM SWEEP_DIR CHUNK_SIZE JOBS. No sweep value appears here.
exec "$1" sweep run-chunk "$2" --chunk "$SLURM_ARRAY_TASK_ID" --chunk-size "$3" -j "$4" --quiet
)";
constexpr const char* kReportScript = R"(#!/bin/sh
# Written by auvsim sweep --executor slurm: the aggregation after every array task ended.
exec "$1" sweep report "$2"
)";

struct Captured {
  int status = 0;
  std::string out;
};

// Runs argv (PATH lookup, no shell) and captures stdout and stderr together.
Captured RunCapture(const std::vector<std::string>& args) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  pid_t pid = -1;
  try {
    pid = SpawnProcess(args, pipe_fds[1], /*search_path=*/true);
  } catch (...) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    throw;
  }
  ::close(pipe_fds[1]);
  Captured result;
  char buffer[4096];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
    result.out.append(buffer, n);
  ::close(pipe_fds[0]);
  ::waitpid(pid, &result.status, 0);
  return result;
}

std::string Trimmed(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return text;
}

std::string Joined(const std::vector<std::string>& args) {
  std::string out;
  for (const std::string& a : args) out += (out.empty() ? "" : " ") + a;
  return out;
}

void CommonOptions(const SlurmSubmitOptions& o, std::vector<std::string>* argv) {
  if (o.partition) argv->push_back("--partition=" + *o.partition);
  if (o.account) argv->push_back("--account=" + *o.account);
  if (o.time) argv->push_back("--time=" + *o.time);
  if (o.qos) argv->push_back("--qos=" + *o.qos);
  for (const std::string& a : o.sbatch_args) argv->push_back(a);
}

std::string Submit(const std::vector<std::string>& argv) {
  const Captured c = RunCapture(argv);
  const std::string out = Trimmed(c.out);
  if (!WIFEXITED(c.status) || WEXITSTATUS(c.status) != 0 || out.empty()) {
    throw std::runtime_error("sbatch failed (" + Joined(argv) + "): " + out);
  }
  // --parsable prints "jobid" or "jobid;cluster"; take the last line (warnings may precede it).
  const std::string last =
      out.substr(out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1);
  return last.substr(0, last.find(';'));
}

// DIR/slurm/jobs.json: one entry per submission; an empty array when absent or unreadable.
nlohmann::ordered_json ReadJobs(const fs::path& file) {
  const std::optional<std::string> text = ReadFileText(file);
  if (!text) return nlohmann::ordered_json::array();
  auto jobs = nlohmann::ordered_json::parse(*text, nullptr, false);
  return jobs.is_array() ? jobs : nlohmann::ordered_json::array();
}

}  // namespace

int DefaultChunkSize(size_t runs, double sim_seconds, size_t max_array_size) {
  const double run_seconds = std::max(0.1, sim_seconds / 10.0);
  size_t chunk = static_cast<size_t>(std::max(1.0, std::floor(kTaskTargetSeconds / run_seconds)));
  chunk = std::max(chunk, (runs + max_array_size - 1) / max_array_size);
  return static_cast<int>(std::max<size_t>(1, std::min(chunk, std::max<size_t>(1, runs))));
}

std::vector<size_t> ChunkIndices(size_t runs, int chunk, int chunk_size) {
  std::vector<size_t> out;
  const size_t first = static_cast<size_t>(chunk) * chunk_size;
  for (size_t i = first; i < std::min(runs, first + chunk_size); ++i) out.push_back(i);
  return out;
}

std::string SharedFilesystemWarning(const fs::path& path) {
  struct statfs info {};
  if (::statfs(path.c_str(), &info) != 0)
    return "cannot inspect the filesystem of " + path.string();
  struct Local {
    unsigned long magic;
    const char* name;
  };
  constexpr Local kLocal[] = {{0xEF53, "ext4"},      {0x58465342, "xfs"},
                              {0x9123683E, "btrfs"}, {0x01021994, "tmpfs"},
                              {0x858458f6, "ramfs"}, {0x794c7630, "overlayfs"},
                              {0xF2F52010, "f2fs"},  {0x2fc12fc1, "zfs"}};
  for (const Local& l : kLocal) {
    if (static_cast<unsigned long>(info.f_type) == l.magic) {
      return path.string() + " is on a local filesystem (" + l.name +
             "): every node must see the sweep folder and the auvsim binary; unless this "
             "cluster is this machine, use a shared filesystem (NFS, Lustre, GPFS, BeeGFS, ...)";
    }
  }
  return "";
}

SlurmSubmission SubmitToSlurm(const SweepDir& dir, const SlurmSubmitOptions& options) {
  SlurmSubmission s;
  const size_t runs = dir.manifest.runs.size();
  const nlohmann::ordered_json previous = ReadJobs(dir.root / "slurm" / "jobs.json");
  if (options.chunk_size) {
    s.chunk_size = *options.chunk_size;
  } else if (!previous.empty()) {
    s.chunk_size = previous.back().value("chunk_size", 1);  // resume keeps the chunks
  } else {
    const double duration =
        WorldTemplate::FromFile(dir.world).Load(dir.manifest.Overrides(0)).spec.mission.duration;
    s.chunk_size = DefaultChunkSize(runs, duration);
  }
  const int chunks = static_cast<int>((runs + s.chunk_size - 1) / s.chunk_size);
  for (int c = 0; c < chunks; ++c) {
    for (size_t i : ChunkIndices(runs, c, s.chunk_size)) {
      const RunState state = ReadRunStatus(dir, dir.manifest.runs[i].id).state;
      if (state == RunState::kPending) {
        s.tasks.push_back(c);
        break;
      }
    }
  }
  for (const fs::path& p : {dir.root, options.program}) {
    if (std::string w = SharedFilesystemWarning(p); !w.empty()) s.warnings.push_back(w);
  }

  const fs::path slurm = dir.root / "slurm";
  fs::create_directories(slurm);
  const fs::path task_script = fs::absolute(slurm / "task.sh");
  const fs::path report_script = fs::absolute(slurm / "report.sh");
  WriteFileAtomically(task_script, kTaskScript);
  WriteFileAtomically(report_script, kReportScript);
  fs::permissions(task_script, fs::perms::owner_exec, fs::perm_options::add);
  fs::permissions(report_script, fs::perms::owner_exec, fs::perm_options::add);

  const fs::path root = fs::absolute(dir.root);
  std::string array;
  for (size_t k = 0; k < s.tasks.size(); ++k) {
    // Runs of consecutive indices as a-b.
    size_t end = k;
    while (end + 1 < s.tasks.size() && s.tasks[end + 1] == s.tasks[end] + 1) ++end;
    if (!array.empty()) array += ',';
    array += std::to_string(s.tasks[k]);
    if (end > k) {
      array += '-';
      array += std::to_string(s.tasks[end]);
    }
    k = end;
  }
  if (options.max_parallel) array += "%" + std::to_string(*options.max_parallel);
  const int cpus = options.cpus_per_task.value_or(1);
  s.array_argv = {options.sbatch,
                  "--parsable",
                  "--job-name=auvsim-sweep",
                  "--array=" + array,
                  "--cpus-per-task=" + std::to_string(cpus),
                  "--output=" + (fs::absolute(slurm) / "task-%A_%a.out").string()};
  CommonOptions(options, &s.array_argv);
  for (const std::string& a : {task_script.string(), options.program.string(), root.string(),
                               std::to_string(s.chunk_size), std::to_string(cpus)}) {
    s.array_argv.push_back(a);
  }
  s.report_argv = {options.sbatch, "--parsable", "--job-name=auvsim-sweep-report",
                   "--output=" + (fs::absolute(slurm) / "report-%j.out").string()};
  CommonOptions(options, &s.report_argv);
  for (const std::string& a : {report_script.string(), options.program.string(), root.string()}) {
    s.report_argv.push_back(a);
  }
  // The report waits for the array; its id is known only once the array is submitted.
  const auto depend_on = [&s](const std::string& array_job) {
    s.report_argv.insert(s.report_argv.begin() + 2, "--dependency=afterany:" + array_job);
  };
  if (options.dry_run || s.tasks.empty()) {
    if (!s.tasks.empty()) depend_on("<array job>");
    return s;
  }
  s.array_job_id = Submit(s.array_argv);
  depend_on(s.array_job_id);
  s.report_job_id = Submit(s.report_argv);

  // The jobs of every submission, for status and resume.
  nlohmann::ordered_json jobs = previous;
  jobs.push_back({{"array_job", s.array_job_id},
                  {"report_job", s.report_job_id},
                  {"chunk_size", s.chunk_size},
                  {"tasks", s.tasks}});
  WriteFileAtomically(slurm / "jobs.json", jobs.dump(2) + "\n");
  return s;
}

std::vector<std::string> SlurmQueueState(const SweepDir& dir) {
  const nlohmann::ordered_json jobs = ReadJobs(dir.root / "slurm" / "jobs.json");
  if (jobs.empty()) return {};
  std::string ids;
  for (const auto& j : jobs) {
    for (const char* key : {"array_job", "report_job"}) {
      if (!ids.empty()) ids += ',';
      ids += j.value(key, std::string());
    }
  }
  std::vector<std::string> lines;
  // The non-blank output lines of a command that succeeded, each prefixed with its name.
  auto add_lines_of = [&lines](const std::vector<std::string>& argv) {
    const Captured c = RunCapture(argv);
    if (!WIFEXITED(c.status) || WEXITSTATUS(c.status) != 0) return;
    size_t start = 0;
    while (start < c.out.size()) {
      const size_t end = c.out.find('\n', start);
      const std::string line =
          Trimmed(c.out.substr(start, end == std::string::npos ? end : end - start));
      if (!line.empty()) lines.push_back(argv[0] + ": " + line);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  };
  try {
    add_lines_of({"squeue", "--noheader", "--array", "--jobs=" + ids, "--format=%i %j %T %R"});
    add_lines_of({"sacct", "--noheader", "--parsable2", "--allocations", "--jobs=" + ids,
                  "--format=JobID,JobName,State,ExitCode"});
  } catch (const std::exception&) {
    // No Slurm commands here: the run folders alone give the status.
  }
  return lines;
}

}  // namespace auvsim
