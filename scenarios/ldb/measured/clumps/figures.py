#!/usr/bin/python3
"""One CSV row of the clump tables: the leading fields given, then E [GPa], ν, UCS, σ_ci, σ_cd [MPa] of a uniaxial
report and the direct tensile strength [MPa] of a tension report.
   figures.py UNIAXIAL/report.json TENSION/report.json FIELD ..."""
import json
import sys

u = json.load(open(sys.argv[1]))
t = json.load(open(sys.argv[2]))
print(",".join(str(x) for x in sys.argv[3:] + [u["young_modulus"] / 1e9, u["poisson_ratio"], u["ucs"] / 1e6,
      u["sigma_ci"] / 1e6, u["sigma_cd"] / 1e6, t["tensile_strength"] / 1e6]))
