#!/usr/bin/env bash
# Recovery figures of the AMCL issue, by hand (not a CI test: ~3 min): for seeds 1..N of
# sample_logs/rp_kidnap.yaml, localize (a) from the true start pose through the kidnapping
# and (b) without an initial pose (global localization), on MAP (default: each run's true
# map), and print how long the error stays above 0.5 m after the teleport / from the start.
# usage: amcl_recovery.sh BUILD_DIR WORK_DIR [SEEDS] [MAP]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$1 work=$2 seeds=${3:-10} map=${4:-}
adit="$build/app/adit"
mkdir -p "$work"
for seed in $(seq 1 "$seeds"); do
  run=$("$adit" simulate "$root/sample_logs/rp_kidnap.yaml" --seed "$seed" --cache "$work" 2>/dev/null | tail -1)
  m=${map:-$run/truth_map.yaml}
  "$adit" localize "$run/log.bag" --map "$m" --initial-pose-from "$run" --truth "$run" --seed "$seed" \
    --out "$work/kidnap-$seed" >/dev/null 2>&1
  "$adit" localize "$run/log.bag" --map "$m" --truth "$run" --seed "$seed" --out "$work/global-$seed" >/dev/null 2>&1
  /usr/bin/python3 - "$run" "$work" "$seed" <<'PY'
import json, sys
run, work, seed = sys.argv[1:]
kid = [e for e in json.load(open(f"{run}/manifest.json"))["events"] if e["type"] == "teleport"][0]
k = json.load(open(f"{work}/kidnap-{seed}/localize.json"))["accuracy"]
g = json.load(open(f"{work}/global-{seed}/localize.json"))["accuracy"]
def longest(acc, after, before):  # [s] of the longest stretch with error > 0.5 m starting in [after, before)
    return max([e["end_s"] - e["start_s"] + 0.04 for e in acc["episodes"] if after <= e["start_s"] < before] or [0.0])
print(f"seed {seed}: kidnapped {kid['distance_m']:.1f} m, error > 0.5 m for {longest(k, 5, 1e9):.2f} s "
      f"(while localized: RMSE {k['tracking_position_rmse_m']:.3f} m); "
      f"global start: error > 0.5 m for {longest(g, 0, 5):.2f} s")
PY
done
