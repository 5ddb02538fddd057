#!/usr/bin/python3
"""Report of bench/compare_perf.sh: frame times of an old and a new build, rounds alternating.

    compare_perf_report.py CSV MD CORES RENDERER OLD_BUILD NEW_BUILD

Per row (mode, step, skipping): each build's frame-time median over the rounds (each round's
value is already the median of its frames), new / old, and the run-to-run noise: the spread
(max - min) of a build's round medians relative to their median, the larger of the two builds.
A ratio inside 1 +- noise is no measurable change.
"""
import csv
import statistics
import sys

MODE_NAMES = {"composite": "composite", "mip": "MIP", "minip": "MinIP (slab)",
              "shaded": "shaded composite", "iso": "isosurface 300 HU"}


def main():
    path, md, cores, renderer, old_build, new_build = sys.argv[1:7]
    times = {}
    errors = {}
    order = []
    with open(path) as f:
        for row in csv.DictReader(f):
            key = (row["mode"], row["step_voxels"], row["skipping"])
            if key not in order:
                order.append(key)
            times.setdefault(key, {}).setdefault(row["build"], []).append(float(row["median_ms"]))
            errors.setdefault(key, {}).setdefault(row["build"], set()).add(row["rmse"])
    lines = [
        "# Frame times: old against new build, one session",
        "",
        f"Made by `bench/compare_perf.sh` (old `{old_build}`, new `{new_build}`) on {cores} cores, "
        f"renderer {renderer}. The real CT (512x512x269, 16 bit), our mapper only, frames "
        "812x812 turning 2 degrees per frame; each cell is the median over the rounds of a "
        "round's median frame time; rounds alternate old, new, old, new.",
        "",
        "| mode | step (voxels) | skipping | rounds | old ms | new ms | new / old | noise | same error |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    worst_noise = 0.0
    ratios = []
    for key in order:
        by_build = times[key]
        if "old" not in by_build or "new" not in by_build:
            continue
        o, n = statistics.median(by_build["old"]), statistics.median(by_build["new"])
        noise = max((max(v) - min(v)) / statistics.median(v) for v in by_build.values())
        worst_noise = max(worst_noise, noise)
        ratios.append(n / o)
        same = "yes" if errors[key]["old"] == errors[key]["new"] else "NO"
        mode, step, skipping = key
        lines.append(f"| {MODE_NAMES.get(mode, mode)} | {step} | {'on' if skipping == '1' else 'off'} | "
                     f"{len(by_build['old'])} | {o:.1f} | {n:.1f} | {n / o:.3f} | "
                     f"{100 * noise:.1f}% | {same} |")
    lines += ["", f"Median ratio new / old over the rows: {statistics.median(ratios):.3f}; "
              f"largest run-to-run noise of a row: {100 * worst_noise:.1f}%."]
    with open(md, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
