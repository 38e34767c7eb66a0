#pragma once
// Exit codes of `auvsim` (README "Using it").

namespace auvsim {

enum ExitCode : int {
  kExitOk = 0,
  kExitExpectationFailed = 1,
  kExitBadInput = 2,
  kExitInternalFailure = 3,
  kExitInterrupted = 130,
};

}  // namespace auvsim
