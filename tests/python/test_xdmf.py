#!/usr/bin/python3
"""The xdmf recorder's series, read by a real XDMF reader (meshio's TimeSeriesReader), against run.h5 and
series.csv of the same run: counts, positions, radii, velocities, rotations, each disc's stress and share of
broken bonds, the bonds' states and modes, the walls.

Usage: test_xdmf.py RUN_FOLDER (made by tests/python/xdmf_uniaxial.yaml)."""
import pathlib
import sys

import h5py
import meshio
import numpy as np
import pandas as pd

run = pathlib.Path(sys.argv[1])
xdmf = run / "xdmf"


def frame(kind, k):
    """Step k of FOLDER/KIND.xdmf: (steps, time, points, cells, point data, cell data). meshio's
    TimeSeriesReader takes the mesh of the collection's first grid for every step; the discs move and the
    bonds' set changes, so the reader is pointed at grid k for its mesh too."""
    with meshio.xdmf.TimeSeriesReader(xdmf / f"{kind}.xdmf") as reader:
        reader.mesh_grid = reader.collection[k]
        points, cells = reader.read_points_cells()
        t, point_data, cell_data = reader.read_data(k)
        return reader.num_steps, t, points, cells, point_data, cell_data


def expect(condition, message):
    if not condition:
        sys.exit("FAIL: " + message)


h5 = h5py.File(run / "run.h5", "r")
series = pd.read_csv(run / "series.csv")
frames = sorted(xdmf.glob("step_*.h5"))
expect(len(frames) >= 4, f"{len(frames)} frame files")
expect(not list(xdmf.glob("*.part")), "temporary files left")

# Discs, the last step: the state run.h5 holds, bit for bit.
steps, t, points, cells, disc, _ = frame("discs", -1)
n = h5["particles/position"].shape[0]
expect(steps == len(frames), f"{steps} steps in discs.xdmf, {len(frames)} frame files")
expect(t == h5.attrs["time"], f"last time {t} != run.h5's {h5.attrs['time']}")
expect(points.shape == (n, 2) and np.array_equal(points, h5["particles/position"][:]), "positions differ from run.h5")
expect(len(cells) == 1 and cells[0].type == "vertex" and cells[0].data.shape == (n, 1), "one vertex cell per disc")
expect(np.array_equal(cells[0].data[:, 0], np.arange(n)), "vertex cells in disc order")
for name, h5name in [("radius", "radius"), ("velocity", "velocity"), ("angle", "angle"),
                     ("angular_velocity", "angular_velocity")]:
    expect(np.array_equal(disc[name], h5[f"particles/{h5name}"][:]), f"{name} differs from run.h5")

# The bonds, the last step: intact = the contacts with status 1 in run.h5, broken = its events, with their modes.
steps_b, t_b, points_b, cells_b, _, bond = frame("bonds", -1)
expect(steps_b == steps and t_b == t and np.array_equal(points_b, points), "bonds.xdmf out of step with discs.xdmf")
pairs = cells_b[0].data
expect(cells_b[0].type == "line" and pairs.shape[1] == 2, "bonds are two-node line cells")
state, mode = bond["state"][0], bond["mode"][0]
fields = h5["contacts"].attrs["fields"]
fields = (fields.decode() if isinstance(fields, bytes) else fields).split("\n")
status = h5["contacts/state"][:, fields.index("status")]
first, second = h5["contacts/first"][:], h5["contacts/second"][:]
intact_h5 = {(int(i), int(j)) for i, j, s in zip(first, second, status) if s == 1}
intact = {tuple(p) for p in pairs[state == 1].tolist()}
expect(len(intact) > 100 and intact == intact_h5, f"{len(intact)} intact bonds, run.h5 has {len(intact_h5)}")
ev = h5["events"]
broken_h5 = sorted(zip(ev["particle_i"][:].tolist(), ev["particle_j"][:].tolist(), ev["mode"][:].tolist()))
broken = sorted((int(i), int(j), int(m)) for (i, j), m in zip(pairs[state == 2].tolist(), mode[state == 2]))
expect(len(broken) >= 5 and broken == broken_h5, f"{len(broken)} broken bonds, run.h5 has {len(broken_h5)}")
expect(set(np.unique(state)) <= {1, 2} and np.all(mode[state == 1] == 0) and np.all(mode[state == 2] >= 1), "codes")

# Each disc's share of broken bonds, from run.h5's contacts and events.
ever, lost = np.zeros(n), np.zeros(n)
for i, j in list(intact_h5) + [(i, j) for i, j, _ in broken_h5]:
    ever[i] += 1
    ever[j] += 1
for i, j, _ in broken_h5:
    lost[i] += 1
    lost[j] += 1
expected = np.divide(lost, ever, out=np.zeros(n), where=ever > 0)
expect(np.allclose(disc["broken_fraction"], expected, rtol=0, atol=1e-15), "broken_fraction")
expect(np.array_equal(disc["bonds"], ever), "bonds per disc")
expect(disc["broken_fraction"].max() > 0, "no disc lost a bond")

# Each disc's stress (Love–Weber over its own contacts, area π r², compression positive): weighted by its
# area, the discs' stresses sum to the specimen's average stress, sxx_contacts … over width × height.
last = series.iloc[-1]
expect(last["step"] == h5.attrs["step"], "series.csv ends at another step")
area = np.pi * disc["radius"] ** 2
box = last["width[m]"] * last["height[m]"]
for comp, column in [("xx", "sxx_contacts[Pa]"), ("yy", "syy_contacts[Pa]"), ("xy", "sxy_contacts[Pa]")]:
    total = np.sum(disc[f"stress_{comp}"] * area) / box
    scale = abs(last["syy_contacts[Pa]"])
    expect(abs(total - last[column]) <= 1e-8 * scale, f"stress_{comp}: {total} against series.csv's {last[column]}")
expect(last["syy_contacts[Pa]"] > 1e6 and np.median(disc["stress_yy"]) > 0, "the specimen is not loaded")

# The walls, the last step: the platens of run.h5, as segments.
_, _, wall_points, wall_cells, _, wall = frame("walls", -1)
endpoints = h5["walls/endpoints"][:]
expect(np.array_equal(wall_points, endpoints.reshape(-1, 2)), "wall end points")
expect(np.array_equal(wall_cells[0].data, np.arange(2 * len(endpoints)).reshape(-1, 2)), "wall segments")
expect(np.array_equal(wall["force"][0], h5["walls/force"][:]), "wall forces")

# Every step: times increasing, the discs moving, and the bond counts those of series.csv at that step
# (series.csv's last row of the step: a phase's first state replaces the last of the one before).
times, moved = [], 0.0
first_points = frame("discs", 0)[2]
for k in range(steps):
    _, tk, pk, _, _, bk = frame("bonds", k)
    times.append(tk)
    moved = max(moved, np.abs(pk - first_points).max())
    with h5py.File(frames[k], "r") as f:
        step = f.attrs["step"]
    rows = series[series["step"] == step]
    if len(rows):
        expect((bk["state"][0] == 1).sum() == rows.iloc[-1]["bonds_intact[-]"], f"intact bonds at step {step}")
        expect((bk["state"][0] == 2).sum() == rows.iloc[-1]["bonds_broken[-]"], f"broken bonds at step {step}")
expect(all(b > a for a, b in zip(times, times[1:])), "times not increasing")
expect(moved > 1e-5, "the discs did not move")
print(f"ok: {steps} steps, {n} discs, {len(intact)} intact and {len(broken)} broken bonds")
