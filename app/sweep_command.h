#pragma once
// `auvsim sweep FILE --out DIR`, `sweep resume|status|report DIR` (docs/sweeps.md).

#include <atomic>

#include "app/command_line.h"

namespace auvsim {

int SweepCommand(const CommandLine& cl, const std::atomic<bool>& stop_requested);

}  // namespace auvsim
