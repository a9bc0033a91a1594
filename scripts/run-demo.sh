#!/usr/bin/env bash
# Installs the dependencies, builds PickingDK and runs the bundled demo cell until its bin is
# empty. Headless (`pdk run`) with --headless; otherwise the monitor when it is built.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PDK_BUILD_DIR:-$root/build}"
headless=0
for arg in "$@"; do
  case "$arg" in
    --headless) headless=1 ;;
    *) echo "usage: $0 [--headless]" >&2; exit 2 ;;
  esac
done
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
archive="$build/resources/cells/demo.pdk"
if [ "$headless" -eq 0 ] && [ -x "$build/bin/pdk-monitor" ]; then
  # The monitor runs the demo until the bin is empty; without a display it renders into Xvfb
  # (software OpenGL) and quits when the run ends.
  if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
    exec xvfb-run -a -s "-screen 0 1920x1080x24" "$build/bin/pdk-monitor" "$archive" --exit-when-done
  fi
  exec "$build/bin/pdk-monitor" "$archive"
fi
exec "$build/bin/pdk" run "$archive" --cycles 0 --report "$build/demo-report.json"
