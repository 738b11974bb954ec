#!/usr/bin/env bash
# The main job on the sample logs, given a built tree: usage main-job.sh BUILD_DIR OUT_DIR.
# Shared by README command 1 (packaging/demo.sh) and the end-to-end test that checks it.
# Today: simulate the sample log (cached in the build tree by scenario content), describe
# it with `adit info`, take every file format through a round trip (bag odometry -> TUM ->
# KITTI -> TUM, bag scan -> PCD -> PLY -> PCD, true map -> scale -> trinary), run
# LiDAR-inertial SLAM on it and evaluate the trajectory against the ground truth, build the
# 2D grid map from the flattened trajectory and check it against the true map, then replay
# AMCL localization on that map with the 2D LiDARs and wheel odometry only; then a drone's
# flight in the coal roadway corrected against the roadway's survey map (prior-map
# correction); finally the map update after a blast: the before/after-blast pair (heading N3
# advanced 8 m) gridded from the simulator's true trajectories and the update merged into the
# map from a guess 0.7 m / 3 degrees off (adit merge); and that map update once more inside a
# commissioning project (zone.adit: runs, map versions, the merged map's provenance back to
# both logs' SHA-256), its review and sign-off, the vehicle layers, a signed bundle of it
# (exported and verified) and AMCL replayed on that bundle.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$1
out=$2
adit="$build/app/adit"
mkdir -p "$out"

step() { printf '\n== %s\n' "$*"; }

step "simulate sample_logs/rp_loop_60s.yaml (cached in $build/sample_cache)"
log=$("$adit" simulate "$root/sample_logs/rp_loop_60s.yaml" --cache "$build/sample_cache")
echo "$log" > "$out/sample_log_dir"
echo "log and ground truth in $log"

step "adit info"
"$adit" info "$log/log.bag"

step "trajectory round trip (TUM -> KITTI -> TUM)"
"$adit" export "$log/log.bag" --topic /odom --out "$out/odom.tum"
"$adit" convert "$out/odom.tum" "$out/odom.kitti" --times "$out/odom.times.txt"
"$adit" convert "$out/odom.kitti" "$out/odom-back.tum" --in-times "$out/odom.times.txt"

step "point cloud round trip (PCD -> PLY -> PCD)"
"$adit" export "$log/log.bag" --topic /os_cloud_node/points --index 100 --out "$out/scan.pcd"
"$adit" convert "$out/scan.pcd" "$out/scan.ply"
"$adit" convert "$out/scan.ply" "$out/scan-back.pcd" --encoding ascii

step "grid map round trip (trinary -> scale -> trinary)"
"$adit" convert "$log/truth_map.yaml" "$out/map-scale.yaml" --mode scale
"$adit" convert "$out/map-scale.yaml" "$out/map-back.yaml" --mode trinary

step "LiDAR-inertial SLAM with loop closure (adit slam)"
"$adit" slam "$log/log.bag" --out "$out/slam"

step "trajectory against the ground truth (adit eval)"
"$adit" eval --ref "$log" --est "$out/slam/optimised.tum" --map "$out/slam/map.pcd" --out "$out/eval"

step "2D occupancy grid from the flattened SLAM trajectory (adit grid), aligned to the simulator's frame"
"$adit" grid "$log/log.bag" --trajectory "$out/slam/optimised.tum" --align-to "$log" --out "$out/grid"

step "grid map against the true map (adit mapcheck)"
"$adit" mapcheck "$out/grid/map.yaml" --truth "$log/truth_map.yaml" --out "$out/mapcheck"

step "AMCL localization on the grid map from the 2D LiDARs and wheel odometry (adit localize)"
"$adit" localize "$log/log.bag" --map "$out/grid/map.yaml" --initial-pose-from "$log" --truth "$log" --out "$out/localize"

step "global localization without an initial pose (adit localize)"
"$adit" localize "$log/log.bag" --map "$out/grid/map.yaml" --truth "$log" --out "$out/localize-global"

step "simulate sample_logs/roadway_200m.yaml: the drone's roadway flight and the survey map of the 1000 m roadway"
roadway=$("$adit" simulate "$root/sample_logs/roadway_200m.yaml" --cache "$build/sample_cache")
echo "$roadway" > "$out/roadway_log_dir"

step "LiDAR-inertial odometry corrected against the survey map, start found by search (adit correct)"
"$adit" correct "$roadway/log.bag" --map "$roadway/world_survey.pcd" --truth "$roadway" --out "$out/correct"

step "map update after a blast (adit merge): grid the before/after-blast drives, merge the update"
before=$("$adit" simulate "$root/sample_logs/rp_blast_before.yaml" --cache "$build/sample_cache")
after=$("$adit" simulate "$root/sample_logs/rp_blast_after.yaml" --cache "$build/sample_cache")
echo "$after" > "$out/blast_after_dir"
"$adit" grid "$before/log.bag" --trajectory "$before/truth_front_body.tum" --out "$out/grid-before" >/dev/null
"$adit" grid "$after/log.bag" --trajectory "$after/truth_front_body.tum" --out "$out/grid-after" >/dev/null
# Both grids are in the simulator's frame; the guess is that frame turned 3 degrees about the
# update drive's start (49.5, 60) and shifted (0.6, -0.4) m, as a localization might be off.
guess=$(awk 'BEGIN { sx = 49.5; sy = 60; t = 3 * atan2(0, -1) / 180; c = cos(t); s = sin(t);
                     printf "%.6f,%.6f,3", sx - (c * sx - s * sy) + 0.6, sy - (s * sx + c * sy) - 0.4 }')
rm -rf "$out/merge"
"$adit" merge --base "$out/grid-before/map.yaml" --update "$out/grid-after/map.yaml" --initial="$guess" \
  --truth "$after/truth_map.yaml" --out "$out/merge"

step "the same map update in a commissioning project: map versions and provenance (adit --project)"
rm -rf "$out/zone.adit"
"$adit" project create "$out/zone" --name "zone N3"
"$adit" grid "$before/log.bag" --trajectory "$before/truth_front_body.tum" --project "$out/zone.adit" --map-id zone \
  >/dev/null
"$adit" grid "$after/log.bag" --trajectory "$after/truth_front_body.tum" --project "$out/zone.adit" >/dev/null
"$adit" merge --update "$out/zone.adit/runs/0002-grid/map.yaml" --initial="$guess" --truth "$after/truth_map.yaml" \
  --project "$out/zone.adit" --map-id zone
"$adit" project show "$out/zone.adit"
"$adit" project show "$out/zone.adit" --provenance zone@v0002

step "the merged map's review (adit review): automatic findings, then a sign-off"
"$adit" review "$out/zone.adit" --version zone@v0002 --report "$out/review"
# The demo signs for the engineer; the statement says so. A blocking finding would refuse it.
"$adit" review "$out/zone.adit" --version zone@v0002 --sign --name "Adit main job" --role "demo" \
  --statement "demo sign-off: the findings listed were not checked by a person"

step "vehicle layers and a signed bundle of the merged map (adit zones, adit keys, adit bundle)"
export ADIT_CONFIG_DIR="$out/config"  # the demo's signing keys stay in the output folder
[[ -f "$ADIT_CONFIG_DIR/keys/demo.key" ]] || "$adit" keys create demo
"$adit" zones "$out/zone.adit" --map zone --import "$root/sample_logs/zones/zone_n3.json"
rm -f "$out/zone-v0002.aditbundle"
"$adit" bundle export "$out/zone.adit" --version zone@v0002 --key demo --out "$out/zone-v0002.aditbundle"
"$adit" bundle verify "$out/zone-v0002.aditbundle" --key demo

step "localization replayed on the bundle, as the vehicle will run it (adit localize --bundle)"
rm -rf "$out/localize-bundle"
"$adit" localize "$after/log.bag" --bundle "$out/zone-v0002.aditbundle" --bundle-key demo --initial-pose-from "$after" \
  --truth "$after" --out "$out/localize-bundle"

step "done: results in $out"
