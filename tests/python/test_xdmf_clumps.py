"""A clump run's xdmf frames, read as ParaView reads them (meshio's XDMF reader): every disc carries its clump,
the members of one clump keep their distances from frame to frame (they move rigidly), and the clump field is
run.h5's particles/clump."""
import glob
import sys

import h5py
import meshio
import numpy as np

run = sys.argv[1]
with meshio.xdmf.TimeSeriesReader(f"{run}/xdmf/discs.xdmf") as reader:
    points, _ = reader.read_points_cells()
    frames = [reader.read_data(k) for k in range(reader.num_steps)]
assert len(frames) >= 3, f"only {len(frames)} frames"
with h5py.File(f"{run}/run.h5") as f:
    clump = f["particles/clump"][:]
    members = f["clumps/members"][:]
    first = f["clumps/first"][:]
fail = []
last = frames[-1][1]
if not np.array_equal(last["clump"].astype(int), clump):
    fail.append("the last frame's clump field is not run.h5's particles/clump")
counts = np.bincount(clump[clump >= 0])
if not (counts == 2).all():
    fail.append(f"clumps of {sorted(set(counts))} members, expected 2")
# Rigid: the distance between the two members of every clump is the same in the first and the last frame
# (each frame's positions are in its own file, xdmf/step_*.h5).
def separations(pos):
    return np.array([np.linalg.norm(pos[members[first[c] + 1]] - pos[members[first[c]]]) for c in range(len(first) - 1)])
steps = sorted(glob.glob(f"{run}/xdmf/step_*.h5"))
with h5py.File(steps[0]) as a, h5py.File(steps[-1]) as b:
    d0, d1 = separations(a["discs/position"][:]), separations(b["discs/position"][:])
if np.abs(d1 - d0).max() > 1e-12 * d0.max():
    fail.append(f"member distances changed by up to {np.abs(d1 - d0).max()} m between the first and last frame")
if fail:
    print("FAIL: " + "; ".join(fail))
    sys.exit(1)
print(f"ok: {len(points)} discs, {len(first) - 1} clumps, {len(frames)} frames")
