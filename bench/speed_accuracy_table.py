#!/usr/bin/env python3
"""The speed/accuracy tables of docs/speed-accuracy.md from build/speed_accuracy's results: each family's
converged reference and what halving its step changes (speed_accuracy_reference.csv), every setting's
error against its family's reference (speed_accuracy.csv), and the two methods' references on the same
box2d beds (speed_accuracy_runs.csv).

    bench/speed_accuracy_table.py [bench/results]
"""
import csv
import os
import sys

FAMILIES = {
    "box2d": "box2d, one-step load (breakage.load_window 0)",
    "box2d_window": "box2d, load window of one contact time (the default)",
    "soft": "soft, local damping 0.7",
}


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(text, fmt):
    return fmt.format(float(text)) if text not in ("", None) else "-"


def pct(text):
    return num(text, "{:.1%}").replace("%", " %")


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "bench/results"
    refs = rows(os.path.join(folder, "speed_accuracy_reference.csv"))
    print("| family | crushes | bed-to-bed spread | halving the step changes it by | total resistance (N) | spread | halving changes it by |")
    print("|---|---|---|---|---|---|---|")
    for r in refs:
        print(f"| {FAMILIES.get(r['method'], r['method'])} | {num(r['reference_crushed_mean'], '{:.0f}')} | {pct(r['crushed_bed_spread'])} | "
              f"**{pct(r['refined_crushed_change'])}** | {num(r['reference_total_N_mean'], '{:,.0f}')} | {pct(r['total_bed_spread'])} | "
              f"**{pct(r['refined_total_change'])}** |")
    print()
    print("| setting | dt (s) | iterations | median wall (s) | crush error mean [min, max] | resistance error mean [min, max] | failed |")
    print("|---|---|---|---|---|---|---|")
    for s in rows(os.path.join(folder, "speed_accuracy.csv")):
        its = f"{s['velocity_iterations']}/{s['position_iterations']}" if s["velocity_iterations"] else "-"
        band = lambda k: f"{num(s[k + '_mean'], '{:.3f}')} [{num(s[k + '_min'], '{:.3f}')}, {num(s[k + '_max'], '{:.3f}')}]"
        print(f"| {s['setting']} | {float(s['time_step']):.3g} | {its} | {num(s['median_wall_s'], '{:.1f}')} | {band('err_crushed')} | "
              f"{band('err_total')} | {s['failed']}/{s['beds']} |")
    print()
    # the converged answers on the same grains: each bed's reference runs
    runs = [r for r in rows(os.path.join(folder, "speed_accuracy_runs.csv")) if r["status"] == "ok"]
    print("| on the box2d beds | seed | crushes | total resistance (N) |")
    print("|---|---|---|---|")
    for name in ("box2d_window_reference", "soft_reference_on_box2d_beds"):
        for r in runs:
            if r["setting"] == name:
                print(f"| {name} | {r['seed']} | {float(r['crushed']):.0f} | {float(r['total_N']):,.0f} |")


if __name__ == "__main__":
    main()
