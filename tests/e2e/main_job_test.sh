#!/usr/bin/env bash
# Runs the main job (README command 1 without the build) and checks what it produced:
# every round trip must give back what went in.
set -euo pipefail
root=$1
build=$2
out=$3
rm -rf "$out"
bash "$root/packaging/main-job.sh" "$build" "$out"

/usr/bin/python3 - "$out" "$root" "$build/app/adit" <<'PY'
import sys, math, os, subprocess
out, root, adit = sys.argv[1], sys.argv[2], sys.argv[3]
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, f"{root}/tests/support")
from pgm_file import read_pgm

def tum(path):
    rows = []
    for line in open(path):
        if line.strip() and not line.startswith('#'):
            rows.append([float(v) for v in line.split()])
    return rows

a, b = tum(f"{out}/odom.tum"), tum(f"{out}/odom-back.tum")
assert len(a) == len(b) and len(a) > 50, (len(a), len(b))
for ra, rb in zip(a, b):
    assert abs(ra[0] - rb[0]) < 1e-9, (ra[0], rb[0])
    assert max(abs(x - y) for x, y in zip(ra[1:4], rb[1:4])) < 1e-6
    # q and -q are the same rotation
    dot = abs(sum(x * y for x, y in zip(ra[4:], rb[4:])))
    assert dot > 1 - 1e-9, dot

def pcd_points(path):
    with open(path, 'rb') as f:
        for raw in f:
            line = raw.decode('ascii', 'replace')
            if line.startswith('POINTS'):
                return int(line.split()[1])
    raise SystemExit(f"{path}: no POINTS line")

n1, n2 = pcd_points(f"{out}/scan.pcd"), pcd_points(f"{out}/scan-back.pcd")
assert n1 == n2 and n1 > 1000, (n1, n2)

log = open(f"{out}/sample_log_dir").read().strip()
*size0, px0 = read_pgm(f"{log}/truth_map.pgm")
*size1, px1 = read_pgm(f"{out}/map-back.pgm")
assert size0 == size1, (size0, size1)
assert px0 == px1, "trinary -> scale -> trinary changed pixels"
import json
ev = json.load(open(f"{out}/eval/eval.json"))
rmse = ev["ape"]["translation_part"]["rmse"]
assert rmse is not None and rmse < 0.05, f"SLAM APE rmse {rmse} m on the sample loop"
p95 = ev["map_accuracy"]["p95_m"]
assert p95 < 0.10, f"3D map p95 distance to the true surface {p95} m"
slam = json.load(open(f"{out}/slam/slam.json"))
assert slam["loop_closure"]["accepted"] >= 1, "the sample loop closes"
mc = json.load(open(f"{out}/mapcheck/mapcheck.json"))
# rp_loop_60s has a 4 m floor rise and leaning walls: the tilted 2D LiDAR plane is not the
# truth map's slice, so the bounds are what the true trajectory gives there (about 0.07 m
# mean, 0.2 m p95, omega 0.994), with a margin.
assert mc["wall_distance"]["mean"] < 0.09, mc["wall_distance"]
assert mc["wall_distance"]["p95"] < 0.3, mc["wall_distance"]
assert mc["omega"]["value"] > 0.98, mc["omega"]
assert mc["recall"] > 0.65 and mc["precision"] > 0.55, (mc["precision"], mc["recall"])
# AMCL on the grid map: the target is 0.05 m / 0.5 deg; the grid map itself is about 0.05 m
# off the true walls here, so the bound keeps a margin. Without an initial pose the start
# (in the look-alike main tunnel) must be found within 5 s, and tracked as well after that.
for run in ("localize", "localize-global"):
    loc = json.load(open(f"{out}/{run}/localize.json"))
    acc = loc["accuracy"]
    assert acc["tracking_position_rmse_m"] < 0.07, (run, acc)
    assert acc["tracking_heading_rmse_deg"] < 0.5, (run, acc)
    assert loc["events"]["delocalized"] == 0, (run, loc["events"])
    if run == "localize":
        assert acc["episodes"] == [], (run, acc)
    else:
        assert all(e["start_s"] < 0.5 and e["end_s"] < 5.0 for e in acc["episodes"]), (run, acc)
# Prior-map correction of the 200 m roadway flight: the drone paper's target is < 0.10 m at
# every marker after correction.
acc = json.load(open(f"{out}/correct/accuracy.json"))
assert acc["position_error"]["corrected"]["max_m"] < 0.10, acc["position_error"]
assert all(r["error_m"] < 0.10 for r in acc["markers"]["corrected"]), acc["markers"]["corrected"]
cor = json.load(open(f"{out}/correct/corrections.json"))
assert cor["output"]["live_poses"] == cor["output"]["odometry_poses"], cor["output"]
# Map update: the transform back within a cell and 0.2 degrees of the truth (identity: both
# grids are in the simulator's frame), the blasted heading found as one region reaching the
# new face (y = 90 + 8 m; seen from 10 m away), the merged map within 1.5 cells of the true map after the blast.
d = json.load(open(f"{out}/merge/diff.json"))
t = d["alignment"]["transform"]
assert not d["refused"], d["reason"]
assert math.hypot(t["x"], t["y"]) < 0.05 and abs(t["yaw_deg"]) < 0.2, t
regions = d["diff"]["regions"]
assert len(regions) >= 1 and max(r["bbox"]["y_max"] for r in regions) > 95, regions
assert d["truth"]["wall_distance_mean_cells"] < 1.5, d["truth"]
assert d["merge"]["kept_cells_differing_from_base"] == 0
# The project: map "zone" has the grid of the drive before the blast and the merge of the
# drive after it, whose transform is the plain folder's; both logs are recorded with their
# SHA-256, and the merged version's provenance reaches both.
import hashlib

proj = json.load(open(f"{out}/zone.adit/project.json"))
assert proj["format"] == "adit-project" and proj["format_version"] == 2, proj["format_version"]
zone = next(m for m in proj["maps"] if m["id"] == "zone")
assert [v["operation"] for v in zone["versions"]] == ["mapping", "merge"], zone["versions"]
assert zone["versions"][1]["parent"] == "v0001"
assert zone["versions"][1]["details"]["transform"] == t, (zone["versions"][1]["details"]["transform"], t)
sha = {}
for log in proj["logs"]:
    with open(os.path.join(f"{out}/zone.adit", log["path"]), "rb") as f:
        sha[log["path"]] = hashlib.sha256(f.read()).hexdigest()
    assert log["sha256"] == sha[log["path"]], log
assert len(sha) == 2, proj["logs"]
prov = subprocess.run([adit, "project", "show", f"{out}/zone.adit", "--provenance", "zone@v0002"],
                      capture_output=True, text=True, check=True).stdout
assert all(h in prov for h in sha.values()), prov
# The review is signed for the merged version's hash; the bundle verifies, holds the masks,
# and AMCL on it tracks the update drive.
review = json.load(open(f"{out}/review/review.json"))
assert review["format"] == "adit-review" and review["version"] == "v0002", review["version"]
proj = json.load(open(f"{out}/zone.adit/project.json"))
signed = next(r for r in proj["reviews"] if r["version"] == "v0002")
assert signed["signoff"]["map_sha256"] == zone["versions"][1]["sha256"], signed["signoff"]
assert proj["bundles"][0]["map"] == "zone" and not proj["bundles"][0]["forced"], proj["bundles"]
env = dict(os.environ, ADIT_CONFIG_DIR=f"{out}/config")
shown = subprocess.run([adit, "bundle", "verify", f"{out}/zone-v0002.aditbundle", "--key", "demo"], env=env,
                       capture_output=True, text=True, check=True).stdout
for member in ("map.yaml", "keepout_mask.yaml", "speed_mask.yaml", "filter_info.yaml", "targets.yaml", "amcl.yaml"):
    assert member in shown, (member, shown)
loc = json.load(open(f"{out}/localize-bundle/localize.json"))
assert loc["inputs"]["map"].endswith("localize-bundle/bundle/map.yaml"), loc["inputs"]
assert loc["accuracy"]["tracking_position_rmse_m"] < 0.1, loc["accuracy"]
print("main job round trips: OK", len(a), "poses,", n1, "points,", size0[0], "x", size0[1], "map")
PY
