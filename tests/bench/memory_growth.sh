#!/usr/bin/env bash
# Peak memory against log length (robustness issue, by hand: ~40 min and ~35 GB of scratch
# disk at the default lengths, each log deleted once measured). Three long-running jobs, each
# at three log lengths, each run under an address-space bound (LIMIT_MB, default 6000):
#   flight   - `adit slam` (LIO, no loops) and `adit correct` on the roadway flight of
#              250 / 500 / 1000 m from M0 (the 1000 m flight is sample_logs/roadway_1000m)
#   mapping  - `adit slam` (LIO + loop closure) on the room-and-pillar mapping drive cut to
#              ~3 / ~6 / 12 min (12 min is sample_logs/rp_mapping_12min)
#   missions - `adit localize` on the LHD missions: 6, 26 (rp_missions_26, 69 min) and 52
#              (~2.3 h) chained missions, on the true map, from the true start pose
# It prints one table: log minutes, wall time, peak RSS (from /usr/bin/time -v) and the growth
# in MB per minute of log between the shortest and the longest log of each job.
# usage: memory_growth.sh BUILD_DIR WORK_DIR [JOBS...]   (JOBS: flight mapping missions)
# Other lengths: FLIGHT_M="100 200", MAPPING_WAYPOINTS="2 4" (of 25), MISSIONS="1 2".
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "$1" && pwd) work=$2
shift 2
jobs=("$@")
[ ${#jobs[@]} -gt 0 ] || jobs=(flight mapping missions)
adit="$build/app/adit"
limit_mb=${LIMIT_MB:-6000}
mkdir -p "$work"
work=$(cd "$work" && pwd)
table="$work/memory_growth.tsv"
printf "job\tstep\tlog\tlog_min\twall_s\tpeak_rss_mb\texit\n" >"$table"

# run NAME STEP LOGDIR ARGS...: one bounded run; appends a row to the table.
run() {
  local job=$1 step=$2 logdir=$3
  shift 3
  local out="$work/$job-$(basename "$logdir")-$step" t="$work/time.txt"
  rm -rf "$out"
  local code=0
  /usr/bin/time -v -o "$t" prlimit --as=$((limit_mb * 1024 * 1024)) \
    "$adit" "$step" "$@" --out "$out" >"$out.log" 2>&1 || code=$?
  local rss wall minutes
  rss=$(awk -F': ' '/Maximum resident set size/ {printf "%.0f", $2 / 1024}' "$t")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, a, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + a[i]; printf "%.0f", s}' "$t")
  minutes=$(python3 -c 'import json,sys; print("%.1f" % (json.load(open(sys.argv[1]))["run"]["duration_s"] / 60))' "$logdir/manifest.json")
  printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$job" "$step" "$(basename "$logdir")" "$minutes" "$wall" "$rss" "$code" | tee -a "$table"
}

# simulate SCENARIO_FILE: prints the run folder.
simulate() {
  local name
  name=$(basename "$1" .yaml)
  rm -rf "${work:?}/$name"
  "$adit" simulate "$1" --out "$work/$name" >"$work/$name.simulate.log" 2>&1
  echo "$work/$name"
}

flight() {
  local d=$1 f="$work/flight_${1}m.yaml"
  cat >"$f" <<EOF
name: flight_${d}m
description: drone flight of $d m from marker M0 (memory_growth.sh)
seed: 43
world:
  type: coal_roadway
vehicle:
  type: drone
  flight:
    takeoff_at: 0
    distance: $d
EOF
  local dir
  dir=$(simulate "$f")
  run flight slam "$dir" "$dir/log.bag" --no-loops
  run flight correct "$dir" "$dir/log.bag" --map "$dir/world_survey.pcd" --initial-marker M0 \
    --markers "$dir/manifest.json" --truth "$dir"
  rm -rf "$dir"
}

# The 12-minute drive's waypoints; the shorter drives take the first N of them.
mapping_waypoints=("[114.5, 5.5]" "[114.5, 85]" "[91.5, 85]" "[91.5, 26.5]" "[70.5, 26.5]" "[70.5, 85]"
  "[49.5, 85]" "[49.5, 45.5]" "[28.5, 45.5]" "[28.5, 85]" "[5.5, 85]" "[5.5, 26.5]" "[49.5, 26.5]"
  "[49.5, 64.5]" "[91.5, 64.5]" "[91.5, 45.5]" "[114.5, 45.5]" "[114.5, 26.5]" "[91.5, 26.5]"
  "[91.5, 5.5]" "[28.5, 5.5]" "[28.5, 26.5]" "[5.5, 26.5]" "[5.5, 5.5]" "[20, 5.5]")
mapping() {
  local n=$1 f="$work/mapping_${1}wp.yaml"
  local wp
  wp=$(printf "%s, " "${mapping_waypoints[@]:0:$n}")
  cat >"$f" <<EOF
name: mapping_${n}wp
description: the first $n waypoints of rp_mapping_12min (memory_growth.sh)
seed: 11
world:
  type: room_and_pillar
  room_and_pillar:
    muck_piles:
      - heading: N3
      - heading: N5
vehicle:
  type: lhd
  mission:
    start: [8, 5.5, 0]
    legs:
      - mode: navigating
        speed_kmh: 5
        waypoints: [${wp%, }]
EOF
  local dir
  dir=$(simulate "$f")
  run mapping slam "$dir" "$dir/log.bag"
  rm -rf "$dir"
}

# missions N: the first N missions of rp_missions_26, repeated past 26 (each starts and ends
# at the dump, so they chain).
missions() {
  local n=$1 f="$work/missions_${1}.yaml" src="$root/sample_logs/rp_missions_26.yaml"
  {
    sed -n '/^name:/,/^    legs:/p' "$src" | sed "s/^name: .*/name: missions_$n/"
    local legs
    legs=$(sed -n '/^    legs:/,/^sensors:/p' "$src" | grep '^      - ')
    local done=0
    while [ "$done" -lt "$n" ]; do
      local take=$((n - done < 26 ? n - done : 26))
      echo "$legs" | head -n $((take * 6))
      done=$((done + take))
    done
    sed -n '/^sensors:/,$p' "$src"
  } >"$f"
  local dir
  dir=$(simulate "$f")
  run missions localize "$dir" "$dir/log.bag" --map "$dir/truth_map.yaml" --initial-pose-from "$dir" \
    --truth "$dir"
  rm -rf "$dir"
}

for job in "${jobs[@]}"; do
  case $job in
    flight) for d in ${FLIGHT_M:-250 500 1000}; do flight "$d"; done ;;
    mapping) for n in ${MAPPING_WAYPOINTS:-4 11 25}; do mapping "$n"; done ;;
    missions) for n in ${MISSIONS:-6 26 52}; do missions "$n"; done ;;
    *) echo "unknown job '$job' (flight, mapping or missions)" >&2; exit 2 ;;
  esac
done

echo
python3 - "$table" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
print("| job | step | log | log [min] | wall [s] | peak RSS [MB] | exit |")
print("|---|---|---|---|---|---|---|")
for r in rows:
    print(f"| {r['job']} | {r['step']} | {r['log']} | {r['log_min']} | {r['wall_s']} | {r['peak_rss_mb']} | {r['exit']} |")
print()
groups = {}
for r in rows:
    if r["exit"] == "0":
        groups.setdefault((r["job"], r["step"]), []).append(r)
for (job, step), g in groups.items():
    if len(g) < 2:
        continue
    a, b = g[0], g[-1]
    dm = float(b["log_min"]) - float(a["log_min"])
    dr = float(b["peak_rss_mb"]) - float(a["peak_rss_mb"])
    print(f"{job} {step}: {a['peak_rss_mb']} MB at {a['log_min']} min -> {b['peak_rss_mb']} MB at "
          f"{b['log_min']} min: {dr / dm:+.2f} MB per minute of log")
PY
