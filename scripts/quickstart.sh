#!/usr/bin/env bash
# Fresh machine to first result: installs dependencies, builds, and runs the default world,
# writing its trajectory, metrics, frames, video and plots to runs/<world name>/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
cd "$root"
exec "$root/build/auvsim" run "${1:-worlds/default.yaml}"
