#!/usr/bin/env bash
# Runs every shipped world headless (the same selection as the world tests) into OUT/<world id>/
# with BIN (default build/auvsim), two at a time; prints "<id> <exit code>" per world. With
# scripts/compare_runs.py this pins behaviour across a refactor:
#   git stash; scripts/build.sh; scripts/run_all_worlds.sh /tmp/before
#   git stash pop; scripts/build.sh; scripts/run_all_worlds.sh /tmp/after
#   scripts/compare_runs.py /tmp/before /tmp/after
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: run_all_worlds.sh OUT [BIN]}
bin=$(realpath "${2:-$root/build/auvsim}")
mkdir -p "$out"
cd "$root"
find worlds -name '*.yaml' | grep -v -E '(^|/)(base|include)/|\.base\.yaml$' | sort |
  xargs -P"${JOBS:-2}" -I{} sh -c 'id=$(echo "$1" | sed "s#^worlds/##; s#\.yaml\$##"); \
    "$2" run "$1" --out "$3/$id" --no-render --quiet > /dev/null 2>&1; echo "$id $?"' _ {} "$bin" "$out"
