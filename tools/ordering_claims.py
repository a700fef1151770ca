#!/usr/bin/env python3
"""The paper's ordering claims (Lobo-Guerrero & Vallejo 2007, Table 1) tested on a shape sweep:
reads groups.csv of `crushbox gather` (grouped by piles.0.shape) for one or more sweep folders and
prints, per method, the mean +- standard error of each figure per shape and whether each claim
(flat > open > triangular in total resistance; the same order in crushing) holds at two standard
errors of the difference: "yes" (difference > 2 se), "no" (difference < -2 se, the reverse holds),
"not resolved" (within 2 se).

    tools/ordering_claims.py LABEL=SWEEP_DIR [LABEL=SWEEP_DIR ...]
"""
import csv
import math
import sys

FIGURES = [("final_total_N", "total N"), ("final_tip_N", "tip N"), ("final_outer_shaft_N", "outer shaft N"),
           ("final_inner_shaft_N", "inner shaft N"), ("crushed", "crushed")]
SHAPES = ["flat", "open", "triangular"]


def read(folder):
    table = {}
    for r in csv.DictReader(open(folder + "/groups.csv")):
        se = float(r["stderr"]) if r["stderr"] else math.nan
        table[(r["piles.0.shape"], r["figure"])] = (float(r["mean"]), se, int(r["count"]))
    return table


def verdict(a, b):
    diff, se = a[0] - b[0], math.hypot(a[1], b[1])
    if not math.isfinite(se):
        return "one bed: no error"
    if diff > 2 * se:
        return f"yes ({diff / se:.1f} se)"
    if diff < -2 * se:
        return f"no, reversed ({diff / se:.1f} se)"
    return f"not resolved ({diff / se:+.1f} se)"


def fmt(x):
    return f"{x:,.0f}"


for arg in sys.argv[1:]:
    label, folder = arg.split("=", 1)
    t = read(folder)
    beds = max(t[(s, "final_total_N")][2] for s in SHAPES if (s, "final_total_N") in t)
    print(f"\n**{label}** ({beds} beds per shape, mean ± standard error):\n")
    print("| shape | " + " | ".join(name for _, name in FIGURES) + " |")
    print("|---|" + "---|" * len(FIGURES))
    for s in SHAPES:
        cells = []
        for f, _ in FIGURES:
            if (s, f) not in t:
                cells.append("-")
                continue
            m, se, n = t[(s, f)]
            cells.append(fmt(m) + (f" ± {fmt(se)}" if math.isfinite(se) else "") + ("" if n == beds else f" (n={n})"))
        print(f"| {s} | " + " | ".join(cells) + " |")
    print()
    for f, name in [("final_total_N", "total resistance"), ("crushed", "crushing")]:
        for hi, lo in [("flat", "open"), ("open", "triangular")]:
            if (hi, f) in t and (lo, f) in t:
                print(f"- {name}: {hi} > {lo}: {verdict(t[(hi, f)], t[(lo, f)])}")
