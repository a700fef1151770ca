#!/usr/bin/env python3
"""The fragment levers' table (docs/multirate.md) from bench/fragment_levers.sh's results.csv: for each
lever, the mean total resistance over the last window, its ratio to the reference run on the same bed
and the crushes' ratio (mean +- bed-to-bed standard error over the beds that have both), the highest
generation, the particles at the end, and the time per cm of drive.

    bench/fragment_levers_table.py [results.csv] [--reference gen5_reference]
"""
import csv
import math
import sys

LEVERS = {
    "cutoff0.9": "fragments under 0.9 mm dropped, own inertia, 2e-6 s",
    "gen5_scaled": "fifth generation, under 0.9 mm with a 0.9 mm disc's inertia, 2e-6 s",
    "comminution": "nothing under 0.54 mm breaks, scaled inertia, 2e-6 s",
    "gen5_multirate": "fifth generation, own inertia, multi-rate, auto step (3.9e-6 s)",
    "gen5_multirate_2e-6": "fifth generation, own inertia, multi-rate, 2e-6 s",
    "gen5_multirate_judged": "the same, finer discs judged at their own sub-steps",
    "gen5_multirate_by_contact": "the same, each disc-disc contact at its own stiffness's level (multirate_by_contact)",
    "gen5_multirate_safety_0.4": "the same as by contact, levels from 0.4 of each disc's critical step (solver.safety 0.4)",
    "gen5_multirate_4e-6_0.4": "safety 0.4 at 4e-6 s (0.2 of a 3 mm disc's critical step)",
    "gen5_multirate_4e-6_0.2": "4e-6 s at safety 0.2 (the 3 mm discs' pile contacts on level 1, 2e-6 s)",
    "gen5_multirate_4e-6_0.1": "4e-6 s at safety 0.1 (the 3 mm discs on level 1, 2e-6 s; breakage pass and contact search every 4e-6 s)",
    "gen5_multirate_auto_0.4": "safety 0.4 at the automatic step (7.9e-6 s: 0.4 of a 3 mm disc's critical step)",
    "gen5_reference": "fifth generation, own inertia, one rate, 0.2 of the lightest critical step",
}


def mean_se(values):
    n = len(values)
    if n == 0:
        return float("nan"), float("nan")
    m = sum(values) / n
    if n < 2:
        return m, float("nan")
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1) / n)


def pm(values, digits=2):
    m, se = mean_se(values)
    if math.isnan(se):
        return f"{m:.{digits}f}"
    return f"{m:.{digits}f} ± {se:.{digits}f}"


def main(argv):
    path = "bench/results/fragment_levers.csv"
    reference = "gen5_reference"
    args = iter(argv)
    for a in args:
        if a == "--reference":
            reference = next(args)
        else:
            path = a
    rows = list(csv.DictReader(open(path)))
    by = {(r["bed"], r["lever"]): r for r in rows}
    beds = sorted({r["bed"] for r in rows})
    print(f"| lever | beds | total (kN/m) | total / reference | crushes / reference | generation | particles | s per cm |")
    print("|---|---|---|---|---|---|---|---|")
    for lever in [l for l in LEVERS if any(k[1] == l for k in by)]:
        mine = [by[(b, lever)] for b in beds if (b, lever) in by]
        pairs = [(by[(b, lever)], by[(b, reference)]) for b in beds if (b, lever) in by and (b, reference) in by]
        total = [float(r["total_N"]) / 1e3 for r in mine]
        force_ratio = [float(a["total_N"]) / float(r["total_N"]) for a, r in pairs]
        crush_ratio = [float(a["crushed"]) / float(r["crushed"]) for a, r in pairs]
        gens = sorted({int(r["max_generation"]) for r in mine})
        particles = [float(r["particles_end"]) for r in mine]
        cost = [float(r["s_per_cm"]) for r in mine]
        cost_text = f"{min(cost):.1f}" if min(cost) == max(cost) else f"{min(cost):.1f}-{max(cost):.1f}"
        gen = str(gens[0]) if len(gens) == 1 else f"{gens[0]}-{gens[-1]}"
        print(f"| {lever}: {LEVERS[lever]} | {len(mine)} | {pm(total, 1)} | {pm(force_ratio)} | {pm(crush_ratio)} | "
              f"{gen} | {mean_se(particles)[0]:.0f} | {cost_text} |")


if __name__ == "__main__":
    main(sys.argv[1:])
