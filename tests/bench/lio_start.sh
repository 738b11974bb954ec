#!/usr/bin/env bash
# LIO on flights our sample logs do not cover (issue 21), by hand (~10 min): seeds x take-off
# (standing 2 s on the floor, or already climbing when the log starts) x LiDAR mount (straight,
# yawed 90 deg) x place (M0, and M200 with cross-cuts only at 50 and 400 m); the flights of
# flight_scenario.sh (consumer IMU, 16 rings, 2 deg wobble). `adit slam --no-loops`, then
# against the truth from the first pose (nothing fitted): the end error as a share of the
# distance flown, the largest error, and the APE after SE(3) alignment. Prints one table.
# usage: lio_start.sh BUILD_DIR WORK_DIR [SEEDS] [DISTANCE_M] [STARTS] [-- SLAM_ARGS...]
#   STARTS: "standing climbing" (default), or one of them; SLAM_ARGS go to every `adit slam`,
#   e.g. -- --set odometry.moving_start_gyro_bias_sigma=0.003 to try a prior on the matrix.
set -euo pipefail
build=$(cd "$1" && pwd) work=$2 seeds=${3:-3} distance=${4:-200} starts=${5:-standing climbing}
slam_args=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do shift; done
if [ $# -gt 0 ]; then
  shift
  slam_args=("$@")
fi
adit="$build/app/adit"
source "$(dirname "${BASH_SOURCE[0]}")/flight_scenario.sh"
mkdir -p "$work"
work=$(cd "$work" && pwd)

echo "| seed | start | mount yaw | take-off | end error [m] | of distance | largest [m] | APE SE(3) [m] |"
echo "|---|---|---|---|---|---|---|---|"
for seed in $(seq 1 "$seeds"); do
  for start in $starts; do
    for yaw in 0 90; do
      for at in 0 200; do
        name="lio_${seed}_${start}_${yaw}_${at}"
        static=2
        [ "$start" = climbing ] && static=0
        world=""
        [ "$at" = 200 ] && world="    crosscuts: [50, 400]"
        flight_scenario "$work/$name.yaml" "$name" "$seed" "$at" "$distance" "$static" "$yaw" "$world"
        rm -rf "${work:?}/$name" "$work/$name"-*
        "$adit" simulate "$work/$name.yaml" --out "$work/$name" >"$work/$name.sim.log" 2>&1
        "$adit" slam "$work/$name/log.bag" --no-loops --out "$work/$name-slam" "${slam_args[@]}" >"$work/$name.slam.log" 2>&1 || true
        "$adit" eval --ref "$work/$name/truth_base_link.tum" --est "$work/$name-slam/odometry.tum" \
          --out "$work/$name-eval" >"$work/$name.eval.log" 2>&1 || true
        "$adit" eval --ref "$work/$name/truth_base_link.tum" --est "$work/$name-slam/odometry.tum" --align origin \
          --per-pose --out "$work/$name-origin" >"$work/$name.origin.log" 2>&1 || true
        python3 - "$work/$name" "$seed" "$start" "$yaw" "$at" <<'PY'
import json, sys
run, seed, start, yaw, at = sys.argv[1:]
try:
    se3 = json.load(open(f"{run}-eval/eval.json"))
    origin = json.load(open(f"{run}-origin/eval.json"))
except (OSError, ValueError):
    print(f"| {seed} | {start} | {yaw} | M{at} | failed | | | |")
    sys.exit()
errors = origin["per_pose"]["ape_translation_m"]  # placed on the truth at the first pose
length = origin["association"]["reference_length_m"]
print(f"| {seed} | {start} | {yaw} | M{at} | {errors[-1]:.3f} | {100 * errors[-1] / length:.3f} % | {max(errors):.3f} "
      f"| {se3['ape']['translation_part']['rmse']:.3f} |")
PY
        rm -rf "${work:?}/$name" "$work/$name-slam/map.pcd"
      done
    done
  done
done
