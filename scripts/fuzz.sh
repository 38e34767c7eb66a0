#!/usr/bin/env bash
# Fuzzes the world loader with libFuzzer (clang, ASan + UBSan) for the given number of seconds
# (default 60), seeded with every world under worlds/ and the kept crashers in tests/fuzz/corpus/.
# Crashes, hangs (> 10 s per input), leaks and sanitizer reports fail the script; a new crasher
# is left as crash-* in build-fuzz/ to be added to tests/fuzz/corpus/ once fixed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
build_dir=$root/build-fuzz
(cd "$root" && cmake --preset fuzz > /dev/null && cmake --build --preset fuzz -j"$(nproc)")

corpus=$build_dir/corpus
mkdir -p "$corpus"
find "$root/worlds" -name '*.yaml' -exec cp {} "$corpus/" \;
[ -d "$root/tests/fuzz/corpus" ] && cp "$root/tests/fuzz/corpus/"* "$corpus/" 2>/dev/null || true
cd "$build_dir"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ./tests/fuzz/world_loader_fuzz -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 "$corpus"
