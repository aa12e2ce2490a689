#!/usr/bin/env bash
# Remakes resolution.csv: the uniaxial test of laws/jiang_bond_clumps.yaml on two-disc clump specimens of three
# resolutions, the same 31.7 × 63.4 mm and the same size ratio r_max/r_min = 1.66:
#   r_min 0.6 mm (827 clumps, 1,654 member discs), 0.424 mm (about 1,650 clumps, 3,300 members) and 0.212 mm
#   (about 6,600 clumps, 13,200 members); seeds 1–3 (1 at the finest), one thread.   (ROCKDEM=build/rockdem)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
out="$root/runs/clumps_resolution"
mkdir -p "$out"
echo "r_min_mm,seed,clumps,member_discs,E_GPa,nu,UCS_MPa,seconds" > "$here/resolution.csv.part"
for case in "0.6 3" "0.424 3" "0.212 1"; do
  set -- $case
  r_max=$(/usr/bin/python3 -c "print(round($1 * 1.66, 4))")
  for seed in $(seq 1 $2); do
    run="$out/r${1}_${seed}"
    rm -rf "$run"
    start=$(date +%s)
    "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --quiet --out "$run" --set law=jiang_bond_clumps --set seed=$seed \
      --set specimen.scenario=specimen_clumps.yaml --set vars.r_min=${1}mm --set vars.r_max=${r_max}mm --threads 1
    end=$(date +%s)
    /usr/bin/python3 - "$run" $1 $seed $((end - start)) >> "$here/resolution.csv.part" <<'PY'
import json, sys
run, r, seed, secs = sys.argv[1:]
u = json.load(open(run + "/report.json"))
n = u["particles"]
print(f"{r},{seed},{n // 2},{n},{u['young_modulus'] / 1e9},{u['poisson_ratio']},{u['ucs'] / 1e6},{secs}")
PY
  done
done
mv "$here/resolution.csv.part" "$here/resolution.csv"
