#!/usr/bin/env bash
# The headline figures of the earlier issues on the paper-scale logs, by hand (not CI: the logs
# are 4.6 to 11 GB each). Each part simulates its logs into WORK (cached by `adit simulate
# --cache`), runs the steps as a user would and prints the table the issue notes quote.
#   roadway   the 1000 m flight taken off at M0, M200, M400 and M600 (ROADWAY_TAKEOFFS="0 200"
#             for fewer): prior-map correction from the take-off marker, as the paper flies, with
#             its Table 1 (odometry only and corrected, per marker), and the LIO alone against
#             the truth (APE after SE(3) alignment) (~60 min). START=search starts by searching
#             the map instead (it refuses the starts that are ambiguous along the roadway).
#   mapping   the 12-minute mapping drive: SLAM APE, 3D map accuracy, the grid map of the
#             default method (projected), of flattened and of resources/params/grid_survey.yaml
#             (SLAM trajectory, and the true trajectory) against the true map: mean and p95 wall
#             distance, double walls (~25 min)
#   missions  the 26 missions localized on the mapping drive's three grids (needs `mapping`
#             first) and on the true map: RMSE, p95, max, time in error episodes (beams through
#             the IMU's tilt, as tilt.mode auto chooses: flat on the flattened map); then kidnap
#             and global start over 10 seeds (tests/bench/amcl_recovery.sh) (~15 min)
# usage: headline_figures.sh BUILD_DIR WORK_DIR [roadway|mapping|missions ...]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "$1" && pwd) work=$2
shift 2
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(roadway mapping missions)
adit="$build/app/adit"
mkdir -p "$work"
work=$(cd "$work" && pwd)

sim() { "$adit" simulate "$1" --cache "$work/cache" 2>"$work/simulate.err" | tail -1; }
json() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

roadway() {
  echo "## 1000 m flight: prior-map correction (start: ${START:-marker}) and the LIO alone"
  for m in ${ROADWAY_TAKEOFFS:-0 200 400 600}; do
    local f="$work/roadway_1000m_M$m.yaml"
    sed "s/^name: .*/name: roadway_1000m_M$m/; s/takeoff_at: 0/takeoff_at: $m/" \
      "$root/sample_logs/roadway_1000m.yaml" >"$f"
    local run out="$work/roadway-M$m"
    run=$(sim "$f")
    local start=(--initial-marker "M$m" --markers "$run/manifest.json")
    [ "${START:-marker}" = search ] && start=()
    "$adit" correct "$run/log.bag" --map "$run/world_survey.pcd" "${start[@]}" --truth "$run" --out "$out-correct" \
      >"$out-correct.log" 2>&1 || { echo "M$m: correct failed: $(tail -1 "$out-correct.log")"; continue; }
    "$adit" slam "$run/log.bag" --no-loops --out "$out-slam" >"$out-slam.log" 2>&1
    "$adit" eval --ref "$run" --est "$out-slam/odometry.tum" --markers "$run/manifest.json" --out "$out-eval" \
      >"$out-eval.log" 2>&1
    echo
    echo "### take-off at M$m"
    sed -n '/^| trajectory/,/^$/p' "$out-correct/accuracy.md"
    sed -n '/^## Table 1/,/^## Table 2/p' "$out-correct/accuracy.md" | grep -v '^## Table 2'
    printf "LIO alone (no loops): APE after SE(3) alignment %.3f m RMSE over %.0f m\n" \
      "$(json "$out-eval/eval.json" "j['ape']['translation_part']['rmse']")" \
      "$(json "$out-eval/eval.json" "j['association']['reference_length_m']")"
  done
}

mapcheck_row() {  # LABEL MAP TRUTH OUT
  "$adit" mapcheck "$2" --truth "$3" --out "$4" >"$4.log" 2>&1
  python3 - "$1" "$4/mapcheck.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[2]))
w, d = j["wall_distance"], j["double_walls"]
print(f"| {sys.argv[1]} | {w['mean']:.3f} | {w['p95']:.3f} | {w['max']:.3f} | {d['count']} ({d['length']:.1f} m) "
      f"| {j['precision']:.3f} | {j['recall']:.3f} |")
PY
}

mapping() {
  echo "## 12-minute mapping drive"
  local run out="$work/mapping"
  run=$(sim "$root/sample_logs/rp_mapping_12min.yaml")
  "$adit" slam "$run/log.bag" --out "$out-slam" >"$out-slam.log" 2>&1
  "$adit" eval --ref "$run" --est "$out-slam/optimised.tum" --map "$out-slam/map.pcd" --out "$out-eval" \
    >"$out-eval.log" 2>&1
  printf "SLAM (LIO + loops): APE %.3f m RMSE, max %.3f m over %.0f m; loops %s\n" \
    "$(json "$out-eval/eval.json" "j['ape']['translation_part']['rmse']")" \
    "$(json "$out-eval/eval.json" "j['ape']['translation_part']['max']")" \
    "$(json "$out-eval/eval.json" "j['association']['reference_length_m']")" \
    "$(json "$out-slam/slam.json" "len(j['loops'])")"
  echo "3D map against the true surface: $(json "$out-eval/eval.json" "j['map_accuracy']")"
  echo
  echo "| grid | mean wall distance [m] | p95 [m] | max [m] | double walls | precision | recall |"
  echo "|---|---|---|---|---|---|---|"
  local traj
  for traj in slam truth; do
    local t="$out-slam/optimised.tum"
    [ "$traj" = truth ] && t="$run/truth_front_body.tum"
    local variant
    for variant in default flattened survey; do
      local args=()
      case $variant in
        flattened) args=(--method flattened) ;;
        survey) args=(--params "$root/resources/params/grid_survey.yaml") ;;
      esac
      local g="$out-grid-$traj-$variant"
      "$adit" grid "$run/log.bag" --trajectory "$t" --align-to "$run" "${args[@]}" --out "$g" >"$g.log" 2>&1
      mapcheck_row "$variant, $traj trajectory" "$g/map.yaml" "$run/truth_map.yaml" "$g-check"
    done
  done
}

missions() {
  echo "## 26 missions, AMCL from the true start pose"
  [ -f "$work/mapping-grid-slam-default/map.yaml" ] ||
    { echo "missions needs the mapping part first ($work/mapping-grid-slam-default)" >&2; exit 2; }
  local run out="$work/missions"
  run=$(sim "$root/sample_logs/rp_missions_26.yaml")
  echo "| map | beams | RMSE [m] | p95 [m] | max [m] | heading RMSE [deg] | longest error episode [s] |"
  echo "|---|---|---|---|---|---|---|"
  local m
  for m in default default-flat flattened survey truth truth-flat; do
    local mp="$work/mapping-grid-slam-${m%-flat}/map.yaml" args=()
    [ "${m%-flat}" = truth ] && mp="$run/truth_map.yaml"
    [ "${m%-flat}" != "$m" ] && args=(--set tilt.mode=none)
    "$adit" localize "$run/log.bag" --map "$mp" --initial-pose-from "$run" --truth "$run" "${args[@]}" \
      --out "$out-$m" >"$out-$m.log" 2>&1
    python3 - "$m" "$out-$m/localize.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[2]))
a = j["accuracy"]
label = {"default": "the mapping drive's grid (SLAM trajectory, default: projected)",
         "flattened": "the mapping drive's grid (SLAM trajectory, flattened)",
         "survey": "the mapping drive's grid (SLAM trajectory, grid_survey.yaml)", "truth": "the true map"}
label = label[sys.argv[1].replace("-flat", "")]
beams = "flat" if j["tilt"]["beams"].startswith("none") else "IMU tilt"
print(f"| {label} | {beams} | {a['position_rmse_m']:.3f} | {a['position_p95_m']:.3f} | {a['position_max_m']:.3f} "
      f"| {a['heading_rmse_deg']:.2f} | {a['longest_episode_s']:.1f} |")
PY
  done
  echo
  echo "Kidnapping and global start (rp_kidnap, seeds 1..10, true map):"
  bash "$root/tests/bench/amcl_recovery.sh" "$build" "$work/kidnap" 10
}

for part in "${parts[@]}"; do
  case $part in
    roadway | mapping | missions) "$part" ;;
    *) echo "unknown part '$part' (roadway, mapping or missions)" >&2; exit 2 ;;
  esac
  echo
done
