"""The friction state of saved specimens (save_specimen files of the linear contact law, whose contact state is
(fn, fs)): per file, the touching disc-disc contacts, the share of them at the Coulomb limit (|fs| >= 0.999 mu fn)
and above 0.9 of it, the mean mobilised friction |fs| / (mu fn), the same limit share over the wall contacts, the
kinetic energy, and the unbalanced force per disc over the mean normal force, with the share of the discs that have two contacts or
fewer and their share of the unbalanced force.
  /usr/bin/python3 slip_fraction.py MU LABEL=FILE.h5 ...   (one CSV row per file on stdout)"""
import sys

import h5py
import numpy as np

mu = float(sys.argv[1])
print("label,step,touching,at_limit,above_0.9,mean_mobilised,wall_at_limit,kinetic_energy_J,"
      "unbalanced_over_mean_fn,share_of_discs_2_or_fewer_contacts,unbalanced_share_discs_2_or_fewer_contacts,unbalanced_share_discs_3_or_more")
for arg in sys.argv[2:]:
    label, path = arg.split("=", 1)
    with h5py.File(path, "r") as f:
        state = f["contacts/state"][:]
        fn, fs = state[:, 0], state[:, 1]
        on = fn > 0
        mobilised = np.abs(fs[on]) / (mu * fn[on])
        wall = f["wall_contacts/state"][:]
        won = wall[:, 0] > 0
        wall_mobilised = np.abs(wall[won, 1]) / (mu * wall[won, 0])
        n = len(f["particles/radius"])
        count = np.bincount(f["contacts/first"][:][on], minlength=n) + np.bincount(f["contacts/second"][:][on], minlength=n)
        count += np.bincount(f["wall_contacts/second"][:][won], minlength=n)  # (wall, disc) pairs
        net = np.linalg.norm(f["particles/force"][:], axis=1)
        v, m = f["particles/velocity"][:], f["particles/mass"][:]
        few = count <= 2
        print(f"{label},{int(f.attrs['step'])},{on.sum()},{np.mean(mobilised >= 0.999):.3f},{np.mean(mobilised > 0.9):.3f},"
              f"{mobilised.mean():.3f},{np.mean(wall_mobilised >= 0.999):.3f},{0.5 * (m * (v ** 2).sum(1)).sum():.3g},"
              f"{net.mean() / fn[on].mean():.3g},{few.mean():.3f},{net[few].sum() / net.sum():.3f},{net[~few].sum() / net.sum():.3f}")
