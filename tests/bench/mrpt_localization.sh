#!/usr/bin/env bash
# Adit's localization next to MRPT's pf-localization on a real log (issue 21), by hand, not
# a CI test (~8 min). Both run on the same log and the same map, and both are measured with
# one yardstick (track_error.py) against MRPT's icp-slam path of that log:
#   1. MRPT icp-slam maps the Malaga SENA log that Debian's mrpt-common ships (a real SICK
#      laser and wheel odometry, 224 scans in 59 s); its path is the reference.
#   2. adit_rawlog_to_bag makes a ROS1 bag of the log and a TUM file of the icp-slam path.
#   3. `adit grid` builds the map from the bag along that path; MRPT's ros-map-yaml2mrpt
#      converts the same map for pf-localization.
#   4. Tracking from the start pose, then SEEDS global starts (no start pose: Adit's global
#      relocalizer; MRPT's particles spread uniformly over the free cells, any heading,
#      MRPT_PARTICLES of them), each localizer on the log.
# Prints a table per mode: accuracy after settling, when it settles (error under 0.5 m and
# 10 deg from then on: the 0.5 m of amcl_recovery.sh), and the time per filter update.
# usage: mrpt_localization.sh BUILD_DIR WORK_DIR [SEEDS] [MRPT_PARTICLES]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "$1" && pwd) work=$2 seeds=${3:-10} particles=${4:-100000}
adit="$build/app/adit" importer="$build/tests/realdata/adit_rawlog_to_bag"
configs=/usr/share/mrpt/config_files
[[ -x /usr/bin/pf-localization ]] || { echo "mrpt_localization.sh: pf-localization is missing (packaging/install-deps.sh installs MRPT)" >&2; exit 2; }
mkdir -p "$work" && work=$(cd "$work" && pwd)
# The log, the map and the reference path of the part being measured.
log_rawlog=$work/sena.rawlog log_bag=$work/sena.bag map_yaml=$work/grid/map.yaml reference=$work/icp.tum
measure() { /usr/bin/python3 "$root/tests/bench/track_error.py" "$reference" "$1" --settle-m 0.5; }

# 1-3. The logs as bags, the icp-slam path, one map for both (and the demo pair of part 5).
bash "$root/tests/realdata/prepare_malaga.sh" "$build" "$work" >"$work/prepare.log"

# pf-localization's own configuration, with the map, the log and the start given here.
pf_ini() {  # OUT MODE(0 free cells | 1 box) X0 X1 Y0 Y1 YAW0 YAW1 PARTICLES
  sed -e "s#^map_file=.*#map_file=${map_yaml%.yaml}.gridmap.gz#" -e "s#^rawlog_file=.*#rawlog_file=$log_rawlog#" \
    -e "s#^logOutput_dir=.*#logOutput_dir=$(dirname "$1")/pf#" -e 's/^SHOW_PROGRESS_3D_REAL_TIME *=.*/SHOW_PROGRESS_3D_REAL_TIME=false/' \
    -e "s/^init_PDF_mode=.*/init_PDF_mode=$2/" -e "s/^init_PDF_min_x=.*/init_PDF_min_x=$3/" -e "s/^init_PDF_max_x=.*/init_PDF_max_x=$4/" \
    -e "s/^init_PDF_min_y=.*/init_PDF_min_y=$5/" -e "s/^init_PDF_max_y=.*/init_PDF_max_y=$6/" \
    -e "s/^init_PDF_max_y=.*/&\ninit_PDF_min_yaw_deg=$7\ninit_PDF_max_yaw_deg=$8/" \
    -e "s/^particles_count=.*/particles_count=$9/" -e "s/^KLD_maxSampleSize=.*/KLD_maxSampleSize=$9/" \
    -e 's/^3DSceneFrequency=.*/3DSceneFrequency=-1/' \
    "$configs/pf-localization/localization_demo.ini" >"$1"
}
# "Step N. ..." then "Done in X ms" then "PDF estimation: (x,y,deg)": the estimate after step N.
pf_path() {  # LOG OUT_STEPS OUT_TIMES
  /usr/bin/python3 - "$@" <<'PY'
import math, re, sys
log, steps, times = sys.argv[1:]
step = None
with open(log) as f, open(steps, "w") as s, open(times, "w") as t:
    for line in f:
        m = re.search(r"Step (\d+)\. Executing", line)
        if m: step = int(m.group(1))
        m = re.search(r"Done in ([0-9.]+)ms", line)
        if m: t.write(m.group(1) + "\n")
        m = re.search(r"PDF estimation: \(([-0-9.]+),([-0-9.]+),([-0-9.]+)deg\)", line)
        if m and step is not None:
            s.write(f"{step} {m.group(1)} {m.group(2)} {math.radians(float(m.group(3)))}\n")
PY
}
median() { sort -g "$1" | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
run_mrpt() {  # DIR MODE X0 X1 Y0 Y1 YAW0 YAW1 PARTICLES
  local dir=$1; shift
  rm -rf "$dir" && mkdir -p "$dir"
  pf_ini "$dir/pf.ini" "$@"
  /usr/bin/time -f %e -o "$dir/wall_s" pf-localization "$dir/pf.ini" >"$dir/pf.log" 2>&1
  pf_path "$dir/pf.log" "$dir/steps.txt" "$dir/update_ms.txt"
  "$importer" "$log_rawlog" "$dir/scratch.bag" --path "$dir/steps.txt" "$dir/poses.tum" >/dev/null
  rm -f "$dir/scratch.bag"
}
run_adit() {  # DIR ARGS...
  local dir=$1; shift
  rm -rf "$dir"
  "$adit" localize "$log_bag" --map "$map_yaml" --out "$dir" "$@" >"$dir.log" 2>&1
}
row() {  # NAME DIR UPDATE_MS UPDATES
  measure "$2/poses.tum" >"$2.measure.json"
  /usr/bin/python3 - "$1" "$(cat "$2.measure.json")" "$3" "$4" <<'PY'
import json, sys
name, m, ms, n = sys.argv[1], json.loads(sys.argv[2]), sys.argv[3], sys.argv[4]
f = lambda v, fmt: "never" if v is None else format(v, fmt)
print(f"| {name} | {f(m['rmse_m'], '.3f')} | {f(m['max_m'], '.3f')} | {f(m['heading_rmse_deg'], '.2f')} | "
      f"{f(m['settle_s'], '.1f')} | {f(m['settle_driving_s'], '.1f')} | {f(m['settle_m'], '.1f')} | {f(m['final_m'], '.3f')} | {float(ms):.2f} | {n} |")
PY
}
adit_ms() {
  /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d['timing']['update_ms_median'], d['counts']['filter_updates'])" \
    "$1/localize.json"
}

echo "Real log: the Malaga SENA log of mrpt-common ($(grep 'sena.rawlog:' "$work/prepare.log" | sed 's/.*: //; s/ ->.*//'))"
echo "Map: $(grep -o '[0-9]* x [0-9]* cells' "$work/grid.log") of 0.05 m, built by adit grid along the icp-slam path"
header="| run | RMSE after settling [m] | max [m] | heading RMSE [deg] | settles at [s] | after [s] driving | after [m] driven | final error [m] | median update [ms] | updates |
|---|---|---|---|---|---|---|---|---|---|"

echo; echo "Tracking from the start pose (the icp-slam path starts at 0,0,0; MRPT: 2000 particles within 0.25 m and 5 deg):"
echo "$header"
run_adit "$work/adit-track" --initial-pose 0,0,0 --seed 1
read -r ms n < <(adit_ms "$work/adit-track"); row "Adit" "$work/adit-track" "$ms" "$n"
run_mrpt "$work/mrpt-track" 1 -0.25 0.25 -0.25 0.25 -5 5 2000
row "MRPT pf-localization" "$work/mrpt-track" "$(median "$work/mrpt-track/update_ms.txt")" "$(wc -l <"$work/mrpt-track/update_ms.txt")"

map_box() {  # the map's extent: x0 x1 y0 y1
  /usr/bin/python3 - "$map_yaml" <<'PY'
import re, sys
y = open(sys.argv[1]).read()
res = float(re.search(r"resolution:\s*([-0-9.e]+)", y).group(1))
ox, oy = (float(v) for v in re.search(r"origin:\s*\[([^,]+),([^,]+),", y).group(1, 2))
img = re.search(r"image:\s*(\S+)", y).group(1)
import os
with open(os.path.join(os.path.dirname(sys.argv[1]), img), "rb") as f:
    head = f.read(64).split()
w, h = int(head[1]), int(head[2])
print(ox, ox + w * res, oy, oy + h * res)
PY
}
read -r x0 x1 y0 y1 < <(map_box)
echo; echo "Global start, $seeds seeds (MRPT: $particles particles over the free cells, any heading):"; echo "$header"
for seed in $(seq 1 "$seeds"); do
  run_adit "$work/adit-global-$seed" --seed "$seed"
  read -r ms n < <(adit_ms "$work/adit-global-$seed"); row "Adit seed $seed" "$work/adit-global-$seed" "$ms" "$n"
done
for seed in $(seq 1 "$seeds"); do
  run_mrpt "$work/mrpt-global-$seed" 0 "$x0" "$x1" "$y0" "$y1" -180 180 "$particles"
  row "MRPT run $seed" "$work/mrpt-global-$seed" "$(median "$work/mrpt-global-$seed/update_ms.txt")" \
    "$(wc -l <"$work/mrpt-global-$seed/update_ms.txt")"
done
settled() {  # PREFIX: how many of the global starts settled within 2 s of driving
  /usr/bin/python3 - "$work" "$1" "$seeds" <<'PY'
import json, sys
work, prefix, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
ms = [json.load(open(f"{work}/{prefix}-{k}.measure.json")) for k in range(1, n + 1)]
ok = sum(1 for m in ms if m["settle_driving_s"] is not None and m["settle_driving_s"] <= 2.0)
print(f"{ok} of {n} settled within 2 s of driving")
PY
}
echo
echo "Global starts: Adit $(settled adit-global), MRPT $(settled mrpt-global)."

# 5. A log on a map made in another run: localization_demo.rawlog (9 s, 37 scans) on the map of
# localization_demo.simplemap (a mapping run of the same building the day before), as MRPT's
# pf-localization demo pairs them. No reference path: MRPT's estimate from its demo's own start
# box (x -10..10, y -15..-5, any heading, 40000 particles) is the yardstick for Adit's global
# starts, and MRPT's global starts count as found when they end within 0.5 m of it.
echo
echo "A log on a map of another run (localization_demo.rawlog on localization_demo.simplemap):"
log_rawlog=$work/demo.rawlog log_bag=$work/demo.bag map_yaml=$work/demo_grid/map.yaml
run_mrpt "$work/demo-mrpt-box" 0 -10 10 -15 -5 -180 180 40000
reference=$work/demo-mrpt-box/poses.tum
echo "$header" | sed 's/| run |/| run (against MRPT from its demo box) |/'
for seed in $(seq 1 "$seeds"); do
  run_adit "$work/demo-adit-global-$seed" --seed "$seed"
  read -r ms n < <(adit_ms "$work/demo-adit-global-$seed"); row "Adit seed $seed" "$work/demo-adit-global-$seed" "$ms" "$n"
done
read -r x0 x1 y0 y1 < <(map_box)
for seed in $(seq 1 "$seeds"); do
  run_mrpt "$work/demo-mrpt-global-$seed" 0 "$x0" "$x1" "$y0" "$y1" -180 180 "$particles"
  row "MRPT run $seed" "$work/demo-mrpt-global-$seed" "$(median "$work/demo-mrpt-global-$seed/update_ms.txt")" \
    "$(wc -l <"$work/demo-mrpt-global-$seed/update_ms.txt")"
done
echo
echo "Global starts: Adit $(settled demo-adit-global), MRPT $(settled demo-mrpt-global)."
