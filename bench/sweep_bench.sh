#!/usr/bin/env bash
# `pdk sweep` example for bench/README.md: renders a small synthetic BOP dataset of the demo cell
# with `pdk dataset` (fixed seed) and sweeps one localizer parameter over it, writing
# bench/sweep_<plugin>_<param>.csv and .png.
#
#   bench/sweep_bench.sh BUILD_DIR PLUGIN PARAM FROM TO STEP [FRAMES] [PARTS_MIN] [PARTS_MAX]
#   bench/sweep_bench.sh build PPFLocalization sampling_factor 10 100 10
#   bench/sweep_bench.sh build LCCPLocalization seed_resolution 10 30 5
#
# SWEEP_DATASET=DIR uses an existing dataset (e.g. the localization benchmark's) instead of
# rendering one; SWEEP_FRAMES=N evaluates only its first N images.
set -euo pipefail
build=${1:?build dir}; plugin=${2:?plugin}; param=${3:?param}
from=${4:?from}; to=${5:?to}; step=${6:?step}
frames=${7:-4}; parts_min=${8:-10}; parts_max=${9:-20}
here=$(cd "$(dirname "$0")" && pwd)
data=${SWEEP_DATASET:-/tmp/pdk_sweep_dataset_f${frames}_${parts_min}_${parts_max}}
pdk=("$build/bin/pdk" --plugin-dir "$build/plugins")
if [ ! -f "$data/pdk_dataset.json" ]; then
  rm -rf "$data"
  "${pdk[@]}" dataset "$build/resources/cells/demo.pdk" -o "$data" --frames "$frames" --seed 1 \
    --parts-min "$parts_min" --parts-max "$parts_max" --resolution-scale 0.5
fi
out="$here/sweep_${plugin}_${param}"
"${pdk[@]}" sweep --dataset "$data" --archive "$build/resources/cells/demo.pdk" \
  --plugin "$plugin" --param "$param" --from "$from" --to "$to" --step "$step" \
  ${SWEEP_FRAMES:+--frames "$SWEEP_FRAMES"} \
  --csv "$out.csv" --plot "$out.png"
