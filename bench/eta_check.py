#!/usr/bin/env python3
"""How right a drive's "time left" was: replays the progress line's estimate (src/run/progress.cpp,
time_left: left = c (L n + g L^2 / 2), c the wall time per particle-step so far, L the steps left,
n the particles now, g their growth per step since the drive began) from a finished run's
series.csv, at 10 %, 20 %, ... 90 % of its steps, against the wall time the run really took from
there, and the plain steps-left / steps-per-second estimate beside it. The particle-steps are summed
over series rows (one per output.series_every), not over every step as the program does.

    bench/eta_check.py RUN_DIR [RUN_DIR ...]
"""
import csv
import sys


def check(run):
    rows = list(csv.DictReader(open(run + "/series.csv")))
    if len(rows) < 20:
        print(f"{run}: too few rows")
        return
    s0, w0, n0 = int(rows[0]["step"]), float(rows[0]["wall_s"]), int(rows[0]["particles"])
    s_end, w_end = int(rows[-1]["step"]), float(rows[-1]["wall_s"])
    print(f"{run}: {s_end - s0} steps, {w_end - w0:.0f} s, particles {n0} -> {rows[-1]['particles']}")
    print("  at   actual left   estimate / actual   plain / actual")
    particle_steps, prev, marks = 0.0, s0, [m / 10 for m in range(1, 10)]
    for r in rows[1:]:
        s, n, w = int(r["step"]), int(r["particles"]), float(r["wall_s"])
        particle_steps += (s - prev) * n
        prev = s
        if not marks or (s - s0) / (s_end - s0) < marks[0]:
            continue
        mark = marks.pop(0)
        steps, left_steps, elapsed, actual = s - s0, s_end - s, w - w0, w_end - w
        cost, growth = elapsed / particle_steps, (n - n0) / steps
        estimate = cost * (left_steps * n + 0.5 * growth * left_steps ** 2)
        plain = left_steps * elapsed / steps
        print(f"  {mark:.0%}  {actual:8.0f} s   {estimate / actual:10.2f}          {plain / actual:8.2f}")


for run in sys.argv[1:]:
    check(run)
