#!/usr/bin/env bash
# The localization benchmark (bench/README.md): renders the 24-frame synthetic dataset of the demo
# cell once (27 to 61 hat parts per frame, sensor noise, fixed seed), then evaluates every
# localization plugin that is loaded with `pdk eval` on it, writing CSV and JSON per plugin.
#
#   bench/localization_bench.sh [BUILD_DIR] [OUT_DIR] [PLUGIN...]
#
# Defaults: BUILD_DIR=build, OUT_DIR=BUILD_DIR/bench/localization, plugins: PPFLocalization,
# OpenCVPPF3DDetector, LCCPLocalization, EdgeMatchingLocalization (those that are loaded).
# Runs pinned to 2 cores (taskset -c 0,1) where taskset exists.
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-$BUILD/bench/localization}
shift $(( $# > 2 ? 2 : $# ))
PLUGINS=("$@")
[ ${#PLUGINS[@]} -eq 0 ] && PLUGINS=(PPFLocalization OpenCVPPF3DDetector LCCPLocalization EdgeMatchingLocalization)
PDK=$BUILD/bin/pdk
ARCHIVE=$BUILD/resources/cells/demo.pdk
DATA=$OUT/dataset
PIN=()
command -v taskset >/dev/null && PIN=(taskset -c 0,1)
mkdir -p "$OUT"

if [ ! -f "$DATA/pdk_dataset.json" ]; then
  "$PDK" dataset "$ARCHIVE" -o "$DATA" --frames 24 --seed 4242 --parts-min 27 --parts-max 61
fi

LOADED=$("$PDK" plugins --json)
for plugin in "${PLUGINS[@]}"; do
  if ! grep -q "\"$plugin\"" <<<"$LOADED"; then
    echo "== $plugin: not loaded, skipped"
    continue
  fi
  echo "== $plugin"
  "${PIN[@]}" "$PDK" eval --dataset "$DATA" --archive "$ARCHIVE" --plugin "$plugin" \
    --csv "$OUT/$plugin.csv" --json "$OUT/$plugin.json" | tail -n 3
done
