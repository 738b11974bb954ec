#!/usr/bin/env python3
"""The main job's accuracy figures, from its output folder (packaging/main-job.sh BUILD OUT):
SLAM APE and loops, the 3D map's p95, the grid against the true map, localization with and
without an initial pose, prior-map correction, and the map update's transform.

usage: main_job_figures.py OUT [OTHER_OUT]   (with two folders: side by side, and whether equal)"""
import json
import sys


def figures(root):
    r = {}
    e = json.load(open(f"{root}/eval/eval.json"))
    r["slam APE rmse [m]"] = e["ape"]["translation_part"]["rmse"]
    r["slam APE rotation rmse [deg]"] = e["ape"]["rotation_angle"]["rmse"]
    r["3D map p95 [m]"] = e["map_accuracy"]["p95_m"]
    s = json.load(open(f"{root}/slam/slam.json"))
    r["loops"] = s["loop_closure"]["accepted"]
    m = json.load(open(f"{root}/mapcheck/mapcheck.json"))
    r["grid wall distance mean [m]"] = m["wall_distance"]["mean"]
    r["grid wall distance p95 [m]"] = m["wall_distance"]["p95"]
    r["grid omega"] = m["omega"]["value"]
    r["grid precision / recall"] = [m["precision"], m["recall"]]
    for run in ("localize", "localize-global"):
        a = json.load(open(f"{root}/{run}/localize.json"))["accuracy"]
        r[f"{run} position rmse [m]"] = a["position_rmse_m"]
        r[f"{run} tracking position rmse [m]"] = a["tracking_position_rmse_m"]
        r[f"{run} tracking heading rmse [deg]"] = a["tracking_heading_rmse_deg"]
        r[f"{run} position p95 [m]"] = a["position_p95_m"]
    c = json.load(open(f"{root}/correct/accuracy.json"))
    r["correct rmse / max [m]"] = [c["position_error"]["corrected"]["rmse_m"], c["position_error"]["corrected"]["max_m"]]
    r["correct markers [m]"] = [x["error_m"] for x in c["markers"]["corrected"]]
    d = json.load(open(f"{root}/merge/diff.json"))
    r["merge transform"] = d["alignment"]["transform"]
    r["merge wall distance mean [cells]"] = d["truth"]["wall_distance_mean_cells"]
    return r


def main():
    a = figures(sys.argv[1])
    b = figures(sys.argv[2]) if len(sys.argv) > 2 else None
    for k, v in a.items():
        line = f"{k:36s} {v}"
        if b is not None:
            line += f"  |  {b[k]}  {'same' if b[k] == v else 'DIFFERS'}"
        print(line)


if __name__ == "__main__":
    main()
