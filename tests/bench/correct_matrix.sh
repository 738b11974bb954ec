#!/usr/bin/env bash
# Prior-map correction on flights our sample logs do not cover (issue 21, item 2), by hand
# (~1 min a row): seeds x roadway section (rectangular with roof-bolt rows, arched with U-steel
# sets every metre) x LiDAR mount (straight, yawed 90 deg) x take-off (M0, M200); 200 m flights
# of flight_scenario.sh (consumer IMU, 16 rings, 2 deg wobble, standing 2 s); the prior map
# samples the surfaces every 0.10 m (100 points/m^2) with 1 cm noise. `adit correct` from the
# take-off marker, then the live pose (what the vehicle flies on) against the truth, nothing
# fitted: RMSE and largest error, and the accepted corrections that move the pose sideways by
# more than 5 cm, with how many of them reverse the previous such jump (a jittering pose).
# usage: correct_matrix.sh BUILD_DIR WORK_DIR [SEEDS] [DISTANCE_M]
set -euo pipefail
build=$(cd "$1" && pwd) work=$2 seeds=${3:-2} distance=${4:-200}
adit="$build/app/adit"
source "$(dirname "${BASH_SOURCE[0]}")/flight_scenario.sh"
mkdir -p "$work"
work=$(cd "$work" && pwd)

echo "| seed | section | mount yaw | take-off | live RMSE [m] | live max [m] | accepted | sideways jumps > 5 cm | reversing |"
echo "|---|---|---|---|---|---|---|---|---|"
for seed in $(seq 1 "$seeds"); do
  for section in rectangular arched; do
    for yaw in 0 90; do
      for at in 0 200; do
        name="corr_${seed}_${section}_${yaw}_${at}"
        flight_scenario "$work/$name.yaml" "$name" "$seed" "$at" "$distance" 2 "$yaw" "    section: $section" \
          "$(printf '  survey_density: 100\n  survey_noise: 0.01')"
        rm -rf "${work:?}/$name" "$work/$name"-*
        "$adit" simulate "$work/$name.yaml" --out "$work/$name" >"$work/$name.sim.log" 2>&1
        "$adit" correct "$work/$name/log.bag" --map "$work/$name/world_survey.pcd" --initial-marker "M$at" \
          --markers "$work/$name/manifest.json" --out "$work/$name-correct" >"$work/$name.correct.log" 2>&1 || true
        "$adit" eval --ref "$work/$name/truth_base_link.tum" --est "$work/$name-correct/live.tum" --align none \
          --per-pose --out "$work/$name-eval" >"$work/$name.eval.log" 2>&1 || true
        python3 - "$work/$name" "$seed" "$section" "$yaw" "$at" <<'PY'
import json, math, sys
run, seed, section, yaw, at = sys.argv[1:]
try:
    ev = json.load(open(f"{run}-eval/eval.json"))
    corr = json.load(open(f"{run}-correct/corrections.json"))
except (OSError, ValueError):
    print(f"| {seed} | {section} | {yaw} | M{at} | failed | | | | |")
    sys.exit()
errors = ev["per_pose"]["ape_translation_m"]
rmse = math.sqrt(sum(e * e for e in errors) / len(errors))
# Sideways: across the roadway, i.e. the horizontal normal of the flight direction at the
# correction, taken from the truth poses around it.
truth = []
with open(f"{run}/truth_base_link.tum") as f:
    for line in f:
        if line.strip() and line[0] != "#":
            v = [float(x) for x in line.split()[:4]]
            truth.append(v)
def heading(t):
    i = min(range(len(truth)), key=lambda k: abs(truth[k][0] - t))
    a, b = truth[max(i - 25, 0)], truth[min(i + 25, len(truth) - 1)]
    return math.atan2(b[2] - a[2], b[1] - a[1])
accepted = [e for e in corr["events"] if e["accepted"]]
jumps, reversing, last = 0, 0, 0.0
for e in accepted:
    d = e["delta"]["xyz"]
    h = heading(e["time"])
    side = -math.sin(h) * d[0] + math.cos(h) * d[1]
    if abs(side) > 0.05:
        jumps += 1
        if last * side < 0:
            reversing += 1
        last = side
print(f"| {seed} | {section} | {yaw} | M{at} | {rmse:.3f} | {max(errors):.3f} | {len(accepted)} | {jumps} | {reversing} |")
PY
        rm -f "$work/$name"/*.bag "$work/$name"/*.pcd  # keep the truth and the manifest
      done
    done
  done
done
