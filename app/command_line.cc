#include "app/command_line.h"

#include <charconv>
#include <cmath>

namespace auvsim {
namespace {

const std::vector<std::string> kCommands = {"run",  "check",    "render", "report",
                                            "plot", "train-gp", "sweep",  "help"};

template <class T>
T ParseNumber(const std::string& option, const std::string& text) {
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    throw UsageError(option + ": expected a number, got '" + text + "'");
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value) || value <= 0) {
      throw UsageError(option + ": expected a positive number, got '" + text + "'");
    }
  }
  return value;
}

}  // namespace

std::string UsageText() {
  return R"(usage: auvsim <command> [arguments] [options]

commands:
  run WORLD          simulate headlessly; writes trajectory.csv, metrics.json,
                     world.resolved.yaml, run.log, frames, video.mp4, plots and
                     report.html
  check WORLD        validate a world file (and its overrides) without running it
  render RUNDIR      re-render the frames, video, plots and report of a finished run
  report RUNDIR      rewrite RUNDIR/report.html from the folder's files
  plot RUNDIR...     comparison plots of several runs (into --out, default ./plots)
  train-gp WORLD     excite the plant and fit the GP residual model (needs --out FILE)
  sweep FILE --out DIR   expand a sweep file into DIR/manifest.csv and run every run
                         (DIR/runs/<id>/), see docs/sweeps.md
  sweep resume DIR   run what has no complete metrics.json yet
  sweep status DIR   succeeded / failed / running / pending runs, failures by reason
  sweep report DIR   results.csv, summary.json, plots and report.html (--by KEY groups)

options:
  --out DIR          output folder (run: default runs/<world name>/)
  --set KEY=VALUE    override a world field by dotted path, e.g. vehicle.initial.u=1.2
  --seed N           same as --set noise.seed=N
  --quiet            no progress output
  --no-render        skip frames, video and plots
  --no-video         skip video.mp4
  --no-frames        skip frames/*.png
  --no-plots         skip plots/
  --camera NAME      chase, top, orbit or fixed
  --width W, --height H, --fps F   render size and rate

sweep options:
  -j N, --jobs N     local executor: runs at once (default: all cores)
  --by KEY           report: group the summary by a manifest column
  --executor NAME    local (default) or slurm
  --partition P, --account A, --time T, --qos Q   sbatch options (slurm)
  --sbatch-arg ARG   one more sbatch argument, repeatable (slurm)
  --chunk-size N     runs per array task (slurm; default: about 5 minutes of runs)
  --max-parallel P   at most P array tasks at once, sbatch --array=...%P (slurm)
  --dry-run          print the sbatch command and script instead of submitting (slurm)

exit codes: 0 completed and every expectation held; 1 an expectation failed;
            2 bad command line or world file; 3 internal failure; 130 interrupted
)";
}

CommandLine ParseCommandLine(const std::vector<std::string>& args) {
  CommandLine cl;
  if (args.empty()) throw UsageError("missing command");
  cl.command = args[0];
  if (cl.command == "--help" || cl.command == "-h") cl.command = "help";
  bool known = false;
  for (const std::string& c : kCommands) known = known || c == cl.command;
  if (!known) throw UsageError("unknown command '" + cl.command + "'");

  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(arg + ": missing value");
      return args[++i];
    };
    if (arg == "--set") {
      const std::string& kv = value();
      if (kv.find('=') == std::string::npos) {
        throw UsageError("--set: expected KEY=VALUE, got '" + kv + "'");
      }
      cl.overrides.push_back(kv);
    } else if (arg == "--seed") {
      cl.overrides.push_back("noise.seed=" + std::to_string(ParseNumber<unsigned>(arg, value())));
    } else if (arg == "--out") {
      cl.out = value();
    } else if (arg == "--quiet") {
      cl.quiet = true;
    } else if (arg == "--no-render") {
      cl.no_render = true;
    } else if (arg == "--no-video") {
      cl.no_video = true;
    } else if (arg == "--no-frames") {
      cl.no_frames = true;
    } else if (arg == "--no-plots") {
      cl.no_plots = true;
    } else if (arg == "--camera") {
      cl.camera = value();
    } else if (arg == "--width") {
      cl.width = ParseNumber<int>(arg, value());
    } else if (arg == "--height") {
      cl.height = ParseNumber<int>(arg, value());
    } else if (arg == "--fps") {
      cl.fps = ParseNumber<double>(arg, value());
    } else if (arg == "-j" || arg == "--jobs") {
      cl.jobs = ParseNumber<int>(arg, value());
      if (*cl.jobs < 1) throw UsageError(arg + ": expected at least 1, got " + args[i]);
    } else if (arg == "--by") {
      cl.by = value();
    } else if (arg == "--executor") {
      cl.executor = value();
      if (cl.executor != "local" && cl.executor != "slurm") {
        throw UsageError("--executor: expected local or slurm, got '" + cl.executor + "'");
      }
    } else if (arg == "--partition") {
      cl.slurm.partition = value();
    } else if (arg == "--account") {
      cl.slurm.account = value();
    } else if (arg == "--time") {
      cl.slurm.time = value();
    } else if (arg == "--qos") {
      cl.slurm.qos = value();
    } else if (arg == "--sbatch-arg") {
      cl.slurm.sbatch_args.push_back(value());
    } else if (arg == "--chunk-size") {
      cl.slurm.chunk_size = ParseNumber<int>(arg, value());
      if (*cl.slurm.chunk_size < 1) throw UsageError(arg + ": expected at least 1");
    } else if (arg == "--max-parallel") {
      cl.slurm.max_parallel = ParseNumber<int>(arg, value());
      if (*cl.slurm.max_parallel < 1) throw UsageError(arg + ": expected at least 1");
    } else if (arg == "--chunk") {
      cl.slurm.chunk = ParseNumber<int>(arg, value());
      if (*cl.slurm.chunk < 0) throw UsageError(arg + ": expected 0 or more");
    } else if (arg == "--dry-run") {
      cl.slurm.dry_run = true;
    } else if (arg == "--help" || arg == "-h") {
      cl.command = "help";
    } else if (arg.starts_with("--")) {
      throw UsageError("unknown option '" + arg + "'");
    } else {
      cl.positional.push_back(arg);
    }
  }

  const bool run_dir_input = cl.command == "render" || cl.command == "report";
  const bool one_input =
      cl.command == "run" || cl.command == "check" || run_dir_input || cl.command == "train-gp";
  if (one_input && cl.positional.size() != 1) {
    throw UsageError(cl.command + ": expected one " +
                     (run_dir_input ? "run directory" : "world file") + ", got " +
                     std::to_string(cl.positional.size()));
  }
  if (cl.command == "plot" && cl.positional.empty()) {
    throw UsageError("plot: expected at least one run directory");
  }
  if (cl.command == "train-gp" && !cl.out) throw UsageError("train-gp: --out FILE is required");
  if (cl.command == "sweep") {
    const bool on_folder =
        !cl.positional.empty() && (cl.positional[0] == "resume" || cl.positional[0] == "status" ||
                                   cl.positional[0] == "report" || cl.positional[0] == "run-chunk");
    if (on_folder && cl.positional.size() != 2) {
      throw UsageError("sweep " + cl.positional[0] + ": expected one sweep folder, got " +
                       std::to_string(cl.positional.size() - 1));
    }
    if (!on_folder && cl.positional.size() != 1) {
      throw UsageError("sweep: expected one sweep file (or resume|status|report DIR), got " +
                       std::to_string(cl.positional.size()) + " argument(s)");
    }
    if (!on_folder && !cl.out) throw UsageError("sweep: --out DIR is required");
    if (cl.positional[0] == "run-chunk" && (!cl.slurm.chunk || !cl.slurm.chunk_size)) {
      throw UsageError("sweep run-chunk: --chunk K and --chunk-size S are required");
    }
  }
  return cl;
}

}  // namespace auvsim
