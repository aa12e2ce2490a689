#!/usr/bin/env bash
# Remakes brazilian_size.csv: is the Brazilian strength of the rigid-grain model a property of the 30 mm disc?
# The Brazilian disc in the ISRM jaws (brazilian_circle_jaws.yaml) packed at D = 30.2, 50 and 75 mm from the same
# disc sizes (specimen_disc_circle.yaml's `diameter`), seeds 1–5, for the rigid-grain start set
# (laws/jiang_bond_rigid_grains.yaml, 2.5 mm rigid grains) and the shipped disc set (laws/jiang_bond.yaml), with
# each report's bond breaks by mode and its kinetic-to-strain energy ratio at the peak. One thread each.
#   scenarios/ldb/measured/rigid_grains/run_brazilian_size.sh          (ROCKDEM=build/rockdem)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
out="$root/runs/rigid_grain_brazilian_size"
mkdir -p "$out"
csv="$here/brazilian_size.csv"
echo "model,diameter_mm,seed,discs,brazilian_MPa,split_through_centre,breaks,shear_breaks,tension_breaks,rolling_breaks,kinetic_to_strain_at_peak" > "$csv"
for model in rigid_grains discs; do
  for d in 30.2 50 75; do
    for seed in 1 2 3 4 5; do
      sets=(--set seed=$seed --set specimen.vars.diameter=${d}mm)
      if [ "$model" = rigid_grains ]; then
        sets+=(--set law=jiang_bond_rigid_grains --set vars.grain_size=2.5mm --set phases.0.modifiers.1.rigid=true)
      fi
      b="$out/${model}_${d}_${seed}"
      rm -rf "$b"
      "$rockdem" run "$root/scenarios/ldb/brazilian_circle_jaws.yaml" --quiet --threads 1 --out "$b" "${sets[@]}"
      /usr/bin/python3 - "$b/report.json" "$model,$d,$seed" >> "$csv" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))
k = b["bonds_broken"]
print(",".join([sys.argv[2], str(b["particles"]), "%.4g" % (b["tensile_strength"] / 1e6),
                str(int(b["split_through_centre"])), str(sum(k.values())), str(k.get("shear", 0)),
                str(k.get("tension", 0)), str(k.get("rolling", 0)), "%.3g" % b["kinetic_to_strain_energy_at_peak"]]))
PY
    done
  done
done
cat "$csv"
