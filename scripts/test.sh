#!/usr/bin/env bash
# Installs the dependencies, builds everything and runs every test. This is what CI runs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PDK_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$@"
cd "$build"
# GUI and rendering tests need an X server with OpenGL: run the suite under xvfb.
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure --parallel "$(nproc)" --timeout 900
