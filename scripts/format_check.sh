#!/usr/bin/env bash
# Fails when a tracked C++ source is not clang-formatted (.clang-format); with --fix, formats them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
mapfile -t sources < <(git ls-files '*.cc' '*.h')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${sources[@]}"
  exit 0
fi
clang-format --dry-run --Werror "${sources[@]}"
echo "format: ${#sources[@]} sources clang-formatted"
