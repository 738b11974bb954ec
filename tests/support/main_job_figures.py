#!/usr/bin/env python3
"""The main job's accuracy figures, from its pipeline report (packaging/main-job.sh BUILD OUT
writes OUT/demo.adit/report/report.json): SLAM APE and loops, the 3D map's p95, the grid
against the true map, localization with and without an initial pose, prior-map correction,
the map update's transform, and the replay on the bundle.

usage: main_job_figures.py OUT [OTHER_OUT]   (with two folders: side by side, and whether equal)"""
import json
import sys


def figures(root):
    rep = json.load(open(f"{root}/demo.adit/report/report.json"))

    def item(section, task):
        return next(i for i in rep[section] if i["task"] == task)

    r = {}
    e = item("eval", "loop-eval")["eval"]
    r["slam APE rmse [m]"] = e["ape_rmse_m"]
    r["slam APE rotation rmse [deg]"] = e["ape_rotation_rmse_deg"]
    r["3D map p95 [m]"] = e["map"]["p95_m"]
    r["loops"] = item("slam", "loop-slam")["slam"]["loops_accepted"]
    m = item("mapchecks", "loop-mapcheck")["mapcheck"]
    r["grid wall distance mean [m]"] = m["wall_distance_mean_m"]
    r["grid wall distance p95 [m]"] = m["wall_distance_p95_m"]
    r["grid omega"] = m["omega"]
    r["grid precision / recall"] = [m["precision"], m["recall"]]
    for task in ("loop-localize", "loop-localize-global", "zone-replay"):
        a = item("localization", task)["localize"]["accuracy"]
        r[f"{task} position rmse [m]"] = a["position_rmse_m"]
        r[f"{task} tracking position rmse [m]"] = a["tracking_position_rmse_m"]
        r[f"{task} tracking heading rmse [deg]"] = a["tracking_heading_rmse_deg"]
        r[f"{task} position p95 [m]"] = a["position_p95_m"]
    c = item("corrections", "roadway-correct")["accuracy"]
    r["correct rmse / max [m]"] = [c["position_error"]["corrected"]["rmse_m"], c["position_error"]["corrected"]["max_m"]]
    r["correct markers [m]"] = [x["corrected_m"] for x in c["markers"]]
    d = item("merges", "zone-merge")["merge"]
    r["merge transform"] = d["transform"]
    r["merge wall distance mean [cells]"] = d["truth"]["wall_distance_mean_cells"]
    r["task seconds"] = {t["id"]: round(t["seconds"], 1) for t in rep["tasks"]}
    return r


def main():
    a = figures(sys.argv[1])
    b = figures(sys.argv[2]) if len(sys.argv) > 2 else None
    for k, v in a.items():
        line = f"{k:44s} {v}"
        if b is not None:
            line += f"  |  {b[k]}  {'same' if b[k] == v else 'DIFFERS'}"
        print(line)


if __name__ == "__main__":
    main()
