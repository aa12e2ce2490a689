#!/usr/bin/python3
"""Mean ± sd per (specimen or variant, law) of clumps.csv, variants.csv and shapes.csv, as the first table of this folder's README.md."""
import csv, statistics, sys, os
here = os.path.dirname(os.path.abspath(__file__))
rows = []
for name in ("clumps.csv", "variants.csv", "shapes.csv"):
    path = os.path.join(here, name)
    if not os.path.exists(path):
        continue
    for r in csv.DictReader(open(path)):
        if "members" in r:  # shapes.csv: the template's shape, jiang_bond_clumps
            r = dict(r, specimen=f"clumps, {r['members']} members, aspect ratio {r['aspect_ratio']}", law="jiang_bond_clumps")
        rows.append(dict(r, key=r.get("specimen") or r.get("variant")))
groups = {}
for r in rows:
    groups.setdefault((r["key"], r["law"]), []).append(r)
def ms(vals):
    return f"{statistics.mean(vals):.3g} ± {statistics.stdev(vals):.2g}" if len(vals) > 1 else f"{vals[0]:.3g}"
print("| specimen | law | seeds | E [GPa] | ν | UCS [MPa] | σ_ci/UCS | σ_cd/UCS | direct tension [MPa] | UCS / DT |")
print("|---|---|---|---|---|---|---|---|---|---|")
for (key, law), rs in groups.items():
    f = lambda k: [float(r[k]) for r in rs]
    ucs, dt = f("UCS_MPa"), f("DT_MPa")
    print(f"| {key} | {law} | {len(rs)} | {ms(f('E_GPa'))} | {ms(f('nu'))} | {ms(ucs)} | "
          f"{ms([a / b for a, b in zip(f('sigma_ci_MPa'), ucs)])} | {ms([a / b for a, b in zip(f('sigma_cd_MPa'), ucs)])} | "
          f"{ms(dt)} | {ms([a / b for a, b in zip(ucs, dt)])} |")
