#!/usr/bin/env bash
# Remakes variants.csv: the rigid-grain model (voronoi_grains with rigid: true, 5 mm grains of the disc specimen)
# and the clump specimen with jiang_bond's bond modulus lowered to bring E back to the granite's, uniaxial and
# direct tension, seeds 1–5.   scenarios/ldb/measured/clumps/run_variants.sh [build/rockdem] [out folder]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${1:-$root/build/rockdem}"
out="${2:-$root/runs/clumps_variants}"
mkdir -p "$out"
csv="$here/variants.csv"
echo "variant,law,seed,E_GPa,nu,UCS_MPa,sigma_ci_MPa,sigma_cd_MPa,DT_MPa" > "$csv.part"
run_pair() {  # variant law seed [--set ...]
  local variant=$1 law=$2 seed=$3; shift 3
  local u="$out/${variant}_${law}_${seed}_uniaxial" t="$out/${variant}_${law}_${seed}_tension"
  rm -rf "$u" "$t"
  "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --quiet --out "$u" --set law=$law --set seed=$seed "$@"
  "$rockdem" run "$root/scenarios/ldb/tension.yaml" --quiet --out "$t" --set law=$law --set seed=$seed "$@"
  /usr/bin/python3 - "$u/report.json" "$t/report.json" "$variant" "$law" "$seed" >> "$csv.part" <<'PY'
import json, sys
u = json.load(open(sys.argv[1])); t = json.load(open(sys.argv[2]))
print(",".join(str(x) for x in [sys.argv[3], sys.argv[4], sys.argv[5], u["young_modulus"] / 1e9, u["poisson_ratio"],
      u["ucs"] / 1e6, u["sigma_ci"] / 1e6, u["sigma_cd"] / 1e6, t["tensile_strength"] / 1e6]))
PY
}
for law in jiang_bond parallel_bond; do
  for seed in 1 2 3 4 5; do
    run_pair rigid_grains $law $seed --set phases.0.modifiers.0.rigid=true
  done
done
for seed in 1 2 3 4 5; do
  run_pair clumps_modulus_79GPa jiang_bond $seed --set specimen.scenario=specimen_clumps.yaml --set contact_law.modulus=79GPa
done
mv "$csv.part" "$csv"
