#!/usr/bin/env bash
# Runs a cell archive until its bin is empty for a range of seeds and prints one table row per
# seed: parts picked, what the simulation's truth says (parts left, wrong picks), failed cycles,
# bin shakes, cycles with parts not recognised, cell time per pick, compute per cycle.
# Usage: bench/demo_seeds.sh [SEEDS] [ARCHIVE] [BUILD_DIR]
#   SEEDS: N (1..N, default 10) or FIRST-LAST; ARCHIVE: default BUILD_DIR/resources/cells/demo.pdk
set -euo pipefail
seeds="${1:-10}"
build="${3:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build}"
archive="${2:-$build/resources/cells/demo.pdk}"
if [[ "$seeds" == *-* ]]; then first="${seeds%-*}"; last="${seeds#*-}"; else first=1; last="$seeds"; fi
report="$(mktemp)"
trap 'rm -f "$report"' EXIT
echo "| seed | picked | parts left | wrong picks | failed cycles | bin shakes | not recognised | cycles | bin empty | cell s/pick | compute s/cycle |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for seed in $(seq "$first" "$last"); do
  rm -f "$report"
  "$build/bin/pdk" --quiet run "$archive" --cycles 0 --seed "$seed" --report "$report" > /dev/null || true
  if [ ! -s "$report" ]; then echo "| $seed | run failed, no report |"; continue; fi
  /usr/bin/python3 - "$report" "$seed" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
n = len(r["cycles"])
per_pick = r["total_cycle_seconds"] / r["picks"] if r["picks"] else float("nan")
left = r.get("parts_left")
print(f"| {sys.argv[2]} | {r['picks']} | {'?' if left is None else left} | {r.get('wrong_picks', 0)} "
      f"| {r['failed_cycles']} | {r.get('bin_agitations', 0)} | {r.get('unrecognised_cycles', 0)} | {n} "
      f"| {'yes' if r['bin_empty'] else 'no'} | {per_pick:.2f} | {r['total_compute_seconds'] / n:.3f} |")
PY
done
