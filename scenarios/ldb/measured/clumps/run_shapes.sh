#!/usr/bin/env bash
# Remakes shapes.csv: the clump template's shape (members, aspect ratio) against the uniaxial and direct tension
# figures, jiang_bond with the 79 GPa bond modulus of the clumps_modulus_79GPa variant, seeds 1–3.
#   scenarios/ldb/measured/clumps/run_shapes.sh          (ROCKDEM=build/rockdem)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
out="$root/runs/clumps_shapes"
mkdir -p "$out"
echo "members,aspect_ratio,seed,E_GPa,nu,UCS_MPa,sigma_ci_MPa,sigma_cd_MPa,DT_MPa" > "$here/shapes.csv.part"
for shape in "2 1.8" "3 2.2" "3 1.6"; do
  set -- $shape
  for seed in 1 2 3; do
    common=(--set law=jiang_bond --set seed=$seed --set specimen.scenario=specimen_clumps.yaml --set contact_law.modulus=79GPa
            --set specimen.vars.members=$1 --set specimen.vars.aspect_ratio=$2)
    u="$out/m$1_ar$2_${seed}_uniaxial"; t="$out/m$1_ar$2_${seed}_tension"
    rm -rf "$u" "$t"
    "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --quiet --out "$u" "${common[@]}"
    "$rockdem" run "$root/scenarios/ldb/tension.yaml" --quiet --out "$t" "${common[@]}"
    "$here/figures.py" "$u/report.json" "$t/report.json" $1 $2 $seed >> "$here/shapes.csv.part"
  done
done
mv "$here/shapes.csv.part" "$here/shapes.csv"
