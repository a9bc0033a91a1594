#!/usr/bin/env bash
# Installs every Debian 12 package PickingDK needs to build, test and run.
# Usage: sudo scripts/install-deps.sh   (or as root)
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # engine
  libeigen3-dev nlohmann-json3-dev libcli11-dev libzip-dev zipcmp zipmerge ziptool libssl-dev
  # virtual cell, localization, planning
  libassimp-dev libbullet-dev libembree-dev libfcl-dev liboctomap-dev liburdfdom-dev
  liborocos-kdl-dev libompl-dev libopencv-dev libopencv-contrib-dev libpcl-dev libpng-dev
  # GUIs
  qt6-base-dev qt6-base-dev-tools qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libqt6opengl6-dev libgl1-mesa-dev libvtk9-dev
  # tests, benchmarks, headless rendering
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth libgl1-mesa-dri
  # real devices: Modbus TCP tools and PLCs (libmodbus; the tests' PLC emulator runs on pymodbus),
  # GenICam cameras (Aravis; its fake GigE Vision camera serves the tests)
  libmodbus-dev python3-pymodbus libaravis-dev aravis-tools
  # the Python level: the pickingdk module and its tests
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
# MPI's C wrapper is needed by VTK's CMake config (see docs/architecture.md).
packages+=(libopenmpi-dev)

if ! dpkg-query -W -f='${Status}\n' "${packages[@]}" 2>/dev/null | grep -qv "install ok installed" \
   && [ "$(dpkg-query -W -f='${Status}\n' "${packages[@]}" 2>/dev/null | wc -l)" -eq "${#packages[@]}" ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${packages[@]}"
