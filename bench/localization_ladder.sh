#!/usr/bin/env bash
# The localization density ladder (bench/README.md): synthetic datasets of the demo cell in four
# pile-density bands (1-5, 6-15, 16-30, 31-61 hat parts per frame, 24 frames each, sensor noise)
# for two fixed seed sets, "dev" (the one choices were made on) and "holdout" (no choice made on
# it), each localizer evaluated with `pdk eval` per band, pinned to 2 cores, and one table per
# seed set: TP, FP, recall, precision, median and mean s/frame per band.
#
#   bench/localization_ladder.sh [-b BUILD_DIR] [-o OUT_DIR] [-s dev|holdout|all] [-f FRAMES]
#                                [-p PARAMS_JSON] [PLUGIN...]
#
# Defaults: build-loc if it exists (else build), OUT_DIR=BUILD_DIR/bench/ladder, -s all, every
# frame (-f N evaluates the first N frames of each band: LCCPLocalization takes ~15 s/frame),
# plugin PPFLocalization. Datasets are rendered once into OUT_DIR/datasets and reused; per band
# OUT_DIR/<set>/<plugin>_<band>.csv and .json, and the tables in OUT_DIR/<set>/<plugin>.md.
set -euo pipefail
BUILD=build-loc
[ -d "$BUILD" ] || BUILD=build
OUT=""
SETS=all
FRAMES=0
PARAMS=""
while getopts "b:o:s:f:p:" opt; do
  case $opt in
    b) BUILD=$OPTARG ;;
    o) OUT=$OPTARG ;;
    s) SETS=$OPTARG ;;
    f) FRAMES=$OPTARG ;;
    p) PARAMS=$OPTARG ;;
    *) sed -n 2,15p "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
OUT=${OUT:-$BUILD/bench/ladder}
PLUGINS=("$@")
[ ${#PLUGINS[@]} -eq 0 ] && PLUGINS=(PPFLocalization)
PDK=$BUILD/bin/pdk
ARCHIVE=$BUILD/resources/cells/demo.pdk
PIN=()
command -v taskset >/dev/null && PIN=(taskset -c 0,1)

BANDS=("1 5" "6 15" "16 30" "31 61")
# One seed per band and set; fixed so that every run sees the same piles.
declare -A SEEDS=([dev]="1101 1102 1103 1104" [holdout]="2201 2202 2203 2204")
case $SETS in
  all) SETS_RUN=(dev holdout) ;;
  dev | holdout) SETS_RUN=("$SETS") ;;
  *) echo "unknown seed set '$SETS' (dev, holdout, all)" >&2; exit 2 ;;
esac

LOADED=$("$PDK" plugins --json)
for set in "${SETS_RUN[@]}"; do
  read -r -a seeds <<<"${SEEDS[$set]}"
  mkdir -p "$OUT/datasets" "$OUT/$set"
  for i in "${!BANDS[@]}"; do
    read -r lo hi <<<"${BANDS[$i]}"
    data=$OUT/datasets/${set}_${lo}-${hi}
    if [ ! -f "$data/pdk_dataset.json" ]; then
      echo "== rendering $set band $lo-$hi (seed ${seeds[$i]})"
      "${PIN[@]}" "$PDK" dataset "$ARCHIVE" -o "$data" --frames 24 --seed "${seeds[$i]}" \
        --parts-min "$lo" --parts-max "$hi" >/dev/null
    fi
  done
  for plugin in "${PLUGINS[@]}"; do
    if ! grep -q "\"$plugin\"" <<<"$LOADED"; then
      echo "== $plugin: not loaded, skipped"
      continue
    fi
    jsons=()
    for i in "${!BANDS[@]}"; do
      read -r lo hi <<<"${BANDS[$i]}"
      data=$OUT/datasets/${set}_${lo}-${hi}
      base=$OUT/$set/${plugin}_${lo}-${hi}
      extra=()
      [ "$FRAMES" -gt 0 ] && extra+=(--frames "$FRAMES")
      [ -n "$PARAMS" ] && extra+=(--params "$PARAMS")
      echo "== $plugin, $set, band $lo-$hi"
      "${PIN[@]}" "$PDK" -q eval --dataset "$data" --archive "$ARCHIVE" --plugin "$plugin" \
        --csv "$base.csv" --json "$base.json" "${extra[@]}" >/dev/null
      jsons+=("$lo-$hi=$base.json")
    done
    /usr/bin/python3 - "$plugin" "$set" "${jsons[@]}" <<'EOF' | tee "$OUT/$set/$plugin.md"
import json, sys
plugin, seedset, bands = sys.argv[1], sys.argv[2], sys.argv[3:]
print(f"{plugin}, seed set {seedset}\n")
print("| parts | frames | detectable | TP | FP | recall | precision | median s/frame | mean s/frame |")
print("|---|---|---|---|---|---|---|---|---|")
for band in bands:
    name, path = band.split("=", 1)
    t = json.load(open(path))["totals"]
    print(f"| {name} | {t['frames']} | {t['detectable']} | {t['tp']} | {t['fp']} | "
          f"{100 * t['recall']:.1f} % | {100 * t['precision']:.1f} % | "
          f"{t['median_seconds']:.3f} | {t['mean_seconds']:.3f} |")
EOF
  done
done
