#!/usr/bin/env bash
# The main job on the sample logs, given a built tree: usage main-job.sh BUILD_DIR OUT_DIR.
# Shared by README command 1 (packaging/demo.sh) and the end-to-end test that checks it.
# First the file formats: simulate the sample loop (cached in the build tree by scenario
# content), describe it with `adit info`, take every format through a round trip (bag
# odometry -> TUM -> KITTI -> TUM, bag scan -> PCD -> PLY -> PCD, true map -> scale ->
# trinary). Then the commissioning day in one command, `adit pipeline
# sample_logs/recipes/demo.yaml` into the project OUT/demo.adit: room-and-pillar mapping
# (SLAM, trajectory accuracy, grid, grid against the true map, AMCL with and without a start
# pose), the map update after a blast (merge, review signed with a demo key, vehicle layers,
# signed bundle, AMCL replayed on the bundle) and the drone's roadway flight corrected
# against the survey map; its report is OUT/demo.adit/report/index.html. Finally the bundle
# is verified as a vehicle would, and the merged map's provenance is shown.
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

step "the commissioning day: adit pipeline sample_logs/recipes/demo.yaml --project $out/demo.adit"
# The report's 3D views need an X display for VTK: without one, a virtual one.
run_gui() {
  if [[ -n "${DISPLAY:-}" ]] || ! command -v xvfb-run >/dev/null; then "$@"; else xvfb-run -a -s "-screen 0 1280x800x24" "$@"; fi
}
[[ -n "${XDG_RUNTIME_DIR:-}" ]] || export XDG_RUNTIME_DIR=$(mktemp -d)  # Qt wants one (mktemp makes it 0700)
run_gui "$adit" pipeline "$root/sample_logs/recipes/demo.yaml" --project "$out/demo.adit" --cache "$build/sample_cache"

step "the bundle as a vehicle checks it (adit bundle verify), and where the merged map came from"
"$adit" bundle verify "$out/demo.adit/bundles/zone-v0002.aditbundle" --key "$out/demo.adit/keys/demo.pub"
"$adit" project show "$out/demo.adit" --provenance zone@v0002

step "done"
echo "report: $out/demo.adit/report/index.html"
echo "bundle: $out/demo.adit/bundles/zone-v0002.aditbundle (signed with the project's demo key)"
