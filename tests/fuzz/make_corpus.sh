#!/usr/bin/env bash
# tests/fuzz/make_corpus.sh OUT BUILD: seed corpora for the fuzz targets, one folder per
# target in OUT (replaced), made at run time, nothing generated is committed:
#   * the engine's own writers (BUILD/tests/fuzz/adit_fuzz_make_seeds: ROS messages of every
#     kind and PointCloud2 layout, bags in every compression, maps in every mode, PCD/PLY in
#     every encoding, TUM/KITTI, every step's parameters, a project, a review, zones, a bundle);
#   * the test fixtures (tests/data), the sample scenarios and zones (sample_logs), the
#     default parameter files (resources/params);
#   * with ADIT_CLI=path/to/adit: what the CLI makes of the tiny test scenario, thinned out
#     (simulated bags in every compression, their truth map, trajectory, survey cloud and
#     the project.json that records the runs).
set -euo pipefail
out=${1:?usage: make_corpus.sh OUT BUILD}
build=${2:?usage: make_corpus.sh OUT BUILD}
src=$(cd "$(dirname "$0")/../.." && pwd)

rm -rf "$out"
mkdir -p "$out"
"$build/tests/fuzz/adit_fuzz_make_seeds" "$out"

seed() {  # seed TARGET FILE...: copies the files into TARGET's corpus
  local target=$1
  shift
  mkdir -p "$out/$target"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$out/$target/fixture_$(basename "$f")"; done
  return 0
}

# Map YAMLs name map.pgm, the image the map_yaml harness puts next to them.
mkdir -p "$out/map_yaml"
for y in "$src"/tests/data/maps/*.yaml; do
  sed -E 's|^image:.*|image: map.pgm|' "$y" >"$out/map_yaml/fixture_$(basename "$y")"
done
seed map_pgm "$src"/tests/data/maps/*.pgm "$src"/tests/data/maps/images/*.pgm
seed map_png "$src"/tests/data/maps/images/*.png
seed scenario "$src"/tests/data/scenarios/*.yaml "$src"/sample_logs/*.yaml
seed recipe "$src"/sample_logs/recipes/*.yaml
seed zones "$src"/sample_logs/zones/*.json
seed params "$src"/resources/params/*.yaml

if [ -n "${ADIT_CLI:-}" ]; then
  # The tiny test scenario thinned out (2 x 16 LiDAR, 2 Hz scans, 10 Hz IMU, one 1 m leg):
  # a complete simulated log of about 50 KiB in each compression, recorded in a project.
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  thin=(--set sensors.lidar.columns=16 --set sensors.lidar.rings=2 --set sensors.lidar.rate_hz=2
    --set sensors.imu.rate_hz=10 --set sensors.laser_front.step_deg=5 --set sensors.laser_rear.step_deg=5
    --set sensors.laser_front.rate_hz=2 --set sensors.laser_rear.rate_hz=2 --set sensors.odometry.rate_hz=2
    --set output.ground_truth_rate=2 --set output.truth_map_resolution=1 --set output.truth_cloud_density=0.1
    --set output.survey_density=0.1 --set vehicle.mission.initial_dwell=0
    --set 'vehicle.mission.legs=[{waypoints: [[31, 5.5]]}]')
  "$ADIT_CLI" project create "$work/seed" >/dev/null
  for c in lz4 bz2 none; do
    "$ADIT_CLI" simulate "$src/tests/data/scenarios/tiny_lhd.yaml" --project "$work/seed.adit" "${thin[@]}" \
      --set output.compression=$c >"$work/simulate.log" 2>&1 || { cat "$work/simulate.log"; exit 1; }
  done
  cp "$work/seed.adit/project.json" "$out/project_json/cli_project.json"
  for run in "$work"/seed.adit/runs/*; do
    id=$(basename "$run")
    cp "$run/log.bag" "$out/bag/cli_$id.bag"
    sed -E 's|^image:.*|image: map.pgm|' "$run/truth_map.yaml" >"$out/map_yaml/cli_$id.yaml"
    cp "$run/truth_map.pgm" "$out/map_pgm/cli_$id.pgm"
    cp "$run/truth_front_body.tum" "$out/tum/cli_$id.tum"
    cp "$run/world_survey.pcd" "$out/pcd/cli_$id.pcd"
  done
fi
for d in "$out"/*/; do printf '%-18s %3d seeds %6d KiB\n' "$(basename "$d")" "$(ls "$d" | wc -l)" "$(du -sk "$d" | cut -f1)"; done
