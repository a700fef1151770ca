#!/usr/bin/python3
"""bench/multirate_work.py BED [TIME_STEP [SAFETY]]: the multi-rate work of a bed's contacts, counted
rather than timed (docs/multirate.md). Reads a crushbox bed file (docs/beds-and-resume.md), gives each
disc its level as the soft solver does (the least L at which TIME_STEP / 2^L is within SAFETY x
sqrt(m / k), m its mass at material.density 2500 kg/m^3 and 1 m thickness, at most 6 levels) and each
touching pair of discs the finer level of its two, and prints the contact evaluations one step takes
(a contact of level L is taken 2^L times) with the levels from the stiffest contact any disc makes
(the paper's: a wall's shear, 2 x 9.09e7 N/m; solver.multirate_by_contact: false) and from the
stiffest two discs make (2 x 5e7 N/m; true). Defaults: the soft paper set's 2e-6 s and 0.2. Contacts
with walls and piles are left out (their level is the same either way)."""
import math
import sys
from collections import defaultdict

KN_DISC, KN_WALL = 1e8, 1e9
WALL_K = 2 * KN_DISC * KN_WALL / (KN_DISC + KN_WALL)   # 2 x series shear, disc on wall
DISC_K = 2 * KN_DISC / 2                               # 2 x series shear, disc on disc


def discs(path):
    lines = open(path).read().split("\n")
    for k, line in enumerate(lines):
        if line.startswith("columns id"):
            count = int(lines[k - 1].split()[1])
            for row in lines[k + 1:k + 1 + count]:
                f = row.split()
                yield float(f[1]), float(f[2]), float(f[3])
            return
    sys.exit(f"{path}: no discs section")


def level(r, k, dt, safety):
    stable = safety * math.sqrt(2500 * math.pi * r * r / k)
    L = 0
    while L < 6 and dt / 2 ** L > stable:
        L += 1
    return L


def main():
    if len(sys.argv) not in (2, 3, 4):
        sys.exit(__doc__)
    dt = float(sys.argv[2]) if len(sys.argv) > 2 else 2e-6
    safety = float(sys.argv[3]) if len(sys.argv) > 3 else 0.2
    d = list(discs(sys.argv[1]))
    cell = 2 * max(r for _, _, r in d)
    grid = defaultdict(list)
    for i, (x, y, r) in enumerate(d):
        grid[(int(x // cell), int(y // cell))].append(i)
    pairs = []
    for (cx, cy), members in grid.items():
        for nx in (cx - 1, cx, cx + 1):
            for ny in (cy - 1, cy, cy + 1):
                for j in grid.get((nx, ny), ()):
                    for i in members:
                        if i < j and math.hypot(d[i][0] - d[j][0], d[i][1] - d[j][1]) < d[i][2] + d[j][2]:
                            pairs.append((i, j))
    print(f"{len(d)} discs, {len(pairs)} touching pairs, time step {dt:g} s, safety {safety:g}")
    print("| levels from | contacts by level (0, 1, ...) | finest | evaluations per step |")
    print("|---|---|---|---|")
    for name, k in (("the stiffest contact (false)", WALL_K), ("two discs' stiffest (true)", DISC_K)):
        lv = [level(r, k, dt, safety) for _, _, r in d]
        by = defaultdict(int)
        for i, j in pairs:
            by[max(lv[i], lv[j])] += 1
        top = max(by)
        work = sum(n * 2 ** L for L, n in by.items())
        print(f"| {name} | {', '.join(str(by[L]) for L in range(top + 1))} | {top} | {work} |")


main()
