#!/usr/bin/env python3
"""docs/reproduction.md's comparison with the paper, from the studies in studies/paper/ (docs/sweeps.md,
"Studies"): Table 1 per method and pile (mean +- bed-to-bed standard error, n beds, and the ratio to the
paper), the paper's claims one by one at two standard errors, the shapes' ratios bed by bed against the
paper's, the second pile's ratios, the particle count against depth and the discs per generation. It
reads what `crushbox gather` writes in each study folder (sweep.csv: one row per run; groups.csv: mean
and standard error per group; depth_profiles.csv: the curves against depth) and prints Markdown, with a
table of each bed's runs. tools/study_tables.sh
puts it between the markers <!-- paper tables --> and <!-- end of paper tables --> of
docs/reproduction.md, and a test
(tests/scenario/test_study_tables.cpp) checks that what is there is what this prints.

    tools/paper_tables.py [STUDIES_DIR]       (default studies/paper)

A claim is judged bed by bed, as the study drives every pile of a claim into the same beds (the three
shapes into each seed's bed; the second pile beside the first): the per-bed difference of the two piles,
its mean and standard error over the n beds where both finished. A bed stiffer than the others is so for
every pile driven into it; the per-bed difference leaves that spread out, where the two groups' standard
errors in quadrature would count it twice. The claim "holds" when the mean difference is over two
standard errors, "reversed" when it is under minus two, "not resolved" otherwise, and "not resolved
(1 bed)" with one bed and so no error. An unresolved claim with a mean difference z standard errors
from zero at n beds says how many beds, n (2 / z)^2, would put it at two if its mean difference and
spread held (a projection, not a promise: both move as beds are added).
"""
import csv
import math
import os
import sys

# Lobo-Guerrero & Vallejo (2007), Table 1: kN per m of thickness at 45 cm, and the maximum generation
# of fragments (section 6); the second pile's values and its driven length from section 6.2.
PAPER = {
    "flat": {"tip": 45.0, "outer": 7.5, "inner": None, "total": 52.5, "generation": 5},
    "open": {"tip": 8.0, "outer": 10.0, "inner": 19.0, "total": 37.0, "generation": 4},
    "triangular": {"tip": 29.0, "outer": 6.0, "inner": None, "total": 35.0, "generation": 4},
    "second": {"tip": 80.0, "outer": 25.0, "inner": None, "total": 105.0, "generation": 5},
}
PAPER_TIP_RATIO, PAPER_SHAFT_RATIO, PAPER_DRIVEN_CM = 1.78, 3.33, 52.4
SHAPES = ["flat", "open", "triangular"]
# each method's study folders (shapes_<key>, second_pile_<key>) and its name in the tables: the soft method
# quasi-statically (crushbox's default drive, scenarios/quasi_static/), the soft method at the paper's
# 0.5 m/s under local damping (scenarios/soft/), box2d at its converged step (scenarios/)
METHODS = ["quasi_static", "soft", "box2d"]
LABELS = {"quasi_static": "soft, quasi-static", "soft": "soft, 0.5 m/s", "box2d": "box2d, 0.8 m/s"}
FORCES = [("tip", "final_tip_N"), ("outer", "final_outer_shaft_N"), ("inner", "final_inner_shaft_N"),
          ("total", "final_total_N")]
DEPTHS_CM = list(range(0, 50, 5))


def statistics(values):
    """mean, standard error (nan below two values) and count: as crushbox gather's (src/sweep/statistics.cpp)"""
    n = len(values)
    if n == 0:
        return math.nan, math.nan, 0
    mean = sum(values) / n
    if n < 2:
        return mean, math.nan, n
    std = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    return mean, std / math.sqrt(n), n


def finished_rows(sweep_csv):
    """the rows of a sweep.csv (`crushbox gather`'s table) whose run finished: exit status 0"""
    with open(sweep_csv) as f:
        return [r for r in csv.DictReader(f) if r.get("exit_status") == "0"]


def finished_runs(folder):
    """the finished rows of a study folder's sweep.csv, or [] without a study there"""
    path = os.path.join(folder, "sweep.csv")
    return finished_rows(path) if os.path.exists(path) else []


def has(run, column):
    """whether a sweep.csv row has a figure: the column is there and not empty"""
    return run.get(column, "") != ""


def values(runs, column):
    return [float(r[column]) for r in runs if has(r, column)]


def kn(mean_se_n, paper=None):
    """'102.3 ± 4.1 (52.5)' in kN/m from N/m"""
    mean, se, n = mean_se_n
    if n == 0:
        return "-"
    text = f"{mean / 1000:.1f}" + (f" ± {se / 1000:.1f}" if math.isfinite(se) else "")
    return text + (f" ({paper:g})" if paper is not None else " (-)")


def count(mean_se_n):
    mean, se, n = mean_se_n
    if n == 0:
        return "-"
    return f"{mean:,.0f}" + (f" ± {se:,.0f}" if math.isfinite(se) else "")


def difference(diff, column):
    return f"{diff / 1000:+.1f} kN/m" if column.endswith("_N") else f"{diff:+,.0f}"


def verdict(diff, se, n, column):
    if n == 0:
        return "not run"
    beds = f"n = {n}"
    if not math.isfinite(se) or se == 0:
        return f"not resolved (1 bed: {difference(diff, column)})" if n == 1 else f"not resolved ({beds}, no spread)"
    z = diff / se
    if z > 2:
        return f"holds ({z:+.1f} se, {beds})"
    if z < -2:
        return f"reversed ({z:+.1f} se, {beds})"
    return f"not resolved ({z:+.1f} se, {beds}{beds_to_resolve(z, n)})"


def beds_to_resolve(z, n):
    """how many beds would put an unresolved claim at two standard errors if its mean difference and
    bed-to-bed spread stayed as measured: the standard error falls as 1 / sqrt(n), so z grows as sqrt(n)
    and reaches 2 at n (2 / z)^2 beds"""
    if z == 0:
        return ""
    return f"; about {math.ceil(n * (2 / z) ** 2 - 1e-9):,} beds would resolve it if mean and spread held"


def bed_pairs(a_runs, b_runs, column):
    """the figure of two piles driven into the same bed (seed), (a, b) for each bed where both have it"""
    b = {r["seed"]: float(r[column]) for r in b_runs if has(r, column)}
    return [(float(r[column]), b[r["seed"]]) for r in a_runs if has(r, column) and r["seed"] in b]


def same_beds(a_runs, b_runs, column):
    """a claim on two shapes, bed by bed: the difference of the two piles driven into the same bed (seed),
    over the beds where both finished"""
    mean, se, n = statistics([x - y for x, y in bed_pairs(a_runs, b_runs, column)])
    return verdict(mean, se, n, column)


def paired(runs, column_a, column_b):
    """a claim on the second pile against the first, bed by bed"""
    d = [float(r[column_a]) - float(r[column_b]) for r in runs if has(r, column_a) and has(r, column_b)]
    mean, se, n = statistics(d)
    return verdict(mean, se, n, column_b)


def by_shape(runs):
    return {s: [r for r in runs if r.get("piles.0.shape") == s] for s in SHAPES}


def table1(studies):
    out = ["| pile | method | n | tip (paper) | outer shaft (paper) | inner shaft (paper) | total (paper) | "
           "total / paper | crushed | max generation (paper) | particles at the end | wall time s |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for method in METHODS:
        shapes = by_shape(finished_runs(studies[("shapes", method)]))
        second = finished_runs(studies[("second_pile", method)])
        rows = [(f"{s}", s, shapes[s], "") for s in SHAPES]
        rows += [("second pile: first", "flat", second, ""), ("second pile: second", "second", second, "second.")]
        for label, paper_key, runs, prefix in rows:
            paper = PAPER[paper_key]
            if not runs:
                out.append(f"| {label} | {LABELS[method]} | 0 | not run | | | | | | | | |")
                continue
            cells = [kn(statistics(values(runs, prefix + col)), paper[key]) for key, col in FORCES]
            total = statistics(values(runs, prefix + "final_total_N"))
            ratio = f"{total[0] / 1000 / paper['total']:.2f}"
            gens = values(runs, prefix + "max_generation")
            generation = ("-" if not gens else f"{min(gens):.0f}" if min(gens) == max(gens) else
                          f"{min(gens):.0f}-{max(gens):.0f}")
            # a second pile's run drives both piles (box2d's goes on from the flat drive's final.bed and
            # times the second drive only): its wall time is on the second's row
            wall = "" if label == "second pile: first" else count(statistics(values(runs, "wall_s")))
            out.append(f"| {label} | {LABELS[method]} | {len(runs)} | " + " | ".join(cells) + f" | {ratio} | "
                       f"{count(statistics(values(runs, prefix + 'crushed')))} | {generation} ({paper['generation']}) | "
                       f"{count(statistics(values(runs, prefix + 'particles_end')))} | {wall} |")
    return out


def claims(studies):
    out = ["| claim | " + " | ".join(LABELS[m] for m in METHODS) + " |", "|---|" + "---|" * len(METHODS)]
    rows = [("total resistance: flat > open", "shapes", ("flat", "open", "final_total_N")),
            ("total resistance: open > triangular", "shapes", ("open", "triangular", "final_total_N")),
            ("total resistance: flat > triangular", "shapes", ("flat", "triangular", "final_total_N")),
            ("crushing: flat > open", "shapes", ("flat", "open", "crushed")),
            ("crushing: open > triangular", "shapes", ("open", "triangular", "crushed")),
            ("crushing: flat > triangular", "shapes", ("flat", "triangular", "crushed")),
            ("second pile's tip resistance above the first's", "second_pile", ("second.final_tip_N", "final_tip_N")),
            ("second pile's shaft resistance above the first's", "second_pile",
             ("second.final_outer_shaft_N", "final_outer_shaft_N")),
            ("second pile crushes more than the first", "second_pile", ("second.crushed", "crushed"))]
    for text, kind, args in rows:
        cells = []
        for method in METHODS:
            runs = finished_runs(studies[(kind, method)])
            if kind == "shapes":
                shapes = by_shape(runs)
                cells.append(same_beds(shapes[args[0]], shapes[args[1]], args[2]))
            else:
                cells.append(paired(runs, *args))
        out.append(f"| {text} | " + " | ".join(cells) + " |")
    return out


def ratio_against_paper(a_runs, b_runs, column, paper):
    """a shape claim's size, bed by bed: the ratio of the two piles driven into the same bed (seed) over
    the beds where both finished, as the mean and standard error of its logarithm (so that a / b gives
    the inverse of b / a and its verdict), shown as the geometric mean and its range at two standard
    errors, against the paper's ratio where it gives one: a claim whose order is not resolved can still
    put the paper's size of difference outside that range. A bed with a zero (no crushes) has no
    ratio and is left out, said so; under three beds there is no verdict (a standard error of two beds
    rests on one degree of freedom)."""
    pairs = bed_pairs(a_runs, b_runs, column)
    if not pairs:
        return "not run" if not a_runs and not b_runs else "-"
    logs = [math.log(x / y) for x, y in pairs if x > 0 and y > 0]
    zeros = len(pairs) - len(logs)
    left_out = f"; {zeros} bed{'s' if zeros > 1 else ''} with a zero left out" if zeros else ""
    mean, se, n = statistics(logs)
    if n == 0:
        return f"no ratio ({len(pairs)} bed{'s' if len(pairs) > 1 else ''}, each with a zero)"
    ratio = math.exp(mean)
    if n < 3 or se == 0:
        return f"{ratio:.2f} ({'1 bed' if n == 1 else f'n = {n}'}{', no spread' if n > 1 and se == 0 else ''}{left_out})"
    text = f"{ratio:.2f} ({math.exp(mean - 2 * se):.2f} to {math.exp(mean + 2 * se):.2f} at two se, n = {n}{left_out})"
    if paper is None:
        return text
    z = (mean - math.log(paper)) / se
    return text + (f": the paper's inside ({z:+.1f} se)" if abs(z) <= 2 else f": the paper's outside ({z:+.1f} se)")


def shape_ratios(studies):
    out = ["| ratio, bed by bed | paper | " + " | ".join(LABELS[m] for m in METHODS) + " |",
           "|---|---|" + "---|" * len(METHODS)]
    shapes = {m: by_shape(finished_runs(studies[("shapes", m)])) for m in METHODS}
    pairs = [("flat", "open"), ("open", "triangular"), ("flat", "triangular")]
    for a, b in pairs:
        paper = PAPER[a]["total"] / PAPER[b]["total"]
        row = [ratio_against_paper(shapes[m][a], shapes[m][b], "final_total_N", paper) for m in METHODS]
        out.append(f"| total resistance: {a} / {b} | {paper:.2f} | " + " | ".join(row) + " |")
    for a, b in pairs:
        row = [ratio_against_paper(shapes[m][a], shapes[m][b], "crushed", None) for m in METHODS]
        out.append(f"| crushes: {a} / {b} | - | " + " | ".join(row) + " |")
    return out


def second_pile(studies):
    out = ["| method | n | tip ratio (paper 1.78) | shaft ratio (paper 3.33) | total ratio | "
           "driven length cm (paper 52.4) | ground heave beside the second, mm |",
           "|---|---|---|---|---|---|---|"]
    for method in METHODS:
        runs = finished_runs(studies[("second_pile", method)])
        if not runs:
            out.append(f"| {LABELS[method]} | 0 | not run | | | | |")
            continue

        def cell(column, scale=1.0, paper=None, digits=2):
            mean, se, n = statistics([scale * v for v in values(runs, column)])
            if n == 0:
                return "-"
            text = f"{mean:.{digits}f}" + (f" ± {se:.{digits}f}" if math.isfinite(se) else "")
            return text + (f" (x{mean / paper:.2f} of the paper)" if paper else "")
        out.append(f"| {LABELS[method]} | {len(runs)} | {cell('second.tip_ratio', paper=PAPER_TIP_RATIO)} | "
                   f"{cell('second.outer_shaft_ratio', paper=PAPER_SHAFT_RATIO)} | {cell('second.total_ratio')} | "
                   f"{cell('second.depth_m', 100, PAPER_DRIVEN_CM, 1)} | {cell('second.ground_heave_m', 1000, None, 1)} |")
    return out


def rate_effect(studies):
    """the 0.5 m/s soft drive against the quasi-static one on the same beds (seeds), shape by shape"""
    out = ["| pile | n | total ratio | tip ratio | outer shaft ratio | crushes ratio |", "|---|---|---|---|---|---|"]
    slow = by_shape(finished_runs(studies[("shapes", "quasi_static")]))
    fast = by_shape(finished_runs(studies[("shapes", "soft")]))
    for s in SHAPES:
        quasi = {r["seed"]: r for r in slow[s]}
        pairs = [(r, quasi[r["seed"]]) for r in fast[s] if r["seed"] in quasi]
        if not pairs:
            out.append(f"| {s} | 0 | no bed with both | | | |")
            continue

        def cell(column):
            # a bed whose runs lack the figure (an older sweep.csv without the column) does not count
            ratios = [float(f[column]) / float(q[column]) for f, q in pairs
                      if has(f, column) and has(q, column) and float(q[column]) > 0]
            mean, se, n = statistics(ratios)
            if n == 0:
                return "-"
            return f"{mean:.2f}" + (f" ± {se:.2f}" if math.isfinite(se) else "")
        out.append(f"| {s} | {len(pairs)} | {cell('final_total_N')} | {cell('final_tip_N')} | {cell('final_outer_shaft_N')} | "
                   f"{cell('crushed')} |")
    return out


def per_bed(studies):
    """each bed's runs: the three shapes' totals and crushes, the second pile's, and the drives' wall times"""
    out = ["| method | bed | flat | open | triangular | shape drives' wall s | second pile: first | second pile: second | "
           "second's driven cm | second pile's wall s |", "|---|---|---|---|---|---|---|---|---|---|"]

    def number(r, column):   # None where the run or its figure is missing
        return float(r[column]) if r and has(r, column) else None

    def cell(r, prefix=""):
        total, crushed = number(r, prefix + "final_total_N"), number(r, prefix + "crushed")
        if total is None:
            return ""
        return f"{total / 1000:.1f}" + (f" ({crushed:,.0f})" if crushed is not None else "")
    for method in METHODS:
        shapes = {s: {r["seed"]: r for r in runs} for s, runs in by_shape(finished_runs(studies[("shapes", method)])).items()}
        second = {r["seed"]: r for r in finished_runs(studies[("second_pile", method)])}
        seeds = set(second).union(*(set(s) for s in shapes.values()))
        for seed in sorted(seeds, key=int):
            drives = [shapes[s][seed] for s in SHAPES if seed in shapes[s]]
            walls = sorted(w for w in (number(r, "wall_s") for r in drives) if w is not None)
            wall = (f"{walls[0]:,.0f}" if walls[0] == walls[-1] else f"{walls[0]:,.0f}-{walls[-1]:,.0f}") if walls else ""
            s2 = second.get(seed)
            driven, wall_s = number(s2, "second.depth_m"), number(s2, "wall_s")
            out.append(f"| {LABELS[method]} | {seed} | " + " | ".join(cell(shapes[s].get(seed)) for s in SHAPES) +
                       f" | {wall} | {cell(s2)} | {cell(s2, 'second.')} | " +
                       (f"{driven * 100:.1f}" if driven is not None else "") + " | " +
                       (f"{wall_s:,.0f}" if wall_s is not None else "") + " |")
    return out


def particles_against_depth(studies):
    out = ["| method | pile | n | " + " | ".join(f"{d} cm" for d in DEPTHS_CM) + " |",
           "|---|---|---|" + "---|" * len(DEPTHS_CM)]
    for method in METHODS:
        path = os.path.join(studies[("shapes", method)], "depth_profiles.csv")
        if not os.path.exists(path):
            continue
        curve = {}
        for r in csv.DictReader(open(path)):
            if r["column"] == "particles":
                curve[(r["group"], round(float(r["depth_m"]) * 100, 3))] = (float(r["mean"]), int(r["count"]))
        for s in SHAPES:
            # a depth's row is the first at or past it (series rows are 1 mm apart)
            cells, n = [], 0
            for d in DEPTHS_CM:
                at = sorted(k[1] for k in curve if k[0] == s and k[1] >= d - 1e-3)
                if not at:
                    cells.append("")
                    continue
                mean, c = curve[(s, at[0])]
                n = max(n, c)
                cells.append(f"{mean:,.0f}")
            if n:
                out.append(f"| {LABELS[method]} | {s} | {n} | " + " | ".join(cells) + " |")
    return out


def generations(studies):
    out = ["| method | pile | n | discs per generation at the end (0, 1, 2, ...) | fines kg/m |", "|---|---|---|---|---|"]
    for method in METHODS:
        shapes = by_shape(finished_runs(studies[("shapes", method)]))
        for s in SHAPES:
            runs = shapes[s]
            if not runs:
                continue
            columns = sorted((c for c in runs[0] if c.startswith("generation_counts.")), key=lambda c: int(c.split(".")[1]))
            per = [statistics(values(runs, c))[0] for c in columns]
            fines = statistics(values(runs, "fines_kg"))
            out.append(f"| {LABELS[method]} | {s} | {len(runs)} | " + ", ".join(f"{v:,.0f}" for v in per) +
                       f" | {fines[0]:.2f}" + (f" ± {fines[1]:.2f}" if math.isfinite(fines[1]) else "") + " |")
    return out


def charts(root, studies):
    """links, from docs/, to the charts against depth that `crushbox gather` drew in each study"""
    out = []
    names = [("depth_tip_N", "tip resistance"), ("depth_outer_shaft_N", "outer shaft resistance"),
             ("depth_particles", "particles")]
    for (kind, method), folder in studies.items():
        for chart, what in names:
            if os.path.exists(os.path.join(folder, "charts", chart + ".png")):
                link = "/".join(["..", "studies", os.path.basename(os.path.abspath(root)), os.path.basename(folder), "charts",
                                 chart + ".png"])
                out += [f"![{os.path.basename(folder)}: {what} against depth]({link})", ""]
    return out


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "studies/paper"
    studies = {(kind, method): os.path.join(root, f"{kind}_{method}") for kind in ["shapes", "second_pile"] for method in METHODS}
    lines = ["Forces in kN per m of thickness, each run's mean over its last 3 cm of drive (`output.final_average`); "
             "each cell the mean over the beds ± the bed-to-bed standard error (none with one bed), n beds; "
             "the paper's value in brackets; wall time: seconds per run on one core of the machine that ran it.",
             "", "### Table 1", ""]
    lines += table1(studies)
    lines += ["", "### The paper's claims at two standard errors", "",
              "Bed by bed: each claim's two piles are driven into the same beds, and a claim is judged on their "
              "difference in each bed, its mean over the n beds with both against its standard error (se), so "
              "that a bed stiffer or softer for every pile does not count against the claim. With n = 2 the standard "
              "error rests on one degree of freedom (a difference of two beds), so a verdict there is a first "
              "reading. An unresolved claim says how many beds would resolve it if its mean difference and spread "
              "held (n (2 / z)^2 for z standard errors at n beds).", ""] + claims(studies)
    lines += ["", "### The paper's sizes: the shapes' ratios, bed by bed", "",
              "Each bed's ratio of the two piles (the first named over the second) driven into it, over the n beds with "
              "both: the geometric mean (the mean of the ratios' logarithms, so that flat / open is the inverse of open "
              "/ flat) and its range at two standard errors of that mean, against the paper's ratio of Table 1's totals "
              "(52.5, 37 and 35 kN/m): \"outside\" where the paper's lies beyond that range (in standard errors: the "
              "model's minus the paper's, in logarithms). A claim whose order is not resolved can so still say whether "
              "the paper's size of difference is the model's mean; the paper's one bed carries a scatter of its own, "
              "which this leaves out. The paper gives its crushing as curves (Fig. 5) and no count. Under three beds: "
              "the ratio only.", ""]
    lines += shape_ratios(studies)
    lines += ["", "### The second pile against the first, bed by bed", ""] + second_pile(studies)
    lines += ["", "### The drive's speed: 0.5 m/s against quasi-static on the same beds", "",
              "Each bed's soft drive at the paper's 0.5 m/s under local damping 0.7 over its quasi-static drive "
              "(0.2 m/s, a dashpot, no local damping) into the same bed: mean ± standard error of the per-bed "
              "ratios, n beds with both.", ""] + rate_effect(studies)
    lines += ["", "### Bed by bed", "",
              "Each bed's (seed's) runs: total resistance in kN/m with the crushes in brackets, the shape drives' "
              "wall times (least to most), and the second pile's run (soft: both piles in one run, so one wall time; "
              "box2d: the second drive only, from the end of the bed's flat drive, whose wall time is the flat column's; "
              "its driven length, `second.depth_m`, from the soil's surface where it started: docs/outputs.md).",
              ""] + per_bed(studies)
    lines += ["", "### Particles against depth (the paper's Figs. 5 and 12)", "",
              "Mean over the beds of the particle count when the tip reached each depth (series.csv).", ""]
    lines += particles_against_depth(studies)
    lines += ["", "### Discs per generation at the end, and the fines", "",
              "Means over the beds; generation 0 are the bed's discs (summary.yaml).", ""] + generations(studies)
    drawn = charts(root, studies)
    if drawn:
        lines += ["", "### Against depth, across beds", "",
                  "Each study's curves as `crushbox gather` draws them (each run's rows averaged over 1 cm of depth, docs/sweeps.md): "
                  "the mean over the beds of each group (each shape; "
                  "for the second pile, the first pile under the group's name and the second as \"/ second\"), with a band "
                  "of two standard errors once a group has two beds: the paper's Figs. 7 and 8 (resistance) and 5 and 12 "
                  "(particles).", ""] + drawn[:-1]
    print("\n".join(lines))


if __name__ == "__main__":
    main()
