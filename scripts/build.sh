#!/usr/bin/env bash
# Configures and builds PickingDK into ./build (or $PDK_BUILD_DIR). Extra arguments go to CMake.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PDK_BUILD_DIR:-$root/build}"
# Paths relative to the checkout let ccache reuse objects across clones in other folders; with -g
# ccache also hashes the build folder unless told not to (the objects' debug info then names the
# folder of the clone that compiled them first).
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
cmake --build "$build" --parallel "$(nproc)"
