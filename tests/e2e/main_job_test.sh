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
# The commissioning day's numbers, as its report gives them, against the engine issues' targets.
report = json.load(open(f"{out}/demo.adit/report/report.json"))
assert report["format"] == "adit-pipeline-report" and report["ok"], [t for t in report["tasks"] if t["status"] != "ran"]
assert all(t["status"] == "ran" for t in report["tasks"]), [(t["id"], t["status"]) for t in report["tasks"]]
def item(section, task):
    return next(i for i in report[section] if i["task"] == task)
ev = item("eval", "loop-eval")["eval"]
assert ev["ape_rmse_m"] < 0.05, f"SLAM APE rmse {ev['ape_rmse_m']} m on the sample loop"
assert ev["map"]["p95_m"] < 0.10, f"3D map p95 distance to the true surface {ev['map']['p95_m']} m"
assert item("slam", "loop-slam")["slam"]["loops_accepted"] >= 1, "the sample loop closes"
mc = item("mapchecks", "loop-mapcheck")["mapcheck"]
# rp_loop_60s has a 4 m floor rise and leaning walls: the tilted 2D LiDAR plane is not the
# truth map's slice, so the bounds are what the true trajectory gives there (about 0.07 m
# mean, 0.2 m p95, omega 0.994), with a margin.
assert mc["wall_distance_mean_m"] < 0.09, mc
assert mc["wall_distance_p95_m"] < 0.3, mc
assert mc["omega"] > 0.98, mc
assert mc["recall"] > 0.65 and mc["precision"] > 0.55, mc
# AMCL on the grid map: the target is 0.05 m / 0.5 deg; the grid map itself is about 0.05 m
# off the true walls here, so the bound keeps a margin. Without an initial pose the start
# (in the look-alike main tunnel) must be found within 5 s, and tracked as well after that.
for task in ("loop-localize", "loop-localize-global"):
    loc = item("localization", task)["localize"]
    acc = loc["accuracy"]
    assert acc["tracking_position_rmse_m"] < 0.07, (task, acc)
    assert acc["tracking_heading_rmse_deg"] < 0.5, (task, acc)
    assert loc["delocalized"] == 0, (task, loc)
    if task == "loop-localize":
        assert acc["episodes"] == [], (task, acc)
    else:
        assert all(e["start_s"] < 0.5 and e["end_s"] < 5.0 for e in acc["episodes"]), (task, acc)
# Prior-map correction of the 200 m roadway flight: the drone paper's target is < 0.10 m at
# every marker after correction, and a pose out for every odometry pose.
cor = item("corrections", "roadway-correct")
assert cor["accuracy"]["position_error"]["corrected"]["max_m"] < 0.10, cor["accuracy"]["position_error"]
assert all(m["corrected_m"] < 0.10 for m in cor["accuracy"]["markers"]), cor["accuracy"]["markers"]
assert cor["correct"]["live_poses"] == cor["correct"]["odometry_poses"], cor["correct"]
# Map update: the transform back within a cell and 0.2 degrees of the truth (identity: both
# grids are in the simulator's frame), the blasted heading found as one region reaching the
# new face (y = 90 + 8 m; seen from 10 m away), the merged map within 1.5 cells of the true map after the blast.
mg = item("merges", "zone-merge")
d = mg["merge"]
t = d["transform"]
assert not d["refused"], d["reason"]
assert math.hypot(t["x"], t["y"]) < 0.05 and abs(t["yaw_deg"]) < 0.2, t
assert len(d["regions"]) >= 1 and max(r["bbox"]["y_max"] for r in d["regions"]) > 95, d["regions"]
assert d["truth"]["wall_distance_mean_cells"] < 1.5, d["truth"]
assert d["kept_cells_differing_from_base"] == 0
assert mg["output"] == "zone@v0002", mg["output"]
# The project: map "zone" has the grid of the drive before the blast and the merge of the
# drive after it; every log is recorded with its SHA-256, and the merged version's
# provenance reaches both logs of the update.
import hashlib
project = f"{out}/demo.adit"
proj = json.load(open(f"{project}/project.json"))
assert proj["format"] == "adit-project" and proj["format_version"] == 2, proj["format_version"]
zone = next(m for m in proj["maps"] if m["id"] == "zone")
assert [v["operation"] for v in zone["versions"]] == ["mapping", "merge"], zone["versions"]
assert zone["versions"][1]["parent"] == "v0001"
assert zone["versions"][1]["details"]["transform"] == t, (zone["versions"][1]["details"]["transform"], t)
sha = {}
for log in proj["logs"]:
    h = hashlib.sha256()
    with open(os.path.join(project, log["path"]), "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    sha[log["path"]] = h.hexdigest()
    assert log["sha256"] == sha[log["path"]], log
assert len(sha) == 4, proj["logs"]
prov = subprocess.run([adit, "project", "show", project, "--provenance", "zone@v0002"],
                      capture_output=True, text=True, check=True).stdout
assert sum(h in prov for h in sha.values()) == 2, prov
# The review is signed for the merged version's hash; the bundle (signed with the project's
# demo key, and saying so) verifies, holds the masks, and AMCL on it tracks the update drive.
signed = next(r for r in report["reviews"] if r["version"] == "v0002")
assert signed["state"] == "signed", signed
review = next(r for r in proj["reviews"] if r["version"] == "v0002")
assert review["signoff"]["map_sha256"] == zone["versions"][1]["sha256"], review["signoff"]
bundle = report["bundles"][0]
assert bundle["map"] == "zone" and bundle["version"] == "v0002" and not bundle["forced"], bundle
assert bundle["demo_key"] and bundle["review_signed"], bundle
assert bundle["file"] == f"{os.path.realpath(project)}/bundles/zone-v0002.aditbundle", bundle["file"]
shown = subprocess.run([adit, "bundle", "verify", bundle["file"], "--key", f"{project}/keys/demo.pub"],
                       capture_output=True, text=True, check=True).stdout
for member in ("map.yaml", "keepout_mask.yaml", "speed_mask.yaml", "filter_info.yaml", "targets.yaml", "amcl.yaml"):
    assert member in shown, (member, shown)
assert "DEMO key" in shown, shown
replay = item("localization", "zone-replay")
assert replay["bundle"] and replay["localize"]["accuracy"]["tracking_position_rmse_m"] < 0.1, replay
# The report page: every section with its figures, no figure left out, nothing fetched.
html = open(f"{project}/report/index.html").read()
for section in ("State of the maps", "Steps", "3D maps", "2D occupancy grids", "Localization",
                "Prior-map correction", "Map updates", "Review", "Vehicle bundles"):
    assert section in html, section
figures = [f for f in os.listdir(f"{project}/report") if f.endswith(".png")]
assert len(figures) >= 14, figures
assert all(f'src="{f}"' in html for f in figures), figures
assert "http://" not in html and "https://" not in html
# A second run changes nothing: every task is skipped.
again = subprocess.run([adit, "pipeline", f"{root}/sample_logs/recipes/demo.yaml", "--project", project,
                        "--cache", os.path.dirname(open(f"{out}/sample_log_dir").read().strip()), "--no-report"],
                       capture_output=True, text=True)
assert again.returncode == 0, again.stderr
state = json.load(open(f"{project}/pipeline/demo.json"))
assert all(t["status"] == "skipped" for t in state["tasks"]), [(t["id"], t["status"]) for t in state["tasks"]]
print("main job round trips: OK", len(a), "poses,", n1, "points,", size0[0], "x", size0[1], "map")
PY
