#!/usr/bin/env bash
# The six-update sequence of the merge issue (the paper's figures 19-25), by hand (not a CI
# test: ~5 min): the room-and-pillar zone blasted six times (N2, N3, N4, N5, then N3 and N4
# again, 6 m each). A base drive along the north drift (state 0) and, after each blast k, a
# short update drive into the blasted heading (state k) are simulated; each goes through
# the real pipeline (adit slam, then adit grid on the SLAM trajectory: the base aligned to
# the simulator's frame, each update left in its own SLAM frame; --partial, as SLAM skips the
# first second of a short drive) and each update is merged
# into the current map with `adit merge` from the update's true start pose spoiled by up to
# 1 m / 5 degrees. Prints the alignment errors, the merged map against the true final map,
# and checks that every cell of A outside the six updates' footprints is still A's, cell for cell.
# usage: merge_six_updates.sh BUILD_DIR WORK_DIR
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$1 work=$2
adit="$build/app/adit"
mkdir -p "$work/scenarios"
heads=(N2 N3 N4 N5 N3 N4)
xs=(28.5 49.5 70.5 91.5 49.5 70.5)
blasts=""
for h in "${heads[@]}"; do blasts+="      - heading: $h"$'\n'"        advance: 6"$'\n'; done
scenario() {  # name state start waypoints-legs
  cat > "$work/scenarios/$1.yaml" <<YAML
name: $1
description: six-update sequence, state $2
seed: 21
world:
  type: room_and_pillar
  state: $2
  room_and_pillar:
    blasts:
${blasts%$'\n'}
vehicle:
  type: lhd
  mission:
    start: $3
    legs:
$4
sensors:
  lidar:
    columns: 512
YAML
}
scenario six_base 0 "[8, 85, 0]" "      - mode: navigating
        speed_kmh: 5
        waypoints: [[112, 85]]"
declare -A advance
for k in 1 2 3 4 5 6; do
  h=${heads[$((k - 1))]} x=${xs[$((k - 1))]}
  advance[$h]=$(( ${advance[$h]:-0} + 6 ))
  face=$(( 90 + ${advance[$h]} ))
  scenario "six_update$k" "$k" "[$x, 82, 90]" "      - mode: navigating
        speed_kmh: 5
        waypoints: [[$x, $((face - 5))]]
      - mode: navigating
        reverse: true
        speed_kmh: 4
        waypoints: [[$x, 83]]"
done

pipeline() {  # name -> run folder; slam + grids (aligned to the simulator's frame, and not)
  local run
  run=$("$adit" simulate "$work/scenarios/$1.yaml" --cache "$work/cache" 2>/dev/null | tail -1)
  [ -f "$work/$1/slam/optimised.tum" ] || "$adit" slam "$run/log.bag" --out "$work/$1/slam" >/dev/null 2>&1
  [ -f "$work/$1/aligned/map.yaml" ] ||
    "$adit" grid "$run/log.bag" --trajectory "$work/$1/slam/optimised.tum" --align-to "$run" --partial --out "$work/$1/aligned" >/dev/null 2>&1
  [ -f "$work/$1/own/map.yaml" ] ||
    "$adit" grid "$run/log.bag" --trajectory "$work/$1/slam/optimised.tum" --partial --out "$work/$1/own" >/dev/null 2>&1
  echo "$run"
}
start=$(date +%s)
base_run=$(pipeline six_base)
rm -rf "$work/zone"
errors=("1 0 5" "-0.7 0.7 -5" "0 -1 3" "0.5 0.5 -4" "-1 0 2" "0.3 -0.9 5")
for k in 1 2 3 4 5 6; do
  run=$(pipeline "six_update$k")
  guess=$(/usr/bin/python3 - "$work/six_update$k/aligned/grid.json" ${errors[$((k - 1))]} <<'PY'
import json, math, sys
a = json.load(open(sys.argv[1]))["alignment"]
ex, ey, eyaw = map(float, sys.argv[2:5])
c, s = math.cos(a["yaw"]), math.sin(a["yaw"])
print(f"{a['x'] + c * ex - s * ey},{a['y'] + s * ex + c * ey},{math.degrees(a['yaw']) + eyaw}")
PY
)
  base_arg=()
  [ "$k" = 1 ] && base_arg=(--base "$work/six_base/aligned/map.yaml")
  "$adit" merge "${base_arg[@]}" --update "$work/six_update$k/own/map.yaml" --initial="$guess" --out "$work/zone" \
    --truth "$run/truth_map.yaml" >"$work/merge$k.log" 2>&1 || { cat "$work/merge$k.log"; exit 1; }
  /usr/bin/python3 - "$work/six_update$k/aligned/grid.json" "$work/zone/diff.json" "$k" <<'PY'
import json, math, sys
a = json.load(open(sys.argv[1]))["alignment"]
d = json.load(open(sys.argv[2])); t = d["alignment"]["transform"]
dxy = math.hypot(t["x"] - a["x"], t["y"] - a["y"])
dyaw = abs((t["yaw_deg"] - math.degrees(a["yaw"]) + 180) % 360 - 180)
print(f"update {sys.argv[3]}: error {dxy:.3f} m / {dyaw:.3f} deg (guess off by {d['alignment']['shift_from_initial_m']:.2f} m / "
      f"{abs(d['alignment']['turn_from_initial_deg']):.1f} deg), correlation {d['alignment']['correlation']:.3f}, "
      f"omega {d['overlap']['omega']:.4f}, wall omega {d['overlap']['wall_omega']:.3f}, "
      f"{len(d['diff']['regions'])} region(s) {d['diff']['changed_area_m2']:.0f} m^2, {d['seconds']:.2f} s")
PY
done
final_run=$run
"$adit" mapcheck "$work/zone/map.yaml" --truth "$final_run/truth_map.yaml" --out "$work/check_final" >/dev/null
"$adit" mapcheck "$work/zone/versions/v0001/map.yaml" --truth "$final_run/truth_map.yaml" --out "$work/check_base" >/dev/null
/usr/bin/python3 - "$work" "$root" <<'PY'
import json, sys
work = sys.argv[1]
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, f"{sys.argv[2]}/tests/support")
from pgm_file import read_pgm
for name in ("check_base", "check_final"):
    m = json.load(open(f"{work}/{name}/mapcheck.json"))
    w = m["wall_distance"]
    print(f"{'A (base)' if name == 'check_base' else 'C (after 6 merges)'} against the true final map: wall distance "
          f"mean {w['mean']:.4f} m = {w['mean'] / 0.05:.2f} cells, p95 {w['p95']:.3f} m; recall {m['recall']:.3f}, "
          f"omega {m['omega']['value']:.4f}")
def origin(yaml):
    for line in open(yaml):
        if line.startswith("origin:"): return [float(v) for v in line.split("[")[1].split("]")[0].split(",")]
wa, ha, pa = read_pgm(f"{work}/zone/versions/v0001/map.pgm"); oa = origin(f"{work}/zone/versions/v0001/map.yaml")
wc, hc, pc = read_pgm(f"{work}/zone/map.pgm"); oc = origin(f"{work}/zone/map.yaml")
dx, dy = round((oa[0] - oc[0]) / 0.05), round((oa[1] - oc[1]) / 0.05)
boxes = [json.load(open(f"{work}/zone/versions/v{k:04d}/diff.json"))["update_footprint"] for k in range(2, 8)]
same = diff = inside_diff = 0
for y in range(ha):  # image row 0 is the top (highest y)
    wy = oa[1] + (ha - 1 - y + 0.5) * 0.05
    cy = hc - 1 - ((ha - 1 - y) + dy)
    row_boxes = [b for b in boxes if b["y_min"] <= wy <= b["y_max"]]
    for x in range(wa):
        a, c = pa[y * wa + x], pc[cy * wc + x + dx]
        wx = oa[0] + (x + 0.5) * 0.05
        if any(b["x_min"] <= wx <= b["x_max"] for b in row_boxes):
            inside_diff += a != c
        elif a == c: same += 1
        else: diff += 1
print(f"outside the updates' footprints: {same} cells identical to A, {diff} differing "
      f"(inside them {inside_diff} cells changed)")
PY
echo "versions: $(ls "$work/zone/versions" | tr '\n' ' ')"
echo "done in $(( $(date +%s) - start )) s"
