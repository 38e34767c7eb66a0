#include "app/command_line.h"

#include <charconv>
#include <cmath>

namespace auvsim {
namespace {

const std::vector<std::string> kCommands = {"run",  "check",    "render", "report",
                                            "plot", "train-gp", "help"};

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
  return cl;
}

}  // namespace auvsim
