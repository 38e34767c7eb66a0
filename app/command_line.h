#pragma once
// Parsing of `auvsim <command> [arguments] [options]`. Mistakes throw UsageError, which the
// entry point reports with the usage text and exit code 2.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace auvsim {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `auvsim sweep --executor slurm` options, passed through to sbatch as argument vectors.
struct SlurmOptions {
  std::optional<std::string> partition, account, time, qos;
  std::vector<std::string> sbatch_args;  // --sbatch-arg, each one argument
  std::optional<int> chunk_size;         // runs per array task
  std::optional<int> chunk;              // sweep run-chunk: the array task's index
  std::optional<int> max_parallel;       // the array's %P throttle
  bool dry_run = false;                  // print the sbatch argv and script, submit nothing
};

struct CommandLine {
  std::string command;                  // run, check, render, plot, train-gp, sweep, help
  std::vector<std::string> positional;  // world file or run directories
  std::vector<std::string> overrides;   // --set key=value, in order
  std::optional<std::string> out;       // --out
  bool quiet = false;
  bool no_render = false;
  bool no_video = false;
  bool no_frames = false;
  bool no_plots = false;
  std::optional<std::string> camera;
  std::optional<int> width, height;
  std::optional<double> fps;
  // sweep
  std::optional<int> jobs;         // -j, --jobs
  std::optional<std::string> by;   // sweep report --by KEY
  std::string executor = "local";  // --executor local|slurm
  SlurmOptions slurm;
};

CommandLine ParseCommandLine(const std::vector<std::string>& args);
std::string UsageText();

}  // namespace auvsim
