#!/usr/bin/env python3
"""Two sweep tables side by side, run by run (e.g. the two drive speeds of docs/reproduction.md): for each run
folder finished in both (exit status 0), a figure's value in A, in B, and B / A. The tables are
sweep.csv files of `crushbox gather` (a sweep folder's or a study's, e.g. one from `git show
COMMIT:studies/paper/shapes_soft/sweep.csv`).

    bench/compare_sweeps.py A.csv B.csv [--figures final_total_N,crushed,...] [--labels A,B]
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from paper_tables import finished_rows  # noqa: E402  (one home for "a run finished")

FIGURES = ["final_total_N", "final_tip_N", "crushed", "particles_end", "max_generation", "wall_s"]


def finished(path):
    return {r["folder"]: r for r in finished_rows(path)}


def cell(v):
    x = float(v)
    return f"{x / 1000:.1f}k" if abs(x) >= 10000 else f"{x:g}"


def main(argv):
    args, figures, labels = [], FIGURES, ["A", "B"]
    k = 0
    while k < len(argv):
        if argv[k] in ("--figures", "--labels"):
            if k + 1 == len(argv):
                sys.exit(f"compare_sweeps: {argv[k]} needs a comma-separated list\n{__doc__}")
            values = argv[k + 1].split(",")
            if argv[k] == "--labels" and len(values) != 2:
                sys.exit(f"compare_sweeps: --labels needs two names, A,B (got {argv[k + 1]})")
            if argv[k] == "--figures":
                figures = values
            else:
                labels = values
            k += 2
        else:
            args.append(argv[k])
            k += 1
    if len(args) != 2:
        sys.exit(__doc__)
    a, b = finished(args[0]), finished(args[1])
    both = [f for f in a if f in b]
    unknown = [f for f in figures if both and f not in a[both[0]]]
    if unknown:
        sys.exit(f"compare_sweeps: no column {', '.join(unknown)} in {args[0]} (columns: {', '.join(a[both[0]])})")
    print("| run | " + " | ".join(f"{f}: {labels[0]}, {labels[1]}, ratio" for f in figures) + " |")
    print("|---|" + "---|" * len(figures))
    for folder in both:
        cells = []
        for f in figures:
            x, y = float(a[folder][f]), float(b[folder][f])
            cells.append(f"{cell(x)}, {cell(y)}, {y / x:.2f}" if x else f"{cell(x)}, {cell(y)}, -")
        print(f"| {folder} | " + " | ".join(cells) + " |")


main(sys.argv[1:])
