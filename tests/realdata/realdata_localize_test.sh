#!/usr/bin/env bash
# Adit on a real log (issue 21): the Malaga SENA log of Debian's mrpt-common (prepare_malaga.sh),
# localized on the map `adit grid` built along MRPT icp-slam's path, measured against that path
# (track_error.py). Tracking from the start pose and three global starts must hold every pose
# within 0.3 m / 10 deg of the path from the first scan on (2 s of driving at most for a global
# start) with an RMSE under 0.10 m. Then a log on a map of another run (MRPT's simplemap),
# globally. A rawlog cut short, and one that is not there, are refused naming the file (and the
# entry).
set -euo pipefail
root=$1 build=$2 out=$3
rm -rf "$out"
bash "$root/tests/realdata/prepare_malaga.sh" "$build" "$out"
adit="$build/app/adit" importer="$build/tests/realdata/adit_rawlog_to_bag"
"$adit" localize "$out/sena.bag" --map "$out/grid/map.yaml" --initial-pose 0,0,0 --out "$out/track" >/dev/null
for seed in 1 2 3; do
  "$adit" localize "$out/sena.bag" --map "$out/grid/map.yaml" --seed "$seed" --out "$out/global-$seed" >/dev/null
done
/usr/bin/python3 - "$root" "$out" <<'PY'
import json, subprocess, sys
root, out = sys.argv[1:]
def measure(run):
    m = json.loads(subprocess.check_output(["/usr/bin/python3", f"{root}/tests/bench/track_error.py",
                                            f"{out}/icp.tum", f"{out}/{run}/poses.tum"]))
    print(run, m)
    return m
t = measure("track")
assert t["settle_s"] == 0 and t["rmse_m"] < 0.10, t
for seed in (1, 2, 3):
    g = measure(f"global-{seed}")
    assert g["settle_driving_s"] is not None and g["settle_driving_s"] <= 2.0 and g["rmse_m"] < 0.10, g
PY
# A log on a map of another run: localization_demo.rawlog on the map of localization_demo.simplemap
# (a mapping run of the day before). Every seed's global start ends on the same pose, and there
# the scans agree with the map.
for seed in 1 2 3; do
  "$adit" localize "$out/demo.bag" --map "$out/demo_grid/map.yaml" --seed "$seed" --out "$out/demo-$seed" >/dev/null
done
/usr/bin/python3 - "$out" <<'PY'
import csv, math, sys
out = sys.argv[1]
ends = []
for seed in (1, 2, 3):
    rows = list(csv.DictReader(open(f"{out}/demo-{seed}/covariance.csv")))
    ends.append((float(rows[-1]["x"]), float(rows[-1]["y"])))
    worst = min(float(r["agreement"]) for r in rows[len(rows) // 2:])
    print(f"seed {seed}: ends at ({ends[-1][0]:.2f}, {ends[-1][1]:.2f}), agreement over the second half >= {worst:.3f}")
    assert worst > 0.8, worst
spread = max(math.dist(a, b) for a in ends for b in ends)
assert spread < 0.1, ends
PY
# Bad input: cut short after 200 kB of its 500 kB, and missing.
gzip -dc "$out/sena.rawlog" >"$out/whole.rawlog"
head -c 200000 "$out/whole.rawlog" >"$out/cut.rawlog"
if "$importer" "$out/cut.rawlog" "$out/cut.bag" 2>"$out/cut.err"; then echo "a rawlog cut short was converted" >&2; exit 1; fi
grep -q "cut.rawlog: entry [0-9]*: is cut short or is not an MRPT rawlog record" "$out/cut.err" || { cat "$out/cut.err" >&2; exit 1; }
[[ ! -e $out/cut.bag ]] || { echo "a refused rawlog left a bag behind" >&2; exit 1; }
if "$importer" "$out/none.rawlog" "$out/none.bag" 2>"$out/none.err"; then echo "a missing rawlog was converted" >&2; exit 1; fi
grep -q "none.rawlog: is not a file" "$out/none.err" || { cat "$out/none.err" >&2; exit 1; }
echo "realdata: tracking and global starts on the Malaga log within 0.3 m of icp-slam's path, a global start on another run's map; bad rawlogs refused"
