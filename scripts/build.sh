#!/usr/bin/env bash
# Configures and builds auvsim into build/ (the release preset of CMakePresets.json). Extra
# arguments go to cmake's configure.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cmake --preset release "$@"
cmake --build --preset release -j"$(nproc)"
