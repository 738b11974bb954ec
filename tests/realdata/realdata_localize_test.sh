#!/usr/bin/env bash
# Adit on a real log (issue 21): the Malaga SENA log of Debian's mrpt-common (prepare_sena.sh),
# localized on the map `adit grid` built along MRPT icp-slam's path, measured against that path
# (track_error.py). Tracking from the start pose and three global starts must hold every pose
# within 0.3 m / 10 deg of the path from the first scan on (2 s of driving at most for a global
# start) with an RMSE under 0.10 m. A rawlog cut short, and one that is not there, are refused
# naming the file (and the entry).
set -euo pipefail
root=$1 build=$2 out=$3
rm -rf "$out"
bash "$root/tests/realdata/prepare_sena.sh" "$build" "$out"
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
# Bad input: cut short after 200 kB of its 500 kB, and missing.
gzip -dc "$out/sena.rawlog" >"$out/whole.rawlog"
head -c 200000 "$out/whole.rawlog" >"$out/cut.rawlog"
if "$importer" "$out/cut.rawlog" "$out/cut.bag" 2>"$out/cut.err"; then echo "a rawlog cut short was converted" >&2; exit 1; fi
grep -q "cut.rawlog: entry [0-9]*: is cut short or is not an MRPT rawlog record" "$out/cut.err" || { cat "$out/cut.err" >&2; exit 1; }
[[ ! -e $out/cut.bag ]] || { echo "a refused rawlog left a bag behind" >&2; exit 1; }
if "$importer" "$out/none.rawlog" "$out/none.bag" 2>"$out/none.err"; then echo "a missing rawlog was converted" >&2; exit 1; fi
grep -q "none.rawlog: is not a file" "$out/none.err" || { cat "$out/none.err" >&2; exit 1; }
echo "realdata: tracking and global starts on the Malaga log within 0.3 m of icp-slam's path; bad rawlogs refused"
