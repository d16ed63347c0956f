#!/usr/bin/env bash
# Installs graspsim's build and test dependencies on Debian 12 (idempotent; run as root or with sudo).
#   install-deps.sh           build and test (the README's commands)
#   install-deps.sh --fuzz    also clang and libFuzzer's runtime, for tools/scripts/fuzz.sh
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libassimp-dev libembree-dev libtbb-dev libqhull-dev libglpk-dev
  liburdfdom-dev libtinyxml-dev
  libbullet-dev libbullet-extras-dev libmeshoptimizer-dev
  libosmesa6-dev libpng-dev libwebp-dev libtinygltf-dev
  libjs-chart.js libjs-three chromium
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libhdf5-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-scipy
)
[ "${1:-}" = --fuzz ] && packages+=(clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
