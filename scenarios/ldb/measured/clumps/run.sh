#!/usr/bin/env bash
# Remakes clumps.csv: the uniaxial and direct tension tests of each law on the disc specimen and on the
# two-disc clump specimen (specimen_clumps.yaml), seeds 1–5 of the bond draws, one run at a time.
#   scenarios/ldb/measured/clumps/run.sh [build/rockdem] [out folder]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${1:-$root/build/rockdem}"
out="${2:-$root/runs/clumps_table}"
mkdir -p "$out"
csv="$here/clumps.csv"
echo "specimen,law,seed,E_GPa,nu,UCS_MPa,sigma_ci_MPa,sigma_cd_MPa,DT_MPa" > "$csv.part"
for specimen in specimen.yaml specimen_clumps.yaml; do
  for law in jiang_bond parallel_bond; do
    for seed in 1 2 3 4 5; do
      u="$out/${specimen%.yaml}_${law}_${seed}_uniaxial"
      t="$out/${specimen%.yaml}_${law}_${seed}_tension"
      rm -rf "$u" "$t"
      "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --quiet --out "$u" --set law=$law --set seed=$seed --set specimen.scenario=$specimen
      "$rockdem" run "$root/scenarios/ldb/tension.yaml" --quiet --out "$t" --set law=$law --set seed=$seed --set specimen.scenario=$specimen
      "$here/figures.py" "$u/report.json" "$t/report.json" "$specimen" "$law" "$seed" >> "$csv.part"
    done
  done
done
mv "$csv.part" "$csv"
