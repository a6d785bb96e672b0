#!/usr/bin/env bash
# Installs every Debian package Prehend needs to build, test and run its demo,
# and the npm tools its tests use (the Khronos glTF validator, into
# tools/gltf-validator/node_modules from its lock file). Safe to run twice:
# packages already present are skipped, and apt-get update is only run when
# something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libtinyxml2-dev libbullet-dev libassimp-dev libqhull-dev
  libosmesa6-dev libpng-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev libxml2-utils
  nlohmann-json3-dev libcli11-dev
  liborocos-kdl-dev libompl-dev libglpk-dev
  ffmpeg nodejs npm
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# node and npm may come from elsewhere than Debian (nodesource, nvm): fine.
command -v node >/dev/null 2>&1 && missing=("${missing[@]/nodejs}")
command -v npm >/dev/null 2>&1 && missing=("${missing[@]/npm}")
read -r -a missing <<< "${missing[*]}"

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get -o DPkg::Lock::Timeout=900 update -q
  $SUDO apt-get install -y -q -o DPkg::Lock::Timeout=900 --no-install-recommends "${missing[@]}"
fi

validator=tools/gltf-validator
if [ ! -f "$validator/node_modules/gltf-validator/package.json" ]; then
  echo "install-deps: installing the glTF validator (npm)"
  (cd "$validator" && npm ci --no-audit --no-fund --loglevel=error)
fi
