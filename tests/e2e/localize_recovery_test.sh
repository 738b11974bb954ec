#!/usr/bin/env bash
# AMCL recovery end to end on simulated logs (each simulated once, cached in the build
# tree): the kidnapped vehicle (rp_kidnap, teleported 29 m) and a start without an initial
# pose must both be recovered within 5 s; the LHD loading with its front 2D LiDAR half
# blocked by the bucket (rp_loading_occluded) must stay localized throughout.
set -euo pipefail
root=$1 build=$2 out=$3
adit="$build/app/adit"
rm -rf "$out"
mkdir -p "$out"
kid=$("$adit" simulate "$root/sample_logs/rp_kidnap.yaml" --cache "$build/sample_cache" | tail -1)
occ=$("$adit" simulate "$root/sample_logs/rp_loading_occluded.yaml" --cache "$build/sample_cache" | tail -1)
"$adit" localize "$kid/log.bag" --map "$kid/truth_map.yaml" --initial-pose-from "$kid" --truth "$kid" --out "$out/kidnap"
"$adit" localize "$kid/log.bag" --map "$kid/truth_map.yaml" --truth "$kid" --out "$out/global"
"$adit" localize "$occ/log.bag" --map "$occ/truth_map.yaml" --initial-pose-from "$occ" --truth "$occ" --out "$out/occluded"
/usr/bin/python3 - "$out" "$kid" <<'PY'
import json, sys
out, kid = sys.argv[1:]
teleport = [e for e in json.load(open(f"{kid}/manifest.json"))["events"] if e["type"] == "teleport"][0]
def report(run):
    return json.load(open(f"{out}/{run}/localize.json"))
def episodes(run, after, before):
    return [e for e in report(run)["accuracy"]["episodes"] if after <= e["start_s"] < before]
# Kidnapped: one delocalization, detected and recovered within 5 s of the teleport.
k = report("kidnap")
assert k["events"]["delocalized"] >= 1, k["events"]
late = episodes("kidnap", 5, 1e9)
assert len(late) == 1 and late[0]["end_s"] - late[0]["start_s"] < 5.0, late
assert k["accuracy"]["tracking_position_rmse_m"] < 0.2, k["accuracy"]
# Global localization at start-up: the error is below 0.5 m within 5 s.
early = episodes("global", 0, 5)
assert all(e["end_s"] < 5.0 for e in early), early
# Bucket occlusion while loading: never off by more than 0.5 m, never delocalized.
o = report("occluded")
assert o["accuracy"]["episodes"] == [] and o["events"]["delocalized"] == 0, (o["accuracy"], o["events"])
print("recovery: kidnap", round(late[0]["end_s"] - late[0]["start_s"], 2), "s; occluded max error",
      round(o["accuracy"]["position_max_m"], 3), "m")
PY
