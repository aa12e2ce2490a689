#!/usr/bin/python3
"""What the flaw sweeps measure at each resolution, side by side (resolution_single.md, resolution_double.md).

For each sweep.csv given as DISCS=PATH (DISCS=PATH#ANGLE for a sweep whose flaw angle is set, not an axis;
a trailing @LAW keeps that law's runs only, for a point another sweep also ran, or names the law of a sweep that
sets it rather than sweeping it, taken on trust as such a sweep.csv does not name it): per law and flaw angle, the peak stress and the first-crack stress
(mean ± sd over the seeds), in how many seeds the first crack (the first macro-crack that did not start far from
the flaws) started at a tip (wing, anti-wing, coplanar or oblique secondary), the macro-crack count, and for the
double flaw the coalescence share and categories.
  /usr/bin/python3 scenarios/flaws/measured/compare_resolutions.py OUT.md 827=a/sweep.csv "13230=b/sweep.csv#45 deg@parallel_bond" ...
"""
import sys

import pandas as pd

TIP_TYPES = {"wing", "anti-wing", "coplanar secondary", "oblique secondary"}


def mean_sd(values, scale=1e6, digits=1):
    v = values.dropna() / scale
    if len(v) == 0:
        return "–"
    if len(v) == 1:
        return f"{v.iloc[0]:.{digits}f} (1)"
    return f"{v.mean():.{digits}f} ± {v.std(ddof=1):.{digits}f}" + ("" if len(v) == len(values) else f" ({len(v)})")


def main(out, specs):
    frames = []
    for spec in specs:
        discs, path = spec.split("=", 1)
        path, _, only = path.rpartition("@") if "@" in path else (path, "", "")
        path, _, angle = path.partition("#")
        if "@" in angle or "#" in only:
            sys.exit(f"{spec}: the form is DISCS=PATH[#ANGLE][@LAW]")
        d = pd.read_csv(path)
        if "law" not in d.columns:  # a sweep of one law sets it: @LAW names it (trusted: its sweep.csv does not say)
            if not only:
                sys.exit(f"{path}: no law column (a sweep of one law): name it with @LAW")
            d["law"] = only
        if only:
            if only not in set(d["law"]):
                sys.exit(f"{path}: no runs of law {only}")
            d = d[d["law"] == only]
        if "vars.angle" not in d.columns:
            d["vars.angle"] = angle
        d["discs"] = int(discs)
        frames.append(d)
    d = pd.concat(frames)
    d = d[d["exit_code"] == 0]
    double = "coalescence_category" in d.columns
    head = "| law | angle | discs | seeds | peak [MPa] | first crack [MPa] | first crack at a tip | macro-cracks |"
    rule = "|---|---|---|---|---|---|---|---|"
    if double:
        head += " coalesced | categories |"
        rule += "---|---|"
    lines = [head, rule]
    for (law, angle, discs), g in d.groupby(["law", "vars.angle", "discs"], sort=False):
        tip = sum(t in TIP_TYPES for t in g["first_crack_type"].fillna(""))
        row = (f"| {law} | {angle} | {discs:,} | {len(g)} | {mean_sd(g['peak_stress'])} | {mean_sd(g['first_crack_stress'])} | "
               f"{tip} of {len(g)} | {g['macro_cracks'].mean():.1f} ± {g['macro_cracks'].std(ddof=1):.1f} |")
        if double:
            cats = g["coalescence_category"].fillna("none")
            joined = (cats != "none").sum()
            kinds = ", ".join(f"{c} ×{n}" for c, n in cats[cats != "none"].value_counts().items()) or "–"
            row += f" {joined} of {len(g)} | {kinds} |"
        lines.append(row)
    order = sorted(d["discs"].unique())
    summary = ["", "| law | discs | runs | first crack at a tip | macro-cracks per run |" + (" coalesced |" if double else ""),
               "|---|---|---|---|---|" + ("---|" if double else "")]
    for law in d["law"].unique():
        for n in order:
            g = d[(d["law"] == law) & (d["discs"] == n)]
            if len(g) == 0:
                continue
            tip = sum(t in TIP_TYPES for t in g["first_crack_type"].fillna(""))
            s = f"| {law} | {n:,} | {len(g)} | {tip} ({100 * tip / len(g):.0f} %) | {g['macro_cracks'].mean():.1f} |"
            if double:
                joined = (g["coalescence_category"].fillna("none") != "none").sum()
                s += f" {joined} ({100 * joined / len(g):.0f} %) |"
            summary.append(s)
    with open(out, "w") as f:
        f.write("\n".join(lines + summary) + "\n")
    print("\n".join(lines + summary))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
