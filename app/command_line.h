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

struct CommandLine {
  std::string command;                  // run, check, render, plot, train-gp, help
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
};

CommandLine ParseCommandLine(const std::vector<std::string>& args);
std::string UsageText();

}  // namespace auvsim
