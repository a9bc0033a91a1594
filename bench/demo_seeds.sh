#!/usr/bin/env bash
# Runs the demo cell until its bin is empty for seeds 1..N (default 10) and prints one table row
# per seed: parts picked, failed cycles, bin shakes, cell time per pick, compute per cycle.
# Usage: bench/demo_seeds.sh [N] [build-dir]
set -euo pipefail
count="${1:-10}"
build="${2:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build}"
report="$(mktemp)"
trap 'rm -f "$report"' EXIT
echo "| seed | picked | failed cycles | bin shakes | cycles | bin empty | cell s/pick | compute s/cycle |"
echo "|---|---|---|---|---|---|---|---|"
for seed in $(seq 1 "$count"); do
  "$build/bin/pdk" --quiet run "$build/resources/cells/demo.pdk" --cycles 0 --seed "$seed" \
    --report "$report" > /dev/null || true
  /usr/bin/python3 - "$report" "$seed" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
n = len(r["cycles"])
per_pick = r["total_cycle_seconds"] / r["picks"] if r["picks"] else float("nan")
print(f"| {sys.argv[2]} | {r['picks']} | {r['failed_cycles']} | {r.get('bin_agitations', 0)} | {n} | {'yes' if r['bin_empty'] else 'no'} "
      f"| {per_pick:.2f} | {r['total_compute_seconds'] / n:.3f} |")
PY
done
