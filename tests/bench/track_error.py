#!/usr/bin/env python3
"""Planar error of an estimated path against a reference path, both TUM files in one frame
(no alignment), at the estimate's stamps (the reference is interpolated linearly; poses more
than --max-gap s from a reference pose are skipped).

Prints one JSON object:
  poses, settle_s, settle_m   when the estimate settles: from that pose on, every position
                              error is under --settle-m and every heading error under
                              --settle-deg (null if it never does); seconds since the
                              reference's first pose, metres the reference drives until then,
                              seconds it drives (faster than 5 cm/s) until then
  rmse_m, max_m               position error over the settled poses
  heading_rmse_deg            heading error over the settled poses
  final_m                     position error of the last pose
Used by mrpt_localization.sh to measure Adit and MRPT with one yardstick.
"""
import argparse
import bisect
import json
import math


def read_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line[0] == "#":
                continue
            t, x, y, _z, qx, qy, qz, qw = (float(v) for v in line.split()[:8])
            yaw = math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
            rows.append((t, x, y, yaw))
    rows.sort()
    return rows


def angle_diff(a, b):
    return (a - b + math.pi) % (2 * math.pi) - math.pi


def reference_at(ref, stamps, t, max_gap):
    i = bisect.bisect_left(stamps, t)
    if i < len(ref) and abs(ref[i][0] - t) < 1e-6:
        return ref[i][1:]
    if i == 0 or i == len(ref):
        return None
    a, b = ref[i - 1], ref[i]
    if min(t - a[0], b[0] - t) > max_gap:
        return None
    s = (t - a[0]) / (b[0] - a[0])
    return (a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]), a[3] + s * angle_diff(b[3], a[3]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("reference")
    ap.add_argument("estimate")
    ap.add_argument("--settle-m", type=float, default=0.3)
    ap.add_argument("--settle-deg", type=float, default=10.0)
    ap.add_argument("--max-gap", type=float, default=0.5)
    a = ap.parse_args()
    ref, est = read_tum(a.reference), read_tum(a.estimate)
    stamps = [r[0] for r in ref]
    pairs = []  # (t, position error, heading error, reference x, y)
    for t, x, y, yaw in est:
        r = reference_at(ref, stamps, t, a.max_gap)
        if r is not None:
            pairs.append((t, math.hypot(x - r[0], y - r[1]), abs(angle_diff(yaw, r[2])), r[0], r[1]))
    out = {"poses": len(pairs), "settle_s": None, "settle_m": None, "settle_driving_s": None, "rmse_m": None, "max_m": None,
           "heading_rmse_deg": None, "final_m": pairs[-1][1] if pairs else None}
    settle_deg = math.radians(a.settle_deg)
    first = len(pairs)
    while first > 0 and pairs[first - 1][1] < a.settle_m and pairs[first - 1][2] < settle_deg:
        first -= 1
    if first < len(pairs):
        t_settle = pairs[first][0]
        driven = sum(math.hypot(ref[i][1] - ref[i - 1][1], ref[i][2] - ref[i - 1][2])
                     for i in range(1, len(ref)) if ref[i][0] <= t_settle)
        settled = pairs[first:]
        # Seconds of driving before it settled: reference motion faster than 5 cm/s.
        driving = sum(ref[i][0] - ref[i - 1][0] for i in range(1, len(ref)) if ref[i][0] <= t_settle and
                      math.hypot(ref[i][1] - ref[i - 1][1], ref[i][2] - ref[i - 1][2]) > 0.05 * (ref[i][0] - ref[i - 1][0]))
        out.update(settle_s=t_settle - ref[0][0], settle_m=driven, settle_driving_s=driving,
                   rmse_m=math.sqrt(sum(p[1] ** 2 for p in settled) / len(settled)),
                   max_m=max(p[1] for p in settled),
                   heading_rmse_deg=math.degrees(math.sqrt(sum(p[2] ** 2 for p in settled) / len(settled))))
    print(json.dumps(out))


if __name__ == "__main__":
    main()
