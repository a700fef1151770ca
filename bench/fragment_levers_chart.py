#!/usr/bin/env python3
"""docs/fragment-levers.svg from bench/fragment_levers.sh's rows: for each way of handling the small
fragments, the total resistance and the crushes as ratios to the reference run on the same bed (mean
over the beds, bar +- the bed-to-bed standard error) against the time per cm of drive (the median of
its runs). Plain SVG text, no plotting package.

    python3 bench/fragment_levers_chart.py [bench/results/fragment_levers.csv] [docs/fragment-levers.svg]"""
import csv
import math
import sys

src = sys.argv[1] if len(sys.argv) > 1 else "bench/results/fragment_levers.csv"
dst = sys.argv[2] if len(sys.argv) > 2 else "docs/fragment-levers.svg"
REFERENCE = "gen5_reference"
COLOURS = {"cutoff0.9": "#7f8c8d", "gen5_scaled": "#e67e22", "comminution": "#8e44ad", "gen5_multirate": "#5dade2",
           "gen5_multirate_2e-6": "#2471a3", "gen5_multirate_judged": "#1e8449", "gen5_multirate_by_contact": "#7d3c98", "gen5_multirate_safety_0.4": "#d68910", "gen5_multirate_4e-6_0.4": "#7f8c8d", "gen5_multirate_4e-6_0.2": "#a04000", "gen5_multirate_4e-6_0.1": "#148f77", "gen5_multirate_auto_0.4": "#17202a", "gen5_reference": "#c0392b"}

rows = list(csv.DictReader(open(src)))
by = {(r["bed"], r["lever"]): r for r in rows}
beds = sorted({r["bed"] for r in rows})


def stats(xs):
    m = sum(xs) / len(xs)
    se = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1) / len(xs)) if len(xs) > 1 else 0.0
    return m, se


points = []   # lever, s per cm, (total ratio, se), (crush ratio, se)
for lever in COLOURS:
    pairs = [(by[(b, lever)], by[(b, REFERENCE)]) for b in beds if (b, lever) in by and (b, REFERENCE) in by]
    if not pairs:
        continue
    cost = sorted(float(a["s_per_cm"]) for a, _ in pairs)[len(pairs) // 2]
    total = stats([float(a["total_N"]) / float(r["total_N"]) for a, r in pairs])
    crush = stats([float(a["crushed"]) / float(r["crushed"]) for a, r in pairs])
    points.append((lever, cost, total, crush))

W, H, PAD = 360, 270, 56
x_lo, x_hi = math.log10(3), math.log10(300)


def panel(ox, title, pick):
    out = [f'<g transform="translate({ox},0)">', f'<text x="{W / 2}" y="18" text-anchor="middle" font-size="13">{title}</text>']
    y_lo, y_hi = 0.0, 1.4
    X = lambda v: PAD + (math.log10(v) - x_lo) / (x_hi - x_lo) * (W - PAD - 10)
    Y = lambda v: H - PAD + 10 - (v - y_lo) / (y_hi - y_lo) * (H - PAD - 20)
    out.append(f'<rect x="{PAD}" y="{Y(y_hi)}" width="{W - PAD - 10}" height="{Y(y_lo) - Y(y_hi)}" fill="none" stroke="#444"/>')
    for v in (3, 10, 30, 100, 300):
        out.append(f'<text x="{X(v)}" y="{Y(y_lo) + 16}" text-anchor="middle" font-size="11">{v}</text>')
    for v in (0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4):
        out.append(f'<text x="{PAD - 6}" y="{Y(v) + 4}" text-anchor="end" font-size="11">{v:.1f}</text>')
    out.append(f'<line x1="{PAD}" x2="{W - 10}" y1="{Y(1)}" y2="{Y(1)}" stroke="#999" stroke-dasharray="4 3"/>')
    out.append(f'<text x="{(PAD + W - 10) / 2}" y="{H - 14}" text-anchor="middle" font-size="11">wall time per cm of drive (s, one core)</text>')
    out.append(f'<text transform="translate(14,{(Y(y_lo) + Y(y_hi)) / 2}) rotate(-90)" text-anchor="middle" font-size="11">ratio to the reference (1 = reference)</text>')
    for lever, cost, total, crush in points:
        m, se = pick(total, crush)
        c = COLOURS[lever]
        out.append(f'<line x1="{X(cost)}" x2="{X(cost)}" y1="{Y(m - se)}" y2="{Y(m + se)}" stroke="{c}" stroke-width="2"/>')
        out.append(f'<circle cx="{X(cost)}" cy="{Y(m)}" r="4.5" fill="{c}"/>')
    out.append("</g>")
    return out


svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * W + 20}" height="{H + 20 + 18 * ((len(points) + 1) // 2)}" font-family="sans-serif">',
       '<rect width="100%" height="100%" fill="white"/>']
svg += panel(0, "total resistance / reference", lambda t, c: t)
svg += panel(W + 20, "crushes / reference", lambda t, c: c)
for i, (lever, *_rest) in enumerate(points):
    x, y = 60 + (i % 2) * (W + 20), H + 14 + 18 * (i // 2)
    svg.append(f'<circle cx="{x}" cy="{y - 4}" r="4.5" fill="{COLOURS[lever]}"/><text x="{x + 10}" y="{y}" font-size="12">{lever}</text>')
svg.append("</svg>")
open(dst, "w").write("\n".join(svg) + "\n")
print(f"wrote {dst}")
