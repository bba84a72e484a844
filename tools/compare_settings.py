#!/usr/bin/env python3
"""The tables of docs/feasibility.md and docs/dynamics.md: the paper's experiment in two settings.

tools/compare_settings.py LABEL_A=DIR_A LABEL_B=DIR_B

DIR_A and DIR_B hold `reproduce_paper --methods screw_isoae,baseline,dh_isoae` runs in two settings
(e.g. the paper's and --feasibility, or --torque-weight); both have best_designs.csv (every run's
best design scored again with self-collision checked and torques computed). Prints, in markdown, per
method and motion set: the mean ± std of the best J, and A → B the means of Σ PA-MPJPE, N_tot, the
percentage of frames in collision (C, per motion), the peak torque (per motion, N·m) and its ratio to
the dataset's budgets (per motion; data/torque_budgets.csv); then the
one-sided exact Mann-Whitney p that Screw + IsoAE's best J is lower than each other method's
(scipy), in both settings, and the methods ordered by mean J on the set.
"""
import csv
import statistics as st
import sys

from scipy.stats import mannwhitneyu

SETS = ["wave", "dance", "swim", "set"]
LABELS = {"screw_isoae": "Screw + IsoAE", "baseline": "120-D direct", "dh_isoae": "DH + IsoAE"}


def load(directory):
    rows = {}
    with open(f"{directory}/best_designs.csv") as f:
        for row in csv.DictReader(f):
            rows.setdefault((row["method"], row["motion"]), []).append(row)
    return rows


def column(rows, name):
    return [float(r[name]) for r in rows]


def main(argv):
    if len(argv) != 2 or any("=" not in a for a in argv):
        sys.exit(__doc__)
    (la, da), (lb, db) = (a.split("=", 1) for a in argv)
    paper, feasible = load(da), load(db)
    methods = [m for m in LABELS if any(k[0] == m for k in paper)]
    print(f"| method | motion | J ({la}) | J ({lb}) | Σ PA-MPJPE mm | N_tot | frames in collision % | peak torque N·m | peak torque / budget |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for m in methods:
        for s in SETS:
            a, b = paper[(m, s)], feasible[(m, s)]
            ja, jb = column(a, "J"), column(b, "J")
            pa = f"{st.mean(column(a, 'pa_mpjpe_sum_mm')):.1f} → {st.mean(column(b, 'pa_mpjpe_sum_mm')):.1f}"
            nt = f"{st.mean(column(a, 'n_tot')):.1f} → {st.mean(column(b, 'n_tot')):.1f}"
            # C of the set sums its three motions: per motion on average, as the single motions.
            per = 3 if s == "set" else 1
            cp = f"{st.mean(column(a, 'collision_percent')) / per:.1f} → {st.mean(column(b, 'collision_percent')) / per:.1f}"
            tq = f"{st.mean(column(a, 'peak_torque_Nm')) / per:.3f} → {st.mean(column(b, 'peak_torque_Nm')) / per:.3f}"
            tr = f"{st.mean(column(a, 'peak_torque_ratio')) / per:.2f} → {st.mean(column(b, 'peak_torque_ratio')) / per:.2f}"
            print(f"| {LABELS[m]} | {s} | {st.mean(ja):.1f} ± {st.stdev(ja):.1f} | {st.mean(jb):.1f} ± {st.stdev(jb):.1f} | {pa} | {nt} | {cp} | {tq} | {tr} |")
    print()
    print("| setting | other method | " + " | ".join(f"p ({s})" for s in SETS) + " | order by mean J (set) |")
    print("|---|---|" + "---:|" * len(SETS) + "---|")
    for name, rows in ((la, paper), (lb, feasible)):
        order = " < ".join(LABELS[m] for m in sorted(methods, key=lambda m: st.mean(column(rows[(m, "set")], "J"))))
        for other in methods:
            if other == "screw_isoae":
                continue
            ps = [mannwhitneyu(column(rows[("screw_isoae", s)], "J"), column(rows[(other, s)], "J"), alternative="less",
                               method="exact").pvalue for s in SETS]
            print(f"| {name} | {LABELS[other]} | " + " | ".join(f"{p:.2g}" for p in ps) + f" | {order} |")


if __name__ == "__main__":
    main(sys.argv[1:])
