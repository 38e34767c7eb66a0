#pragma once
// The `auvsim` subcommands. Each returns the process exit code; bad input surfaces as
// SpecError / UsageError (exit 2) from the caller's handler.

#include <atomic>

#include "app/command_line.h"

namespace auvsim {

int RunCommand(const CommandLine& cl, const std::atomic<bool>& stop_requested);
int CheckCommand(const CommandLine& cl);
int RenderCommand(const CommandLine& cl);
int ReportCommand(const CommandLine& cl);
int PlotCommand(const CommandLine& cl);

}  // namespace auvsim
