#!/usr/bin/env bash
# Remakes brazilian.csv: the suite's Brazilian test (brazilian_circle_jaws.yaml, the disc packed inside its circle,
# ISRM jaws) on the disc specimen with laws/jiang_bond.yaml and on its clump twin
# (specimen_disc_circle_clumps.yaml) with laws/jiang_bond_clumps.yaml, seeds 1–5.   (ROCKDEM=build/rockdem)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
out="$root/runs/clumps_brazilian"
mkdir -p "$out"
echo "specimen,law,seed,brazilian_MPa" > "$here/brazilian.csv.part"
for pair in "specimen_disc_circle.yaml jiang_bond" "specimen_disc_circle_clumps.yaml jiang_bond_clumps"; do
  set -- $pair
  for seed in 1 2 3 4 5; do
    run="$out/${1%.yaml}_${2}_${seed}"
    rm -rf "$run"
    "$rockdem" run "$root/scenarios/ldb/brazilian_circle_jaws.yaml" --quiet --out "$run" --set law=$2 --set seed=$seed --set specimen.scenario=$1
    /usr/bin/python3 -c "import json,sys; print('$1,$2,$seed,' + str(json.load(open('$run/report.json'))['tensile_strength'] / 1e6))" >> "$here/brazilian.csv.part"
  done
done
mv "$here/brazilian.csv.part" "$here/brazilian.csv"
