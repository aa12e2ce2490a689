#!/usr/bin/env bash
# Remakes resolution.csv: the rigid-grain model (2.5 mm grains, laws/jiang_bond_rigid_grains.yaml) in uniaxial
# compression and direct tension at 827 and 3,308 discs (r_min 0.6 and 0.3 mm), seeds 1–3: the grain is a
# physical size, so a finer packing puts more discs in each grain (smoother grains) at the same grain count.
#   scenarios/ldb/measured/rigid_grains/run_resolution.sh          (ROCKDEM=build/rockdem)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
out="$root/runs/rigid_grain_resolution"
mkdir -p "$out"
csv="$here/resolution.csv"
echo "r_min_mm,discs,grains,clumps,seed,E_GPa,nu,UCS_MPa,sigma_ci_MPa,sigma_cd_MPa,DT_MPa,peak_strain" > "$csv"
for r in 0.6 0.3; do
  rmax=$(echo "$r * 1.66" | bc -l | sed 's/0*$//')
  for seed in 1 2 3; do
    sets=(--set law=jiang_bond_rigid_grains --set seed=$seed --set vars.grain_size=2.5mm --set phases.0.modifiers.0.rigid=true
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
