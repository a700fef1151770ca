#!/usr/bin/env python3
"""crushbox's soft method and LAMMPS side by side (bench/lammps/README.md).

Drives the same flat pile into the same bed with both programs under the same contact law
(linear springs, Coulomb friction, normal viscous damping, no local damping, breakage off),
then prints the two resistance-depth curves' means over the last 5 cm with their standard
errors and each program's particle-steps per second. Python 3 standard library only.
"""
import argparse
import math
import os
import re
import subprocess
import sys
import time

# crushbox's defaults (docs/scenario-keys.md), which the drive scenario does not change
DENSITY = 2500.0          # kg/m^3; discs 1 m thick, so mass = DENSITY pi r^2
DISC_K = 1.0e8            # N/m, material.normal_stiffness = shear_stiffness
WALL_K = 1.0e9            # N/m, container and pile normal_stiffness = shear_stiffness
FRICTION = 0.7            # discs, container and pile
GRAVITY = 9.81            # m/s^2
PILE_WIDTH = 0.03         # m
PILE_LENGTH = 0.60        # m
START_GAP = 0.002         # m
SERIES_EVERY = 0.001      # m of advance per series row


def series(ka, kb):
    return ka * kb / (ka + kb)


def read_bed(path):
    """A crushbox-bed 1 file (src/files/bed_file.hpp): container size and discs."""
    with open(path) as f:
        lines = [ln.split() for ln in f if ln.strip()]
    if lines[0][:2] != ["crushbox-bed", "1"]:
        sys.exit(f"{path}: not a crushbox-bed 1 file")
    width, height = float(lines[1][1]), float(lines[1][2])
    n = int(lines[3][1])
    discs = []
    for fields in lines[5:5 + n]:
        i, x, y, r, _gen, vx, vy, w = fields
        discs.append((int(i), float(x), float(y), float(r), float(vx), float(vy), float(w)))
    if lines[5 + n] != ["end", str(n)]:
        sys.exit(f"{path}: truncated bed")
    return width, height, discs


def law(discs, safety, z):
    """The contact law both programs get, and the time step (crushbox's time_step: auto rule)."""
    r_min = min(d[3] for d in discs)
    m_min = DENSITY * math.pi * r_min ** 2
    kn_dd, kn_dw = series(DISC_K, DISC_K), series(DISC_K, WALL_K)
    # src/physics/critical_time_step.hpp: the largest of normal and twice the shear series stiffness
    k_stiffest = max(kn_dd, kn_dw, 2 * series(DISC_K, DISC_K), 2 * series(DISC_K, WALL_K))
    dt = safety * math.sqrt(m_min / k_stiffest)
    # crushbox's dashpot c = 2 z sqrt(m_eff kn); LAMMPS's is m_eff gamma_n, so gamma_n = 2 z sqrt(kn / m_eff),
    # exact for discs of one size (m_eff = m/2 between discs, m against a wall or the pile)
    m = DENSITY * math.pi * discs[0][3] ** 2
    return {
        "dt": dt, "kn_dd": kn_dd, "kn_dw": kn_dw,
        "gamman_dd": 2 * z * math.sqrt(kn_dd / (m / 2)),
        "gamman_dw": 2 * z * math.sqrt(kn_dw / m),
        "one_size": all(abs(d[3] - discs[0][3]) < 1e-12 for d in discs),
    }


def write_data(path, width, height, top, discs):
    """LAMMPS data file, atom_style sphere (columns: id type diameter density x y z)."""
    with open(path, "w") as f:
        f.write("crushbox bed as LAMMPS spheres, each as heavy as a crushbox disc 1 m thick\n\n")
        f.write(f"{len(discs)} atoms\n1 atom types\n\n")
        f.write(f"0 {width!r} xlo xhi\n0 {top!r} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n")
        for k, (_i, x, y, r, *_v) in enumerate(discs, 1):
            # 4/3 pi r^3 rho = DENSITY pi r^2 (the mass of a disc 1 m thick)
            f.write(f"{k} 1 {2 * r!r} {0.75 * DENSITY / r!r} {x!r} {y!r} 0\n")
        f.write("\nVelocities\n\n")
        for k, (_i, _x, _y, _r, vx, vy, w) in enumerate(discs, 1):
            f.write(f"{k} {vx!r} {vy!r} 0 0 0 {w!r}\n")


DECK = """# written by bench/lammps/side_by_side.py: crushbox's soft-method drive under LAMMPS
units           si
dimension       2
atom_style      sphere
boundary        f f p
newton          off
comm_modify     vel yes
read_data       bed.data
# crushbox's discs are 1 m thick: mass per metre = density pi r^2; the data file's density column
# makes LAMMPS's sphere mass 4/3 pi r^3 rho equal to it, and nve/sphere disc gives I = m r^2 / 2
variable        total_mass equal mass(all)
print           "total mass ${{total_mass}} kg (crushbox: {total_mass:.10g} kg)"

pair_style      gran/hooke/history {kn_dd:.10g} {kn_dd:.10g} {gamman_dd:.10g} 0 {mu} 0
pair_coeff      * *
neighbor        {skin:.6g} bin
neigh_modify    delay 0 every 1 check yes
timestep        {dt:.10g}

fix             gravity all gravity {g} vector 0 -1 0
fix             sides all wall/gran hooke/history {kn_dw:.10g} {kn_dw:.10g} {gamman_dw:.10g} 0 {mu} 0 xplane 0 {width!r}
fix             floor all wall/gran hooke/history {kn_dw:.10g} {kn_dw:.10g} {gamman_dw:.10g} 0 {mu} 0 yplane 0 NULL
# the pile: the outside of a block (side out) moving down {advance:.10g} m per step (crushbox: piles.0.advance_per_step)
variable        pile_dy equal -{advance:.10g}*step
region          pile block {x_lo!r} {x_hi!r} {tip!r} {top_pile!r} INF INF move NULL v_pile_dy NULL side out units box
fix             pile all wall/gran/region hooke/history {kn_dw:.10g} {kn_dw:.10g} {gamman_dw:.10g} 0 {mu} 0 region pile contacts
# resistance = the vertical force of the discs on the pile = minus the pile's force on the discs
compute         pile_fy all reduce sum f_pile[3]
variable        resistance equal -c_pile_fy
fix             rows all ave/time 1 {row_steps} {row_steps} v_resistance file pile.txt
fix             move all nve/sphere disc
fix             plane all enforce2d
thermo          1000
thermo_style    custom step atoms v_resistance
thermo_modify   lost error
reset_timestep  0
run             {steps}
"""


def run_crushbox(args, work, width, height, dt):
    out = os.path.join(work, "crushbox")
    cmd = [args.crushbox, "run", os.path.join(os.path.dirname(__file__), "drive.yaml"), "--out", out, "--quiet",
           "--set", f"sample.bed={os.path.abspath(args.bed)}",
           "--set", f"container.width={width!r}", "--set", f"container.height={height!r}",
           "--set", f"piles.0.x={width / 2!r}", "--set", f"piles.0.depth={args.depth!r}",
           "--set", f"piles.0.advance_per_step={args.advance!r}",
           "--set", f"solver.time_step={dt!r}", "--set", f"solver.viscous_damping={args.viscous_damping!r}"]
    print("crushbox:", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    rows = []
    with open(os.path.join(out, "series.csv")) as f:
        head = f.readline().strip().split(",")
        for ln in f:
            rows.append(dict(zip(head, ln.strip().split(","))))
    first = rows[0]
    surface = float(first["tip_elevation_m"]) + float(first["depth_m"])
    curve = [(float(r["depth_m"]), float(r["total_N"])) for r in rows]
    steps = int(rows[-1]["step"]) - int(rows[0]["step"])
    wall = float(rows[-1]["wall_s"]) - float(rows[0]["wall_s"])
    return {"curve": curve, "surface": surface, "steps": int(rows[-1]["step"]),
            "rate": steps * int(rows[-1]["particles"]) / wall, "stepping_s": wall, "rate_steps": steps}


def run_lammps(args, work, width, height, discs, law_, surface, steps):
    out = os.path.join(work, "lammps")
    os.makedirs(out, exist_ok=True)
    tip = surface + START_GAP
    top = max(height, tip + PILE_LENGTH) + 0.05
    write_data(os.path.join(out, "bed.data"), width, height, top, discs)
    row_steps = int(round(SERIES_EVERY / args.advance))
    deck = DECK.format(density=DENSITY, total_mass=sum(DENSITY * math.pi * d[3] ** 2 for d in discs),
                       mu=FRICTION, skin=0.5 * min(d[3] for d in discs), g=GRAVITY, width=width,
                       advance=args.advance, x_lo=width / 2 - PILE_WIDTH / 2, x_hi=width / 2 + PILE_WIDTH / 2,
                       tip=tip, top_pile=tip + PILE_LENGTH, row_steps=row_steps, steps=steps, **law_)
    with open(os.path.join(out, "in.drive"), "w") as f:
        f.write(deck)
    print(f"lammps: {args.lmp} -in in.drive (in {out})", flush=True)
    with open(os.path.join(out, "screen.txt"), "w") as screen:
        subprocess.run([args.lmp, "-in", "in.drive", "-log", "log.lammps"], cwd=out, check=True, stdout=screen,
                       env=dict(os.environ, OMP_NUM_THREADS="1"))
    log = open(os.path.join(out, "log.lammps")).read()
    mass = re.search(r"total mass ([0-9.eE+-]+) kg \(crushbox: ([0-9.eE+-]+) kg\)", log)
    if not mass or abs(float(mass.group(1)) / float(mass.group(2)) - 1) > 1e-9:
        sys.exit(f"{out}/log.lammps: the discs' masses differ from crushbox's ({mass.groups() if mass else 'none'})")
    m = re.search(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms", log)
    if not m:
        sys.exit(f"{out}/log.lammps: no loop time (not a serial run?)")
    loop_s, n_steps, n_atoms = float(m.group(1)), int(m.group(2)), int(m.group(3))
    if n_atoms != len(discs):
        sys.exit(f"lammps lost discs: {n_atoms} of {len(discs)} left")
    curve = []
    with open(os.path.join(out, "pile.txt")) as f:
        for ln in f:
            if ln.startswith("#"):
                continue
            step, force = ln.split()
            curve.append((int(step) * args.advance - START_GAP, float(force)))
    return {"curve": curve, "rate": n_steps * n_atoms / loop_s, "stepping_s": loop_s, "rate_steps": n_steps}


def last_stretch(curve, depth, stretch, block):
    """Mean over the rows in the last `stretch` of depth, and its standard error from the means of
    consecutive blocks `block` deep (rows 1 mm apart are correlated; blocks this long much less so)."""
    rows = [(d, f) for d, f in curve if d > depth - stretch + 1e-9 and d <= depth + 1e-9]
    mean = sum(f for _, f in rows) / len(rows)
    n_blocks = int(round(stretch / block))
    blocks = []
    for b in range(n_blocks):
        lo = depth - stretch + b * block
        vals = [f for d, f in rows if lo + 1e-9 < d <= lo + block + 1e-9]
        blocks.append(sum(vals) / len(vals))
    bm = sum(blocks) / n_blocks
    var = sum((x - bm) ** 2 for x in blocks) / (n_blocks - 1)
    return mean, math.sqrt(var / n_blocks), len(rows)


def chart(work, path, results, title):
    """Both curves on one PNG with Debian's gnuplot."""
    for name, r in results.items():
        with open(os.path.join(work, f"{name}_curve.dat"), "w") as f:
            for d, force in r["curve"]:
                f.write(f"{d * 100:.4f} {force / 1000:.6f}\n")
    script = f"""set terminal pngcairo size 900,560 font ",11"
set output "{os.path.abspath(path)}"
set title "{title}"
set xlabel "depth below the ground surface (cm)"
set ylabel "resistance on the pile (kN per m)"
set key top left
set grid
plot "{work}/crushbox_curve.dat" with lines lw 2 lc rgb "#1f77b4" title "crushbox soft", \\
     "{work}/lammps_curve.dat" with lines lw 2 lc rgb "#d62728" title "LAMMPS gran/hooke/history"
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--bed", required=True, help="crushbox bed file (crushbox-bed 1)")
    p.add_argument("--work", required=True, help="folder for both runs")
    p.add_argument("--crushbox", default="build/crushbox")
    p.add_argument("--lmp", default="lmp")
    p.add_argument("--depth", type=float, default=0.10, help="m of penetration")
    p.add_argument("--advance", type=float, default=1.0e-5, help="m of pile advance per step")
    p.add_argument("--safety", type=float, default=0.2, help="time step = safety x sqrt(m/k)")
    p.add_argument("--viscous-damping", type=float, default=0.2, help="normal damping, fraction of critical")
    p.add_argument("--chart", help="PNG to write (default WORK/side_by_side.png)")
    p.add_argument("--title", default="flat 3 cm pile, breakage off")
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)

    width, height, discs = read_bed(args.bed)
    law_ = law(discs, args.safety, args.viscous_damping)
    if not law_["one_size"]:
        print("note: discs of several sizes: gamma_n is matched for the first disc's size only", flush=True)
    print(f"bed {args.bed}: {len(discs)} discs, container {width} x {height} m; dt {law_['dt']:.6g} s, "
          f"kn disc-disc {law_['kn_dd']:.6g} N/m, disc-wall {law_['kn_dw']:.6g} N/m, gamma_n {law_['gamman_dd']:.6g} "
          f"/ {law_['gamman_dw']:.6g} 1/s", flush=True)
    t0 = time.time()
    cb = run_crushbox(args, args.work, width, height, law_["dt"])
    lm = run_lammps(args, args.work, width, height, discs, law_, cb["surface"], cb["steps"])
    results = {"crushbox": cb, "lammps": lm}
    png = args.chart or os.path.join(args.work, "side_by_side.png")
    chart(args.work, png, results, f"{args.title}: {len(discs)} discs, dt {law_['dt']:.3g} s, "
                                   f"{args.advance:g} m per step, viscous damping {args.viscous_damping:g}")
    lines = [f"| program | mean resistance, last 5 cm (N/m) | standard error (N/m) | rows | steps | stepping wall time (s) | particle-steps/s |",
             "|---|---|---|---|---|---|---|"]
    stats = {}
    for name, r in results.items():
        mean, se, n = last_stretch(r["curve"], args.depth, 0.05, 0.01)
        stats[name] = (mean, se)
        lines.append(f"| {name} | {mean:.0f} | {se:.0f} | {n} | {r['rate_steps']} | {r['stepping_s']:.2f} | {r['rate']:.3g} |")
    diff = stats["crushbox"][0] - stats["lammps"][0]
    se_diff = math.hypot(stats["crushbox"][1], stats["lammps"][1])
    lines.append("")
    lines.append(f"difference crushbox - LAMMPS: {diff:.0f} N/m = {diff / se_diff:.2f} standard errors of the difference "
                 f"(crushbox's alone: {abs(diff) / stats['crushbox'][1]:.2f}, LAMMPS's alone: {abs(diff) / stats['lammps'][1]:.2f})")
    lines.append(f"throughput crushbox / LAMMPS: {cb['rate'] / lm['rate']:.2f}")
    lines.append(f"chart: {png}; both runs took {time.time() - t0:.0f} s")
    text = "\n".join(lines)
    print(text)
    with open(os.path.join(args.work, "results.md"), "w") as f:
        f.write(text + "\n")


if __name__ == "__main__":
    main()
