#include "sweep/local_executor.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "engine/record/atomic_file.h"
#include "engine/record/run_schema.h"
#include "sweep/child_process.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// How long children get to stop on their own after a stop request before they are sent SIGINT.
constexpr std::chrono::milliseconds kStopGrace{2000};
constexpr std::chrono::milliseconds kPollInterval{20};

struct Child {
  pid_t pid;
  size_t index;
  RunLock lock;
};

// Starts a run with its stdout and stderr into `log` (truncated).
pid_t Spawn(const std::vector<std::string>& args, const fs::path& log) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + log.string() + ": " + std::strerror(errno));
  try {
    const pid_t pid = SpawnProcess(args, fd, /*search_path=*/false);
    ::close(fd);
    return pid;
  } catch (...) {
    ::close(fd);
    throw;
  }
}

std::string DescribeExit(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("signal ") + strsignal(WTERMSIG(status));
  return "status " + std::to_string(status);
}

std::string FormatDuration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

class SweepProgress {
 public:
  SweepProgress(const LocalExecutorOptions& options, size_t total)
      : out_(options.quiet ? nullptr : options.progress),
        terminal_(out_ && isatty(fileno(out_))),
        total_(total),
        start_(Clock::now()) {}

  void Update(const ExecutionSummary& s, size_t running, bool final) {
    if (!out_) return;
    const auto now = Clock::now();
    if (!final && now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    const size_t finished_now = s.succeeded + s.failed + s.incomplete;
    const size_t done = s.already_done + s.succeeded + s.failed;
    const size_t remaining = total_ - done - s.busy_elsewhere;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    std::string eta = "--";
    if (finished_now > 0 && remaining > 0) {
      eta = FormatDuration(elapsed / static_cast<double>(finished_now) * remaining);
    } else if (remaining == 0) {
      eta = "0:00";
    }
    std::fprintf(out_, "%ssweep: %zu/%zu done, %zu failed, %zu running, ETA %s, %s elapsed%s",
                 terminal_ ? "\r" : "", done, total_, s.failed, running, eta.c_str(),
                 FormatDuration(elapsed).c_str(), terminal_ && !final ? "\x1b[K" : "\n");
    std::fflush(out_);
  }

 private:
  std::FILE* out_;
  bool terminal_;
  size_t total_;
  Clock::time_point start_;
  Clock::time_point last_{};
};

}  // namespace

fs::path CurrentExecutable() { return fs::read_symlink("/proc/self/exe"); }

std::vector<std::string> RunArguments(const SweepDir& dir, size_t index, const fs::path& program) {
  const std::string& id = dir.manifest.runs[index].id;
  std::vector<std::string> args = {program.string(),        "run",    dir.world.string(), "--out",
                                   dir.RunDir(id).string(), "--quiet"};
  if (!dir.render) args.push_back("--no-render");
  for (const std::string& kv : dir.manifest.Overrides(index)) {
    args.push_back("--set");
    args.push_back(kv);
  }
  return args;
}

ExecutionSummary RunSweepLocally(const SweepDir& dir, const LocalExecutorOptions& options) {
  const auto start = Clock::now();
  std::vector<size_t> indices = options.only;
  if (indices.empty()) {
    for (size_t i = 0; i < dir.manifest.runs.size(); ++i) indices.push_back(i);
  }
  ExecutionSummary summary;
  summary.total = indices.size();
  std::deque<size_t> queue;
  for (size_t i : indices) {
    const RunState state = ReadRunStatus(dir, dir.manifest.runs[i].id).state;
    if (state == RunState::kSucceeded || state == RunState::kFailed) {
      ++summary.already_done;
    } else {
      queue.push_back(i);
    }
  }

  std::error_code ignored;
  fs::create_directories(dir.root / "logs", ignored);
  fs::create_directories(dir.root / "runs", ignored);
  SweepProgress progress(options, summary.total);
  std::vector<Child> running;
  const int jobs = std::max(1, options.jobs);
  std::optional<Clock::time_point> stop_at;
  bool forwarded = false;
  bool changed = false;  // a run finished since the last progress line

  while (!queue.empty() || !running.empty()) {
    if (!stop_at && options.stop_requested && options.stop_requested->load()) {
      stop_at = Clock::now();
      summary.interrupted = true;
      queue.clear();
    }
    if (stop_at && !forwarded && Clock::now() - *stop_at > kStopGrace) {
      for (const Child& c : running) ::kill(c.pid, SIGINT);
      forwarded = true;
    }
    while (!stop_at && running.size() < static_cast<size_t>(jobs) && !queue.empty()) {
      const size_t index = queue.front();
      queue.pop_front();
      const std::string& id = dir.manifest.runs[index].id;
      std::optional<RunLock> lock = RunLock::TryAcquire(dir.LockFile(id));
      if (!lock) {
        ++summary.busy_elsewhere;
        continue;
      }
      // Another executor may have finished it between our scan and the lock.
      const RunState state = ReadRunStatus(dir, id).state;
      if (state == RunState::kSucceeded || state == RunState::kFailed) {
        ++summary.already_done;
        continue;
      }
      fs::remove(dir.ExitFile(id), ignored);
      const pid_t pid = Spawn(RunArguments(dir, index, options.program), dir.LogFile(id));
      running.push_back({pid, index, std::move(*lock)});
    }

    if (changed) progress.Update(summary, running.size(), false);
    changed = false;
    bool reaped = false;
    for (size_t k = 0; k < running.size();) {
      int status = 0;
      if (::waitpid(running[k].pid, &status, WNOHANG) != running[k].pid) {
        ++k;
        continue;
      }
      reaped = true;
      const std::string& id = dir.manifest.runs[running[k].index].id;
      WriteFileAtomically(dir.ExitFile(id), DescribeExit(status) + "\n");
      const RunStatus run = ReadRunStatus(dir, id);  // still locked by us: never "running"
      if (run.state == RunState::kSucceeded) {
        ++summary.succeeded;
      } else if (run.state == RunState::kFailed) {
        ++summary.failed;
      } else {
        ++summary.incomplete;
      }
      running.erase(running.begin() + static_cast<long>(k));  // releases the lock
    }
    if (reaped) {
      changed = true;  // reported once the freed slots are refilled
    } else {
      std::this_thread::sleep_for(kPollInterval);
    }
  }
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  progress.Update(summary, 0, true);
  return summary;
}

}  // namespace auvsim
