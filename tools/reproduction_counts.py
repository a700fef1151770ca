#!/usr/bin/env python3
"""The crushing counts of the paper runs, for docs/reproduction.md (tools/reproduce.sh calls it):
per pile, the particle count against depth (the paper's Figs. 5 and 12), the discs per generation at
the end, and the fines against the crushes: how many crushes kept all eight fragments and dropped
exactly the paper's 1/6 of their parent (Fig. 1c), and the fines' mass against 1/6 of all crushed
parents'.

    tools/reproduction_counts.py LABEL=RUN_FOLDER ...
"""
import csv
import math
import os
import sys

DENSITY_X_THICKNESS = None   # read from run.yaml (material.density x material.thickness)


def run_yaml_number(folder, key):
    for line in open(os.path.join(folder, "run.yaml")):
        k, _, v = line.strip().partition(": ")
        if k == key:
            return float(v)
    return None


def pile_names(series):
    names = []
    for r in series:
        if r["pile"] not in names:
            names.append(r["pile"])
    return names


def generation_counts(folder):
    counts = {}
    for r in csv.DictReader(open(os.path.join(folder, "particles_final.csv"))):
        g = int(r["generation"])
        counts[g] = counts.get(g, 0) + 1
    return counts


def main(argv):
    runs = [a.split("=", 1) for a in argv]
    print("### Particles against depth (the paper's Figs. 5 and 12)")
    print()
    print("Particles in the box when the pile's tip reached each depth (series.csv), from the bed's count at the start.")
    print()
    depths = [0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45]
    print("| run | pile | " + " | ".join(f"{100 * d:g} cm" for d in depths) + " |")
    print("|---|---|" + "---|" * len(depths))
    for label, folder in runs:
        path = os.path.join(folder, "series.csv")
        if not os.path.exists(path):
            print(f"| {label} | not run |" + " |" * len(depths))
            continue
        series = list(csv.DictReader(open(path)))
        for pile in pile_names(series):
            rows = [r for r in series if r["pile"] == pile]
            cells = []
            for d in depths:
                at = [r for r in rows if float(r["depth_m"]) >= d - 1e-9]
                cells.append(at[0]["particles"] if at and float(rows[-1]["depth_m"]) >= d - 1e-3 else "")
            print(f"| {label} | {pile} | " + " | ".join(cells) + " |")
    print()
    print("### Discs per generation at the end, and the fines")
    print()
    print("Generation 0 are the bed's discs. A crush that keeps all eight fragments drops 1/6 of its parent's mass")
    print("(crush_events.csv `fines_kg`, to rounding); one whose smallest fragments would be under")
    print("`breakage.min_fragment_radius` drops those too. Fines are kg per m of thickness.")
    print()
    print("| run | discs per generation (0, 1, 2, ...) | crushes | of them all eight kept, fines = 1/6 to 1e-9 | fines (kg/m) | fines / (1/6 of the crushed parents) |")
    print("|---|---|---|---|---|---|")
    for label, folder in runs:
        path = os.path.join(folder, "crush_events.csv")
        if not os.path.exists(path):
            print(f"| {label} | not run | | | | |")
            continue
        areal = run_yaml_number(folder, "density") * run_yaml_number(folder, "thickness")
        crushes = list(csv.DictReader(open(path)))
        exact = 0
        fines = sixth = 0.0
        for c in crushes:
            parent = areal * math.pi * float(c["radius_m"]) ** 2
            f = float(c["fines_kg"])
            fines += f
            sixth += parent / 6
            if int(c["fragments"]) == 8 and abs(f - parent / 6) <= 1e-9 * parent:
                exact += 1
        if os.path.exists(os.path.join(folder, "particles_final.csv")):
            counts = generation_counts(folder)
            per_gen = ", ".join(str(counts.get(g, 0)) for g in range(max(counts) + 1))
        else:
            per_gen = "(run not finished)"
        ratio = f"{fines / sixth:.3f}" if sixth > 0 else "-"
        print(f"| {label} | {per_gen} | {len(crushes)} | {exact} | {fines:.4g} | {ratio} |")


if __name__ == "__main__":
    main(sys.argv[1:])
