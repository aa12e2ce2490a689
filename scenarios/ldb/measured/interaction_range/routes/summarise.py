"""The interaction range on every route: routes.md from the six sweeps' folders (run_routes.sh).

Per route and γ, mean ± sd over seeds 1–5 (a cell over fewer seeds gives their number: a Brazilian disc that failed
off its centre has no tensile strength), ratios taken per seed and then averaged: the bonds the uniaxial test's installer made and how many of them
bridge a gap wider than the contact tolerance (its log line), the suite's figures, and the ratios per seed.
Also writes routes.csv (one row per run) beside this script.
    /usr/bin/python3 summarise.py RUNS_DIR > routes.md
"""
import os
import re
import sys

import pandas as pd

ROUTES = [("discs", "jiang_bond"), ("discs", "parallel_bond"), ("clumps", "jiang_bond"), ("clumps", "parallel_bond"),
          ("rigid_grains", "jiang_bond"), ("rigid_grains", "parallel_bond")]
missing = [f"{b}_{l}" for b, l in ROUTES if not os.path.isfile(os.path.join(sys.argv[1], f"{b}_{l}", "sweep.csv"))]
if missing:
    sys.exit("summarise.py: no sweep.csv for " + ", ".join(missing) + " (run_routes.sh runs them)")
here = os.path.dirname(os.path.abspath(__file__))
runs = sys.argv[1]
rows = []
for body, law in ROUTES:
    name = f"{body}_{law}"
    table = pd.read_csv(os.path.join(runs, name, "sweep.csv"))
    for _, r in table.iterrows():
        log = open(os.path.join(runs, name, "points", r["point"], "uniaxial", "log.txt")).read()
        made = re.search(r"bond_installer: (\d+) bonds", log)
        bridging = re.search(r"; (\d+) of them bridge", log)
        rows.append({"route": body, "law": law, "range": r["vars.interaction_range"], "seed": r["seed"],
                     "exit_code": r["exit_code"], "bonds": int(made.group(1)) if made else None,
                     "bridging": int(bridging.group(1)) if bridging else 0,
                     "E_GPa": r["young_modulus"] / 1e9, "nu": r["poisson_ratio"], "UCS_MPa": r["ucs"] / 1e6,
                     # A Brazilian disc that failed off its centre under a jaw gives no tensile strength: the suite
                     # leaves its UCS/Brazilian out, and so does this table (as the calibrations do).
                     "DT_MPa": r["direct_tensile_strength"] / 1e6,
                     "brazilian_MPa": r["tensile_strength"] / 1e6 if pd.notna(r["ucs_to_tensile_ratio"]) else float("nan"),
                     "phi_deg": r["friction_angle"], "sigma_ci_to_UCS": r["sigma_ci"] / r["ucs"]})
data = pd.DataFrame(rows)
data["UCS_to_DT"] = data["UCS_MPa"] / data["DT_MPa"]
data["brazilian_to_DT"] = data["brazilian_MPa"] / data["DT_MPa"]
data.to_csv(os.path.join(here, "routes.csv"), index=False, float_format="%.5g")

def cell(series, digits):
    n = series.notna().sum()
    text = f"{series.mean():.{digits}f} ± {series.std():.{digits}f}"
    return text if n == len(series) else f"{text} ({n})"

print("| route | law | γ | runs | bonds (bridging) | E [GPa] | ν | UCS [MPa] | DT [MPa] | Brazilian [MPa] |"
      " UCS/DT | Brazilian/DT | φ [°] | σ_ci/UCS |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for (body, law), group in data.groupby(["route", "law"], sort=False):
    for g, runs_at in group.groupby("range"):
        ok = runs_at[runs_at["exit_code"] == 0]
        print(f"| {body.replace('_', ' ')} | `{law}` | {g:g} | {len(ok)} | {ok['bonds'].mean():,.0f} ({ok['bridging'].mean():.0f})"
              f" | {cell(ok['E_GPa'], 1)} | {ok['nu'].mean():.2f} | {cell(ok['UCS_MPa'], 0)} | {cell(ok['DT_MPa'], 1)}"
              f" | {cell(ok['brazilian_MPa'], 1)} | {cell(ok['UCS_to_DT'], 1)} | {cell(ok['brazilian_to_DT'], 2)}"
              f" | {cell(ok['phi_deg'], 1)} | {ok['sigma_ci_to_UCS'].mean():.2f} |")
print("| lab (band) | | | | | 69 (± 6.9) | 0.26 (± 0.05) | 200 (± 20) | 6.9 (± 1.4) | 9.3 (± 1.4) | 29 | 1.35 | 59 (± 5) | 0.35–0.55 |")
