#!/usr/bin/env python3
"""Compares the outputs of two runs of the same steps: every JSON file (key by key, numbers
exactly) and every other text file (byte by byte), except what measures the run itself
rather than its result: times, timing statistics, memory, the report header's creation
time and tool, and the output folders' own paths.

usage: compare_outputs.py A B [--ignore-key KEY ...] [--ignore-file GLOB ...]
Exit 0 when equal; otherwise each difference is printed and the exit code is 1."""
import argparse
import fnmatch
import json
import os
import sys

# Keys whose values are wall-clock times or durations of this run (not its result).
TIMING_KEYS = {
    "created", "tool", "timing", "timing_ms", "seconds", "wall_time_s", "replay_s", "load_s", "index_build_s",
    "compute_ms", "mapping_s", "beams_per_s", "peak_rss_mb", "build_s", "timings", "duration_s", "index_cache",
    "applied_at", "latency_s", "update_ms_median", "update_ms_p95", "found_at",
}
BINARY = {".bag", ".pcd", ".png", ".pgm", ".adit-index"}


def differences(a, b, path, ignore, roots):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k in ignore:
                continue
            if k not in a or k not in b:
                yield f"{path}.{k}: only in {'B' if k not in a else 'A'}"
                continue
            yield from differences(a[k], b[k], f"{path}.{k}", ignore, roots)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            yield f"{path}: {len(a)} items against {len(b)}"
            return
        for i, (x, y) in enumerate(zip(a, b)):
            yield from differences(x, y, f"{path}[{i}]", ignore, roots)
    elif isinstance(a, str) and isinstance(b, str):
        if a.replace(roots[0], "<out>") != b.replace(roots[1], "<out>"):
            yield f"{path}: {a!r} against {b!r}"
    elif a != b:
        yield f"{path}: {a!r} against {b!r}"


def files(root):
    for d, _, names in os.walk(root):
        for n in names:
            yield os.path.relpath(os.path.join(d, n), root)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--ignore-key", action="append", default=[])
    ap.add_argument("--ignore-file", action="append", default=[])
    args = ap.parse_args()
    ignore = TIMING_KEYS | set(args.ignore_key)
    roots = (os.path.abspath(args.a), os.path.abspath(args.b))
    skip = lambda f: any(fnmatch.fnmatch(f, g) for g in args.ignore_file) or os.path.splitext(f)[1] in BINARY
    fa = {f for f in files(args.a) if not skip(f)}
    fb = {f for f in files(args.b) if not skip(f)}
    out = [f"{f}: only in {'A' if f in fa else 'B'}" for f in sorted(fa ^ fb)]
    for f in sorted(fa & fb):
        pa, pb = os.path.join(args.a, f), os.path.join(args.b, f)
        if f.endswith(".json"):
            with open(pa) as x, open(pb) as y:
                out += [f"{f}: {d}" for d in differences(json.load(x), json.load(y), "", ignore, roots)]
        else:
            with open(pa, "rb") as x, open(pb, "rb") as y:
                ta, tb = x.read(), y.read()
            if ta.replace(roots[0].encode(), b"<out>") != tb.replace(roots[1].encode(), b"<out>"):
                out.append(f"{f}: the contents differ")
    for line in out:
        print(line)
    return 1 if out else 0


if __name__ == "__main__":
    sys.exit(main())
