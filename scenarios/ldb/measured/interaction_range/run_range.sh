#!/usr/bin/env bash
# Remakes range.csv: what the interaction range (bond_installer `interaction_range` γ: bond every pair whose
# centre distance is at most γ·(r_i + r_j), Scholtès & Donzé 2013) does to the shipped disc set
# (laws/jiang_bond.yaml, 827 discs): uniaxial (uniaxial.yaml), direct tension (tension.yaml) and the Brazilian
# disc in the ISRM jaws (brazilian_circle_jaws.yaml), γ = 1 (off: the 0.01 mm contact tolerance), 1.05, 1.1, 1.2,
# seeds 1–5, with the bonds each installer made and how many of them bridge a gap wider than the tolerance.
# The strength bounds of contact_laws/README.md §4 are for a strip of no length: a strip bridging a gap can
# carry less (§4, "Bonds across a gap"), so these figures are upper bounds of what the range buys. One thread each.
#   scenarios/ldb/measured/interaction_range/run_range.sh          (ROCKDEM=build/rockdem)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
out="$root/runs/interaction_range"
mkdir -p "$out"
csv="$here/range.csv"
echo "range,seed,bonds,bridging,E_GPa,nu,UCS_MPa,DT_MPa,brazilian_MPa,brazilian_split" > "$csv"
for g in 1 1.05 1.1 1.2; do
  for seed in 1 2 3 4 5; do
    u="$out/g${g}_${seed}_uniaxial" t="$out/g${g}_${seed}_tension" b="$out/g${g}_${seed}_brazilian"
    rm -rf "$u" "$t" "$b"
    "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --quiet --threads 1 --out "$u" --set seed=$seed \
      --set phases.0.modifiers.1.interaction_range=$g
    "$rockdem" run "$root/scenarios/ldb/tension.yaml" --quiet --threads 1 --out "$t" --set seed=$seed \
      --set phases.0.modifiers.1.interaction_range=$g
    "$rockdem" run "$root/scenarios/ldb/brazilian_circle_jaws.yaml" --quiet --threads 1 --out "$b" --set seed=$seed \
      --set phases.0.modifiers.2.interaction_range=$g
    /usr/bin/python3 - "$u" "$t" "$b" "$g,$seed" >> "$csv" <<'PY'
import json, re, sys
u, t, b = (json.load(open(d + "/report.json")) for d in sys.argv[1:4])
log = open(sys.argv[1] + "/log.txt").read()
made = re.search(r"bond_installer: (\d+) bonds", log).group(1)
m = re.search(r"; (\d+) of them bridge", log)
print(",".join([sys.argv[4], made, m.group(1) if m else "0", "%.4g" % (u["young_modulus"] / 1e9),
                "%.3g" % u["poisson_ratio"], "%.4g" % (u["ucs"] / 1e6), "%.4g" % (t["tensile_strength"] / 1e6),
                "%.4g" % (b["tensile_strength"] / 1e6), str(int(b["split_through_centre"]))]))
PY
  done
done
cat "$csv"
