#!/usr/bin/env bash
# The flight of Slam.AFlightAlreadyClimbingWhenTheLogStartsIsFollowedWithoutDiverging (a drone
# already climbing when the log starts, in a roadway plain for 50 m either side of M200, 40 m),
# run with `adit slam --no-loops` and any SLAM_ARGS, to see what a start-up prior does where
# the LiDAR barely sees along the roadway. Prints the largest and the last position error and
# the median rotation error against the truth from the first pose (nothing fitted), as the
# tests measure them.
# usage: lio_takeoff.sh BUILD_DIR WORK_DIR [SLAM_ARGS...]
set -euo pipefail
build=$(cd "$1" && pwd) work=$2
shift 2
adit="$build/app/adit"
mkdir -p "$work"
work=$(cd "$work" && pwd)
cat >"$work/lio_climbing.yaml" <<'YAML'
name: lio_climbing
seed: 43
world:
  type: coal_roadway
  coal_roadway:
    length: 260
    crosscuts: [150]
vehicle:
  type: drone
  flight:
    takeoff_at: 200
    distance: 40
    static_start: 0
YAML
rm -rf "$work/sim" "$work/slam" "$work/origin"
"$adit" simulate "$work/lio_climbing.yaml" --out "$work/sim" >"$work/sim.log" 2>&1
"$adit" slam "$work/sim/log.bag" --no-loops --out "$work/slam" "$@" >"$work/slam.log" 2>&1
"$adit" eval --ref "$work/sim/truth_base_link.tum" --est "$work/slam/odometry.tum" --align origin --per-pose \
  --out "$work/origin" >"$work/origin.log" 2>&1
python3 - "$work/origin/eval.json" <<'PY'
import json, sys
per_pose = json.load(open(sys.argv[1]))["per_pose"]
errors, rotations = per_pose["ape_translation_m"], sorted(per_pose["ape_rotation_deg"])
print(f"climbing take-off, plain roadway, 40 m: largest error {max(errors):.3f} m, last {errors[-1]:.3f} m, "
      f"median rotation {rotations[len(rotations) // 2]:.3f} deg")
PY
