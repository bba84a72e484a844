#!/usr/bin/env python3
"""docs/search.md's tables from reproduce_paper's runs.csv files.

tools/search_tables.py REFERENCE_DIR "label=DIR" ...

REFERENCE_DIR and every DIR hold the runs.csv of a reproduce_paper run of one method (the paper's
VOO, or a candidate search); prints, in markdown, each candidate's mean ± std of the best J per
motion set with the one-sided exact Mann-Whitney p that it is lower than the reference (scipy), the
mean over the sets of its mean / the reference's mean, then the mean best-so-far J after 1, 6, 12,
16, 24, 30, 38 and 46 evaluations on dance and on the set.
"""
import csv
import statistics as st
import sys

from scipy.stats import mannwhitneyu

SETS = ["wave", "dance", "swim", "set"]
STEPS = [1, 6, 12, 16, 24, 30, 38, 46]


def load(directory):
    runs = {}
    with open(f"{directory}/runs.csv") as f:
        for row in csv.DictReader(f):
            runs.setdefault(row["motion"], []).append(row)
    return runs


def main(argv):
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        sys.exit(__doc__)
    reference = load(argv[0])
    candidates = [(a.split("=", 1)[0], load(a.split("=", 1)[1])) for a in argv[1:]]
    print("| candidate | " + " | ".join(SETS) + " | mean ratio |")
    print("|---|" + "---|" * len(SETS) + "---:|")
    for label, runs in candidates:
        cells, ratios = [], []
        for m in SETS:
            v = [float(r["best"]) for r in runs[m]]
            ref = [float(r["best"]) for r in reference[m]]
            cell = f"{st.mean(v):.1f} ± {st.stdev(v):.1f}"
            if runs is not reference and v != ref:
                p = mannwhitneyu(v, ref, alternative="less", method="exact").pvalue
                cell += f" (p = {p:.2g})"
            cells.append(cell)
            ratios.append(st.mean(v) / st.mean(ref))
        print(f"| {label} | " + " | ".join(cells) + f" | {st.mean(ratios):.3f} |")
    print()
    print("| motion | candidate | " + " | ".join(map(str, STEPS)) + " |")
    print("|---|---|" + "---:|" * len(STEPS))
    for m in ["dance", "set"]:
        for label, runs in candidates:
            curve = [st.mean(float(r[f"e{i}"]) for r in runs[m]) for i in STEPS]
            print(f"| {m} | {label} | " + " | ".join(f"{c:.1f}" for c in curve) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
