#!/usr/bin/env bash
# Installs auvsim's build and run dependencies from Debian packages (idempotent, non-interactive).
set -euo pipefail

packages=(
  build-essential cmake pkg-config ninja-build clang libclang-rt-14-dev clang-format git python3
  libbullet-dev libeigen3-dev coinor-libipopt-dev libfcl-dev libccd-dev
  libosmesa6-dev libassimp-dev libstb-dev zlib1g-dev libyaml-cpp-dev
  libplplot-dev plplot-driver-cairo ffmpeg
  nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml
  slurm-wlm munge chromium libompl-dev libegl-dev libgbm-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
