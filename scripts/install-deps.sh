#!/usr/bin/env bash
# Installs every Debian package Prehend needs to build, test and run its demo.
# Safe to run twice: packages already present are skipped by apt, and apt-get
# update is only run when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libtinyxml2-dev libbullet-dev libassimp-dev libqhull-dev
  libosmesa6-dev libpng-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev libxml2-utils
  nlohmann-json3-dev libcli11-dev
  liborocos-kdl-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get -o DPkg::Lock::Timeout=900 update -q
$SUDO apt-get install -y -q -o DPkg::Lock::Timeout=900 --no-install-recommends "${missing[@]}"
