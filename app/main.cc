// auvsim: headless AUV simulation from world files. See `auvsim help`.

#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/sweep_command.h"
#include "app/train_gp_command.h"
#include "engine/spec/load_world.h"

namespace {

std::atomic<bool> g_stop_requested{false};

// First SIGINT/SIGTERM asks the run to stop cleanly; a second one kills the process.
extern "C" void OnStopSignal(int signal) {
  if (g_stop_requested.exchange(true)) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace auvsim;
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  std::signal(SIGPIPE, SIG_IGN);  // ffmpeg dying must surface as a write error, not kill us
  try {
    const CommandLine cl = ParseCommandLine(std::vector<std::string>(argv + 1, argv + argc));
    if (cl.command == "help") {
      std::fputs(UsageText().c_str(), stdout);
      return kExitOk;
    }
    if (cl.command == "run") return RunCommand(cl, g_stop_requested);
    if (cl.command == "check") return CheckCommand(cl);
    if (cl.command == "render") return RenderCommand(cl);
    if (cl.command == "report") return ReportCommand(cl);
    if (cl.command == "plot") return PlotCommand(cl);
    if (cl.command == "train-gp") return TrainGpCommand(cl);
    if (cl.command == "sweep") return SweepCommand(cl, g_stop_requested);
    std::fprintf(stderr, "error: '%s' is not available in this build\n", cl.command.c_str());
    return kExitInternalFailure;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "error: %s\n\n%s", e.what(), UsageText().c_str());
    return kExitBadInput;
  } catch (const SpecError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return kExitInternalFailure;
  }
}
