#!/usr/bin/env python3
"""How right a drive's "time left" was: replays the progress line's estimate (src/run/progress.cpp,
time_left: left = c (L n + g L^2 / 2), c the wall time per particle-step so far, L the steps left,
n the particles now, g their growth per step since the drive began) from a finished run's
series.csv, at 10 %, 20 %, ... 90 % of its steps, against the wall time the run really took from
there, and the plain steps-left / steps-per-second estimate beside it. The particle-steps are summed
over series rows (one per output.series_every), not over every step as the program does.

Two alternatives the program does not use are printed beside it, to compare: "recent" takes c over
the last 30 % of the steps so far instead of all of them; "linear" fits the wall time per step as
p + q n (least squares over the rows so far, q >= 0) and sums it over the steps left with n growing
at g.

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
    print("  at   actual left   estimate / actual   plain / actual   recent / actual   linear / actual")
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
        recent = recent_cost(rows, s0 + 0.7 * steps, r) * (left_steps * n + 0.5 * growth * left_steps ** 2)
        p, q = per_step_fit(rows, r)
        linear = left_steps * (p + q * n) + 0.5 * q * growth * left_steps ** 2
        print(f"  {mark:.0%}  {actual:8.0f} s   {estimate / actual:10.2f}          {plain / actual:8.2f}"
              f"         {recent / actual:8.2f}          {linear / actual:8.2f}")


def recent_cost(rows, from_step, last):
    """Wall time per particle-step over the rows after from_step, up to the row `last`."""
    wall, particle_steps, prev = None, 0.0, None
    for r in rows:
        s, n = int(r["step"]), int(r["particles"])
        if prev is not None and s > from_step:
            if wall is None:
                wall = float(prev["wall_s"])
            particle_steps += (s - int(prev["step"])) * n
        prev = r
        if r is last:
            break
    return (float(last["wall_s"]) - wall) / particle_steps if particle_steps > 0 else 0.0


def per_step_fit(rows, last):
    """Least squares of the wall time per step against the particle count, rows weighted by their steps."""
    xs, ys, ws = [], [], []
    for a, b in zip(rows, rows[1:]):
        ds = int(b["step"]) - int(a["step"])
        if ds > 0:
            xs.append(int(b["particles"]))
            ys.append((float(b["wall_s"]) - float(a["wall_s"])) / ds)
            ws.append(ds)
        if b is last:
            break
    total = sum(ws)
    mx = sum(w * x for w, x in zip(ws, xs)) / total
    my = sum(w * y for w, y in zip(ws, ys)) / total
    vx = sum(w * (x - mx) ** 2 for w, x in zip(ws, xs)) / total
    q = sum(w * (x - mx) * (y - my) for w, x, y in zip(ws, xs, ys)) / total / vx if vx > 0 else 0.0
    q = max(q, 0.0)
    return my - q * mx, q


for run in sys.argv[1:]:
    check(run)
