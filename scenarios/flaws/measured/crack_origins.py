#!/usr/bin/python3
"""Where a sweep's macro-cracks start: one row per run from its folder's cracks.csv and the sweep's sweep.csv.

Columns: point, law, angle, peak [Pa], the macro-cracks that start at a tip, at a face and far from the flaws,
the micro-cracks each group holds, and each group's mean start stress over the run's peak.
  /usr/bin/python3 scenarios/flaws/measured/crack_origins.py SWEEP_FOLDER OUT.csv
"""
import sys

import pandas as pd
import yaml


def law_of(point):
    try:
        with open(f"{point}/config.resolved.yaml") as f:
            return yaml.safe_load(f)["law"]
    except (OSError, KeyError, TypeError, yaml.YAMLError) as e:
        sys.exit(f"{point}: no law column in sweep.csv and no law in config.resolved.yaml ({e})")


def main(folder, out):
    sweep = pd.read_csv(f"{folder}/sweep.csv")
    rows = []
    for _, run in sweep[sweep["exit_code"] == 0].iterrows():
        cracks = pd.read_csv(f"{folder}/points/{run['point']}/cracks.csv")
        # A sweep with one law sets it rather than sweeping it: then the run's resolved scenario names it.
        law = run["law"] if "law" in sweep.columns else law_of(f"{folder}/points/{run['point']}")
        row = {"point": run["point"], "law": law, "angle": run.get("vars.angle", ""), "peak_Pa": run["peak_stress"]}
        for origin in ("tip", "face", "far-field"):
            g = cracks[cracks["origin"] == origin]
            row[f"{origin}_cracks"] = len(g)
            row[f"{origin}_micro_cracks"] = int(g["micro_cracks"].sum())
            row[f"{origin}_start_over_peak"] = (g["start_stress[Pa]"] / run["peak_stress"]).mean() if len(g) else float("nan")
        rows.append(row)
    table = pd.DataFrame(rows)
    table.to_csv(out, index=False, float_format="%.4g")
    for law, g in table.groupby("law"):
        n = g[[f"{o}_cracks" for o in ("tip", "face", "far-field")]].sum()
        m = g[[f"{o}_micro_cracks" for o in ("tip", "face", "far-field")]].sum()
        starts = {o: (g[f"{o}_start_over_peak"] * g[f"{o}_cracks"]).sum() / max(n[f"{o}_cracks"], 1) for o in ("tip", "far-field")}
        print(f"{law}: {int(n.sum())} macro-cracks, far-field {int(n['far-field_cracks'])} ({100 * n['far-field_cracks'] / n.sum():.0f} %), "
              f"their micro-cracks {100 * m['far-field_micro_cracks'] / m.sum():.0f} %; mean start over peak: tip {starts['tip']:.2f}, "
              f"far-field {starts['far-field']:.2f}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
