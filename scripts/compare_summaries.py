#!/usr/bin/env python3
"""Prints every field that differs between two `bargepilot run` summary JSONs, ignoring the fields
that depend on the wall clock or the run folder. Exit 1 if any other field differs.
Usage: compare_summaries.py A/summary.json B/summary.json"""
import json
import sys

WALL = ("max_cycle_ms", "real_time_factor", "voyage_wall_time_s", "wall_time_s", "run_dir", "log",
        "analyze_command")


def flat(d, p=""):
    if isinstance(d, dict):
        return {k2: v2 for k, v in d.items() for k2, v2 in flat(v, f"{p}/{k}").items()}
    if isinstance(d, list):
        return {k2: v2 for i, v in enumerate(d) for k2, v2 in flat(v, f"{p}[{i}]").items()}
    return {p: d}


def main():
    a, b = (flat(json.load(open(f))) for f in sys.argv[1:3])
    diff = [k for k in sorted(set(a) | set(b))
            if a.get(k) != b.get(k) and not k.rsplit("/", 1)[-1] in WALL]
    for k in diff:
        print(f"{k}: {a.get(k)!r} != {b.get(k)!r}")
    print(f"compare_summaries: {len(a)} fields, {len(diff)} differ")
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main())
