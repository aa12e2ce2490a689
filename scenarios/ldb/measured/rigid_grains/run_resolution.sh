#!/usr/bin/env bash
# Remakes resolution.csv: the rigid-grain model (2.5 mm grains, laws/jiang_bond_rigid_grains.yaml) in uniaxial
# compression and direct tension at 827 and 3,308 discs (r_min 0.6 and 0.3 mm), seeds 1–3: the grain is a
# physical size, so a finer packing puts more discs in each grain (smoother grains) at the same grain count.
# With LAW=parallel_bond the same for laws/parallel_bond_rigid_grains.yaml at its calibration's best point
# (calibrate_parallel_bond_rigid_grains, eval 14), into resolution_parallel_bond.csv.
#   scenarios/ldb/measured/rigid_grains/run_resolution.sh          (ROCKDEM=build/rockdem, LAW=jiang_bond)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
law_sets=(--set law=jiang_bond_rigid_grains)
out="$root/runs/rigid_grain_resolution"
csv="$here/resolution.csv"
if [ "${LAW:-jiang_bond}" = parallel_bond ]; then
  law_sets=(--set law=parallel_bond_rigid_grains --set "contact_law.tensile_strength=50 MPa"
            --set "contact_law.shear_strength=170.2 MPa" --set "contact_law.modulus=42.39 GPa"
            --set "contact_law.bond_modulus=31.19 GPa")
  out="$root/runs/rigid_grain_resolution_parallel_bond"
  csv="$here/resolution_parallel_bond.csv"
fi
mkdir -p "$out"
echo "r_min_mm,discs,grains,clumps,seed,E_GPa,nu,UCS_MPa,sigma_ci_MPa,sigma_cd_MPa,DT_MPa,peak_strain" > "$csv"
for r in 0.6 0.3; do
  rmax=$(echo "$r * 1.66" | bc -l | sed 's/0*$//')
  for seed in 1 2 3; do
    sets=("${law_sets[@]}" --set seed=$seed --set vars.grain_size=2.5mm --set phases.0.modifiers.0.rigid=true
          --set "vars.r_min=${r}mm" --set "vars.r_max=${rmax}mm")
    u="$out/r${r}_${seed}_uniaxial" t="$out/r${r}_${seed}_tension"
    rm -rf "$u" "$t"
    "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --quiet --threads 2 --out "$u" "${sets[@]}"
    "$rockdem" run "$root/scenarios/ldb/tension.yaml" --quiet --threads 2 --out "$t" "${sets[@]}"
    grains=$(grep -o '[0-9]* grains of mean size' "$u/log.txt" | head -1 | cut -d' ' -f1)
    clumps=$(grep -o '[0-9]* grains made rigid clumps' "$u/log.txt" | head -1 | cut -d' ' -f1)
    /usr/bin/python3 - "$u/report.json" "$t/report.json" "$r" "$grains,$clumps,$seed" >> "$csv" <<'PY'
import json, sys
u, t = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
print(",".join([sys.argv[3], str(u.get("particles", "")), sys.argv[4]] + ["%.4g" % x for x in (u["young_modulus"] / 1e9,
      u["poisson_ratio"], u["ucs"] / 1e6, u["sigma_ci"] / 1e6, u["sigma_cd"] / 1e6, t["tensile_strength"] / 1e6, u["peak_strain"])]))
PY
  done
done
cat "$csv"
