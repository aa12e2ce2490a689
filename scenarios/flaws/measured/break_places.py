#!/usr/bin/env python3
"""Where a flawed specimen's bonds break: by distance from the specimen's free lateral surfaces and from the
flaws, before and after the peak, and by break mode; and where its macro-cracks start, in flaw lengths.

    /usr/bin/python3 scenarios/flaws/measured/break_places.py OUT_FOLDER RUN_FOLDER...

Each RUN_FOLDER is a `rockdem run` folder of a uniaxial test (run.h5, curve.csv). The bands are in mean disc
diameters d (curve.csv's `mean_diameter`), so that they mean the same at every resolution: the flaw band is
every bond within 3 d of a flaw's outline (its segment widened by half the aperture), else the lateral band
every bond within 3 d of the left or right surface (the discs' extreme x at the test's start), the rest the
interior. The bonds are those of the final contact list, intact or broken, and every pair an event broke (a
broken bond whose discs moved apart leaves the list); the breaks are the reported phase's (from curve.csv's
`first_event`, as the crack analysis counts them). A bond's place is the midpoint of its two discs' centres in
the final state (the axial strain at the end is about 0.2 %: the
places move by well under a disc). OUT_FOLDER/bands.csv gets one row per run and band (with, per break mode, the
share of the band's breaks and the share of those under a tensile normal force). The crack analysis
(components/analysis/CRACKS.md) names a crack's origin "tip" only within 3 d of a tip, a zone that shrinks with
the discs; OUT_FOLDER/crack_starts.csv gives each run's macro-cracks by their start point's distance from the
nearest flaw outline in flaw lengths L, a physical measure, with the run's coalescence category and first
crack type. stdout: both as mean ± sd over the runs.
"""
import csv
import json
import math
import os
import sys

import h5py
import numpy as np
import pandas as pd

BAND_DIAMETERS = 3.0
MODES = {1: "tension", 2: "shear", 3: "rolling", 4: "compression", 5: "combined"}  # framework/break_modes.hpp


def header_value(path, key):
    with open(path) as f:
        first = f.readline()
    for item in first.lstrip("# ").split():
        k, _, v = item.partition("=")
        if k == key:
            return v
    raise SystemExit(f"{path}: no {key}= in its first line")


def flaw_distance(points, flaws):
    """Distance of each point from the nearest flaw outline (segment ± half the aperture, not below 0)."""
    best = np.full(len(points), np.inf)
    for g in flaws:
        cx, cy, length, aperture, angle = g[0], g[1], g[2], g[3], g[4]
        u = np.array([math.cos(angle), math.sin(angle)])
        a = np.array([cx, cy]) - 0.5 * length * u
        d = points - a
        t = np.clip(d @ u, 0.0, length)
        nearest = a + np.outer(t, u)
        best = np.minimum(best, np.maximum(np.linalg.norm(points - nearest, axis=1) - 0.5 * aperture, 0.0))
    return best


def analyse(folder):
    h = h5py.File(f"{folder}/run.h5", "r")
    pos = h["particles/position"][:]
    first, second = h["contacts/first"][:], h["contacts/second"][:]
    fields = h["contacts"].attrs["fields"]
    fields = (fields.decode() if isinstance(fields, bytes) else str(fields)).split("\n")
    if "status" not in fields:
        raise SystemExit(f"{folder}/run.h5: the law {h['contacts'].attrs.get('law')} stores no bond status")
    status = h["contacts/state"][:, fields.index("status")]
    ever_bonded = (status == 1) | (status == 2)
    start = int(header_value(f"{folder}/curve.csv", "first_event"))
    ev_points = h["events/point"][start:]
    ev_mode = h["events/mode"][start:]
    ev_time = h["events/time"][start:]
    ev_fn = h["events/normal_force"][start:]  # compression positive
    ev_i, ev_j = h["events/particle_i"][:], h["events/particle_j"][:]
    pairs = set(zip(first[ever_bonded].tolist(), second[ever_bonded].tolist()))
    pairs |= {(min(a, b), max(a, b)) for a, b in zip(ev_i.tolist(), ev_j.tolist())}
    pair_i, pair_j = (np.array(v, dtype=np.int64) for v in zip(*sorted(pairs)))
    mids = 0.5 * (pos[pair_i] + pos[pair_j])
    flaws = h["flaws/geometry"][:] if "flaws/geometry" in h else np.zeros((0, 6))
    d = float(header_value(f"{folder}/curve.csv", "mean_diameter"))
    law = header_value(f"{folder}/curve.csv", "law")
    curve = pd.read_csv(f"{folder}/curve.csv", comment="#")
    peak_time = float(curve["time"].iloc[int(curve["stress"].to_numpy().argmax())])
    # The lateral surfaces where the test began (the report's width and centre: the discs' extreme x then), not
    # where they ended: a flake that fell off the side would move them.
    width = float(header_value(f"{folder}/curve.csv", "diameter"))
    centre_x = float(header_value(f"{folder}/curve.csv", "centre_x"))
    x_lo, x_hi = centre_x - 0.5 * width, centre_x + 0.5 * width

    def band_of(points):
        lateral = np.minimum(points[:, 0] - x_lo, x_hi - points[:, 0]) < BAND_DIAMETERS * d
        near_flaw = flaw_distance(points, flaws) < BAND_DIAMETERS * d
        return np.where(near_flaw, "flaw", np.where(lateral, "lateral", "interior"))

    cracks = pd.read_csv(f"{folder}/cracks.csv")
    starts = cracks[["start_x[m]", "start_y[m]"]].to_numpy()
    flaw_length = float(np.min(flaws[:, 2])) if len(flaws) else float("nan")
    start_distance = flaw_distance(starts, flaws) / flaw_length
    with open(f"{folder}/report.json") as f:
        report = json.load(f)
    crack_row = {
        "run": folder.rstrip("/").split("/")[-1],
        "law": law,
        "particles": len(pos),
        "peak_MPa": float(report["peak_stress"]) / 1e6,
        "coalescence_MPa": float(report["coalescence_stress"]) / 1e6 if report.get("coalescence_stress") is not None else float("nan"),
        "coalescence_category": report.get("coalescence_category") or "none",
        "first_crack_type": report.get("first_crack_type") or "none",
        "macro_cracks": len(cracks),
        "named_tip": int(np.sum(cracks["origin"] == "tip")),
        "named_face": int(np.sum(cracks["origin"] == "face")),
        "named_far_field": int(np.sum(cracks["origin"] == "far-field")),
        "start_within_0.25L": float(np.mean(start_distance < 0.25)),
        "start_within_0.5L": float(np.mean(start_distance < 0.5)),
        "start_median_over_L": float(np.median(start_distance)),
        "micro_cracks_in_cracks_within_0.5L": float(cracks["micro_cracks"][start_distance < 0.5].sum() / max(1, cracks["micro_cracks"].sum())),
    }
    bond_band = band_of(mids)
    ev_band = band_of(ev_points)
    rows = []
    for band in ("lateral", "flaw", "interior"):
        in_band = ev_band == band
        pre = in_band & (ev_time <= peak_time)
        row = {
            "run": folder.rstrip("/").split("/")[-1],
            "law": law,
            "particles": len(pos),
            "band": band,
            "bonds": int(np.sum(bond_band == band)),
            "bond_share": float(np.mean(bond_band == band)),
            "breaks_to_peak": int(np.sum(pre)),
            "breaks_to_peak_share": float(np.sum(pre) / max(1, np.sum(ev_time <= peak_time))),
            "breaks": int(np.sum(in_band)),
            "breaks_share": float(np.sum(in_band) / max(1, len(ev_band))),
        }
        for code, name in MODES.items():
            of_mode = in_band & (ev_mode == code)
            row[f"{name}_share_of_band"] = float(np.sum(of_mode) / max(1, np.sum(in_band)))
            row[f"{name}_under_tension"] = float(np.sum(of_mode & (ev_fn < 0)) / np.sum(of_mode)) if np.any(of_mode) else float("nan")
        rows.append(row)
    return rows, crack_row


def write(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.4f}" if isinstance(v, float) else v) for k, v in r.items()})


def mean_sd(values, scale=100, unit=" %"):
    v = np.array(values) * scale
    return f"{v.mean():.1f} ± {v.std(ddof=1) if len(v) > 1 else 0:.1f}{unit}"


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    rows, crack_rows = [], []
    for folder in sys.argv[2:]:
        r, c = analyse(folder)
        rows += r
        crack_rows.append(c)
    write(f"{out}/bands.csv", rows)
    write(f"{out}/crack_starts.csv", crack_rows)
    c = crack_rows
    coalesced = sum(not math.isnan(r["coalescence_MPa"]) for r in c)
    print(f"{len(c)} runs; peak {mean_sd([r['peak_MPa'] for r in c], 1, ' MPa')}; the flaws coalesce in {coalesced} of {len(c)}")
    print()
    print(f"Bands of {BAND_DIAMETERS:g} mean disc diameters; mean ± sd over the runs")
    print("| band | share of the bonds | share of the breaks to the peak | share of all breaks | rolling / shear / tension share of the band's breaks |")
    print("|---|---|---|---|---|")
    for band in ("lateral", "flaw", "interior"):
        sel = [r for r in rows if r["band"] == band]
        modes = " / ".join(f"{100 * np.mean([r[f'{m}_share_of_band'] for r in sel]):.0f}" for m in ("rolling", "shear", "tension"))
        print(f"| {band} | {mean_sd([r['bond_share'] for r in sel])} | {mean_sd([r['breaks_to_peak_share'] for r in sel])} | "
              f"{mean_sd([r['breaks_share'] for r in sel])} | {modes} % |")
    print()
    def under_tension(m):  # pooled over the runs and bands: breaks of mode m under tension / breaks of mode m
        of_mode = [r["breaks"] * r[f"{m}_share_of_band"] for r in rows]
        under = [n * r[f"{m}_under_tension"] for n, r in zip(of_mode, rows) if n > 0]
        return sum(under) / sum(of_mode) if sum(of_mode) > 0 else None
    shares = [(m, under_tension(m)) for m in MODES.values()]
    print("Breaks under a tensile normal force (all the runs' breaks of each mode):",
          ", ".join(f"{m} {100 * v:.0f} %" for m, v in shares if v is not None))
    total = sum(r["breaks"] for r in rows)
    print("Breaks of each mode (all the runs):", ", ".join(
        f"{m} {100 * sum(r['breaks'] * r[f'{m}_share_of_band'] for r in rows) / total:.0f} %" for m in MODES.values()
        if any(r[f"{m}_share_of_band"] > 0 for r in rows)))

    def per_bond(band):  # the band's breaks before the peak per bond, over the interior's
        sel = {r["run"]: r for r in rows if r["band"] == band}
        inner = {r["run"]: r for r in rows if r["band"] == "interior"}
        return [(sel[k]["breaks_to_peak_share"] / sel[k]["bond_share"]) / (inner[k]["breaks_to_peak_share"] / inner[k]["bond_share"])
                for k in sel if sel[k]["bond_share"] > 0 and inner[k]["breaks_to_peak_share"] > 0]
    print("Breaks before the peak per bond, over the interior's: flaw band", mean_sd(per_bond("flaw"), 1, " ×") + ";",
          "lateral band", mean_sd(per_bond("lateral"), 1, " ×"))
    print()
    print("| macro-cracks a run | named tip / face / far-field | starting within 0.25 L / 0.5 L of a flaw | median start distance | micro-cracks of cracks starting within 0.5 L |")
    print("|---|---|---|---|---|")
    print(f"| {mean_sd([r['macro_cracks'] for r in c], 1, '')} | "
          f"{np.mean([r['named_tip'] for r in c]):.1f} / {np.mean([r['named_face'] for r in c]):.1f} / {np.mean([r['named_far_field'] for r in c]):.1f} | "
          f"{mean_sd([r['start_within_0.25L'] for r in c])} / {mean_sd([r['start_within_0.5L'] for r in c])} | "
          f"{mean_sd([r['start_median_over_L'] for r in c], 1, ' L')} | {mean_sd([r['micro_cracks_in_cracks_within_0.5L'] for r in c])} |")


if __name__ == "__main__":
    main()
