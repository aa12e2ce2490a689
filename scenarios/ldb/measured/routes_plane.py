"""Where every route's points fall against the two strength ratios that bind: routes_plane.svg and a table.

Each point is one parameter set, its ratios taken of its seed means (seeds 1–5, the 827-body specimens): every
feasible evaluation of the five calibrations run against today's suite (the parallel bond's disc calibration ran
against the suite's earlier Brazilian test, so its points are left out; its best point is the range sweeps' γ = 1)
and every point of the interaction-range sweeps with γ > 1 (interaction_range/routes/routes.csv, on each route's
calibrated best point; their γ = 1 is that calibration's point). x: UCS / direct tension, y: Brazilian / direct
tension; the granite at (29, 1.35) with the box its three strength bands allow.
    /usr/bin/python3 scenarios/ldb/measured/routes_plane.py > scenarios/ldb/measured/routes_plane.md
"""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

here = os.path.dirname(os.path.abspath(__file__))
CALIBRATIONS = [("discs", "jiang_bond", "calibrate_jiang_admissible_2"),
                ("clumps", "jiang_bond", "calibrate_jiang_clumps"),
                ("clumps", "parallel_bond", "calibrate_parallel_bond_clumps"),
                ("rigid_grains", "jiang_bond", "calibrate_jiang_rigid_grains"),
                ("rigid_grains", "parallel_bond", "calibrate_parallel_bond_rigid_grains")]
points = []
for body, law, folder in CALIBRATIONS:
    c = pd.read_csv(os.path.join(here, folder, "calibrate.csv"))
    # Feasible points only: an infeasible one had a seed without a figure (its mean is over fewer seeds) or broke
    # a constraint.
    c = c[(c["runs_ok"] == 1) & (c["feasible"] == 1)]
    for _, r in c.iterrows():
        points.append({"route": body, "law": law, "source": folder, "counted": True,
                       "UCS": r["ucs_mean"] / 1e6, "DT": r["direct_tensile_strength_mean"] / 1e6,
                       "BR": r["brazilian_strength_mean"] / 1e6, "phi": r["friction_angle_mean"]})
ranges = pd.read_csv(os.path.join(here, "interaction_range", "routes", "routes.csv"))
ranges = ranges[ranges["exit_code"] == 0]
for (body, law, g), s in ranges.groupby(["route", "law", "range"]):
    # γ = 1 is the calibration's own best point, already above (the disc parallel bond's calibration is not): drawn
    # as the start of its route's range line, not counted twice.
    counted = g > 1 or (body == "discs" and law == "parallel_bond")
    points.append({"route": body, "law": law, "source": f"range {g:g}", "counted": counted, "UCS": s["UCS_MPa"].mean(),
                   "DT": s["DT_MPa"].mean(), "BR": s["brazilian_MPa"].mean(), "phi": s["phi_deg"].mean()})
p = pd.DataFrame(points)
p["UCS/DT"] = p["UCS"] / p["DT"]
p["BR/DT"] = p["BR"] / p["DT"]
p["UCS/BR"] = p["UCS"] / p["BR"]
drawn = p
p = p[p["counted"]]

# The granite's ratios with its bands at their extremes: UCS 200 ± 10 %, DT 6.9 ± 20 %, Brazilian 9.3 ± 15 %.
lab = (200 / 6.9, 9.3 / 6.9)
box_x = (180 / 8.28, 220 / 5.52)
box_y = (7.905 / 8.28, 10.695 / 5.52)
fig, ax = plt.subplots(figsize=(7.5, 5))
colours = {"discs": "tab:blue", "clumps": "tab:orange", "rigid_grains": "tab:green"}
markers = {"jiang_bond": "o", "parallel_bond": "s"}
for (body, law), s in drawn.groupby(["route", "law"]):
    cal = s[~s["source"].str.startswith("range")]
    rng = s[s["source"].str.startswith("range")]
    ax.scatter(cal["UCS/DT"], cal["BR/DT"], c=colours[body], marker=markers[law], alpha=0.45, s=22,
               label=f"{body.replace('_', ' ')}, {law}")
    ax.plot(rng["UCS/DT"], rng["BR/DT"], c=colours[body], marker=markers[law], mfc="none", ms=8, lw=1)
# Lines of one UCS / Brazilian ratio: y = x / c. The granite's 21.5, and the least its bands allow (180 / 10.7).
xs = [3, 60]
for c, style in ((21.5, "k:"), (180 / 10.695, "k-.")):
    ax.plot(xs, [x / c for x in xs], style, lw=0.8, label=f"UCS / Brazilian = {c:.1f}")
ax.set_xlim(3.5, 60)
ax.set_ylim(0.5, 5.5)
ax.add_patch(plt.Rectangle((box_x[0], box_y[0]), box_x[1] - box_x[0], box_y[1] - box_y[0], fill=False, ls="--", color="k"))
ax.plot(*lab, "k*", ms=14, label="Lac du Bonnet granite (bands' extremes dashed)")
ax.set_xscale("log")
ax.set_xlabel("UCS / direct tensile strength")
ax.set_ylabel("Brazilian / direct tensile strength")
ax.set_title("Every feasible calibrated point (filled) and the interaction range γ > 1 on each best point (open, joined)", fontsize=9)
ax.legend(fontsize=7, loc="upper left")
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(os.path.join(here, "routes_plane.svg"))

inside = p[(p["UCS/DT"].between(*box_x)) & (p["BR/DT"].between(*box_y))]
print("| route | law | points | UCS/DT (min–max) | Brazilian/DT (min–max) | UCS/Brazilian (min–max) | points in the granite's box |")
print("|---|---|---|---|---|---|---|")
for (body, law), s in p.groupby(["route", "law"], sort=False):
    ins = inside[(inside["route"] == body) & (inside["law"] == law)]
    print(f"| {body.replace('_', ' ')} | `{law}` | {len(s)} | {s['UCS/DT'].min():.1f}–{s['UCS/DT'].max():.1f}"
          f" | {s['BR/DT'].min():.2f}–{s['BR/DT'].max():.2f} | {s['UCS/BR'].min():.1f}–{s['UCS/BR'].max():.1f} | {len(ins)} |")
print(f"| every point | | {len(p)} | {p['UCS/DT'].min():.1f}–{p['UCS/DT'].max():.1f} | {p['BR/DT'].min():.2f}–{p['BR/DT'].max():.2f}"
      f" | {p['UCS/BR'].min():.1f}–{p['UCS/BR'].max():.1f} | {len(inside)} |")
print(f"| the granite (bands' extremes) | | | 29 ({box_x[0]:.1f}–{box_x[1]:.1f}) | 1.35 ({box_y[0]:.2f}–{box_y[1]:.2f})"
      f" | 21.5 ({180 / 10.695:.1f}–{220 / 7.905:.1f}) | |")
