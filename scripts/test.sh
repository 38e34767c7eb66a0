#!/usr/bin/env bash
# Installs dependencies, builds, and runs the whole test suite: the clang-format check, unit
# tests and every shipped world (release preset), then the unit tests again under ASan + UBSan
# (asan preset), then a bounded fuzz run of the world loader. Any failure fails the script.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
"$root/scripts/install-deps.sh"
cd "$root"

echo "== clang-format check"
scripts/format_check.sh

echo "== release build and tests"
scripts/build.sh
ctest --preset release -j"$jobs" --output-on-failure

echo "== ASan + UBSan build and unit tests"
# The asan preset builds at -O1 with line tables only (-g1): sanitizer reports still name
# file:line, and instrumented -O2 took 2.3x the compile time (185 vs 79 s of CPU for
# control/mpc/mpc_controller.cc), the largest share of CI's wall time.
cmake --preset asan
cmake --build --preset asan -j"$jobs"
ctest --preset asan -j"$jobs" --output-on-failure

if [ -x "$root/scripts/fuzz.sh" ]; then
  echo "== fuzzing the world loader"
  "$root/scripts/fuzz.sh" "${AUVSIM_FUZZ_SECONDS:-60}"
fi
