#!/usr/bin/python3
"""The tutorial's last step: the stress–strain curves of one or more run folders in one picture.
   plot_curve.py OUT.png RUN_FOLDER ...        (Debian's python3-pandas and python3-matplotlib)"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

out, runs = sys.argv[1], sys.argv[2:]
fig, ax = plt.subplots(figsize=(6, 4))
for run in runs:
    curve = pd.read_csv(f"{run}/curve.csv", comment="#")  # the report's curve; its first line says law and specimen
    ax.plot(100 * curve["axial_strain"], curve["stress"] / 1e6, label="/".join(run.rstrip("/").split("/")[-2:]))
ax.set_xlabel("axial strain [%]")
ax.set_ylabel("axial stress [MPa]")
ax.legend()
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"{out}: {len(runs)} curves")
