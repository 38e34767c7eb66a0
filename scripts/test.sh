#!/usr/bin/env bash
# Installs dependencies, builds, and runs the whole test suite: unit tests and every shipped
# world (release build), then the unit tests again under ASan + UBSan, then a bounded fuzz run
# of the world loader. Any failure fails the script.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
"$root/scripts/install-deps.sh"

echo "== release build and tests"
"$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j"$jobs" --timeout 900

echo "== ASan + UBSan build and unit tests"
cmake -S "$root" -B "$root/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DAUVSIM_SANITIZE=ON -DAUVSIM_BUILD_BENCH=OFF
cmake --build "$root/build-asan" -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$root/tests/lsan.supp" \
  ctest --test-dir "$root/build-asan" --output-on-failure -j"$jobs" -LE worlds --timeout 900

if [ -x "$root/scripts/fuzz.sh" ]; then
  echo "== fuzzing the world loader"
  "$root/scripts/fuzz.sh" "${AUVSIM_FUZZ_SECONDS:-60}"
fi
