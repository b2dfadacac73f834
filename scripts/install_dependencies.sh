#!/usr/bin/env bash
# Installs the Debian 12 packages torshear needs, only if some are missing.
# Usage: bash scripts/install_dependencies.sh [--bench | --paraview]
#   --bench     also installs LIGGGHTS for the side-by-side benchmark.
#   --paraview  also installs ParaView and a virtual display for the
#               headless screenshots (scripts/paraview_screenshot.py).
set -euo pipefail

packages=(cmake make g++ pkg-config clang-format libdeal.ii-dev libeigen3-dev petsc-dev
          libhdf5-openmpi-dev libopenmpi-dev openmpi-bin libgtest-dev libcli11-dev
          python3 python3-numpy python3-matplotlib)
if [ "${1:-}" = "--paraview" ]; then
  packages+=(paraview python3-paraview xvfb xauth)
fi
if [ "${1:-}" = "--bench" ]; then
  packages+=(liggghts time)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "Installing missing Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" != "0" ]; then
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
