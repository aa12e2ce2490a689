#!/usr/bin/env bash
# Remakes unbonded.csv: what the unbonded share does to the two tensile strengths of the rigid-grain model (2.5 mm
# grains, laws/jiang_bond_rigid_grains.yaml): direct tension (tension.yaml) and the Brazilian disc in the ISRM jaws
# (brazilian_circle_jaws.yaml), unbonded_fraction 0, 0.15 and 0.30, seeds 1–5, with each report's bond breaks (its
# loading phase, which ends 30 % below the peak) by mode. One thread each.
#   scenarios/ldb/measured/rigid_grains/run_unbonded.sh          (ROCKDEM=build/rockdem)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
out="$root/runs/rigid_grain_unbonded"
mkdir -p "$out"
csv="$here/unbonded.csv"
echo "unbonded_fraction,seed,DT_MPa,DT_breaks,DT_tension_breaks,brazilian_MPa,brazilian_breaks,brazilian_shear_breaks,brazilian_tension_breaks" > "$csv"
for uf in 0 0.15 0.3; do
  for seed in 1 2 3 4 5; do
    sets=(--set law=jiang_bond_rigid_grains --set seed=$seed --set vars.grain_size=2.5mm --set contact_law.unbonded_fraction=$uf)
    t="$out/uf${uf}_${seed}_tension" b="$out/uf${uf}_${seed}_brazilian"
    rm -rf "$t" "$b"
    "$rockdem" run "$root/scenarios/ldb/tension.yaml" --quiet --threads 1 --out "$t" "${sets[@]}" --set phases.0.modifiers.0.rigid=true
    "$rockdem" run "$root/scenarios/ldb/brazilian_circle_jaws.yaml" --quiet --threads 1 --out "$b" "${sets[@]}" --set phases.0.modifiers.1.rigid=true
    /usr/bin/python3 - "$t/report.json" "$b/report.json" "$uf,$seed" >> "$csv" <<'PY'
import json, sys
t, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
print(",".join([sys.argv[3], "%.4g" % (t["tensile_strength"] / 1e6), str(sum(t["bonds_broken"].values())),
                str(t["bonds_broken"]["tension"]), "%.4g" % (b["tensile_strength"] / 1e6),
                str(sum(b["bonds_broken"].values())), str(b["bonds_broken"]["shear"]), str(b["bonds_broken"]["tension"])]))
PY
  done
done
cat "$csv"
