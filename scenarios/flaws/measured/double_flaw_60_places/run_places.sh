#!/usr/bin/env bash
# The double flaw at 60° (scenarios/flaws/double_flaw.yaml), seeds 1–5: jiang_bond at 827, 3,308 and 13,230
# discs, parallel_bond at 3,308 (its shipped and its calibrated set), variants of the jiang_bond set at 3,308 (one
# or two changes each, the strip's tensile strength among them) and both laws at 13,230 run past the peak, then
# break_places.py on each set. Two runs
# at once, one thread each; 48 minutes on the project's 2-core machine with the specimens in the cache
# (building the 13,230-disc one takes about 4 more).
# Usage: scenarios/flaws/measured/double_flaw_60_places/run_places.sh [ROCKDEM] [WORK_FOLDER]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../../.." && pwd)
rockdem=${1:-$root/build/rockdem}
work=${2:-$(mktemp -d)}
[ -x "$rockdem" ] || { echo "$0: $rockdem is not an executable" >&2; exit 2; }
# name, law, r_min, r_max, and any further --set of the set (sets 5–14: experiments on the shipped jiang_bond
# set, not calibrated sets, each admissible: no unbonded pairs; a strength scatter of 5 % instead of 20 %; the
# residual friction 0.5 instead of 1; the residual rolling limit of a point contact (ζ 1) instead of a flat one (3);
# the moment strength at a third of its bound (the elastic strip's first-yield moment, as the parallel bond's);
# the shear envelope's peak at 150 instead of 300 MPa; kn/ks 1.2 instead of 2; the test run on to 70 % below its
# peak instead of 30 %; the first two together; no unbonded pairs and no scatter, where the seeds then draw nothing
# and the five runs are one); the strip's tensile strength
# raised to 600, 800, 1,000 and 2,000 MPa (1,000 MPa also with no unbonded pairs and with the shear peak at 200 MPa,
# 1,000 and 2,000 MPa with 45 % of the pairs unbonded);
# the parallel bond's calibrated set (scenarios/ldb/measured/calibrate_parallel_bond/, rounded); the 2,000 MPa
# strip at 13,230 discs, with the scenario's stop and run on; both shipped sets at 13,230 discs
# run on to 70 % below the peak; last, the shipped jiang_bond set loaded 4 and 16 times more slowly (the platens at
# 0.0125 and 0.003125 m/s instead of 0.05), and at 0.0125 m/s with the load phase's local damping at 0.2 instead of 0.7.
sets=("jiang_bond_827 jiang_bond 0.6mm 0.996mm" "jiang_bond_3308 jiang_bond 0.3mm 0.498mm"
      "parallel_bond_3308 parallel_bond 0.3mm 0.498mm" "jiang_bond_13230 jiang_bond 0.15mm 0.249mm"
      "jiang_bond_unbonded_0_3308 jiang_bond 0.3mm 0.498mm --set contact_law.unbonded_fraction=0"
      "jiang_bond_scatter_0.05_3308 jiang_bond 0.3mm 0.498mm --set contact_law.scatter_cv=0.05"
      "jiang_bond_friction_0.5_3308 jiang_bond 0.3mm 0.498mm --set contact_law.friction=0.5"
      "jiang_bond_rolling_residual_1_3308 jiang_bond 0.3mm 0.498mm --set contact_law.rolling_residual=1.0"
      "jiang_bond_rolling_factor_0.33_3308 jiang_bond 0.3mm 0.498mm --set contact_law.rolling_factor=0.3333"
      "jiang_bond_shear_150MPa_3308 jiang_bond 0.3mm 0.498mm --set contact_law.shear_strength=150MPa"
      "jiang_bond_stiffness_ratio_1.2_3308 jiang_bond 0.3mm 0.498mm --set contact_law.stiffness_ratio=1.2"
      "jiang_bond_peak_drop_0.7_3308 jiang_bond 0.3mm 0.498mm --set phases.1.stop.peak_drop=0.7"
      "jiang_bond_unbonded_0_scatter_0.05_3308 jiang_bond 0.3mm 0.498mm --set contact_law.unbonded_fraction=0 --set contact_law.scatter_cv=0.05"
      "jiang_bond_unbonded_0_no_scatter_3308 jiang_bond 0.3mm 0.498mm --set contact_law.unbonded_fraction=0 --set contact_law.strength_scatter=none"
      "jiang_bond_tensile_600MPa_3308 jiang_bond 0.3mm 0.498mm --set contact_law.tensile_strength=600MPa"
      "jiang_bond_tensile_800MPa_3308 jiang_bond 0.3mm 0.498mm --set contact_law.tensile_strength=800MPa"
      "jiang_bond_tensile_1000MPa_3308 jiang_bond 0.3mm 0.498mm --set contact_law.tensile_strength=1000MPa"
      "jiang_bond_tensile_2000MPa_3308 jiang_bond 0.3mm 0.498mm --set contact_law.tensile_strength=2000MPa"
      "jiang_bond_tensile_1000MPa_unbonded_0_3308 jiang_bond 0.3mm 0.498mm --set contact_law.tensile_strength=1000MPa --set contact_law.unbonded_fraction=0"
      "jiang_bond_tensile_1000MPa_unbonded_0.45_3308 jiang_bond 0.3mm 0.498mm --set contact_law.tensile_strength=1000MPa --set contact_law.unbonded_fraction=0.45"
      "jiang_bond_tensile_2000MPa_unbonded_0.45_3308 jiang_bond 0.3mm 0.498mm --set contact_law.tensile_strength=2000MPa --set contact_law.unbonded_fraction=0.45"
      "jiang_bond_tensile_1000MPa_shear_200MPa_3308 jiang_bond 0.3mm 0.498mm --set contact_law.tensile_strength=1000MPa --set contact_law.shear_strength=200MPa"
      "parallel_bond_calibrated_3308 parallel_bond 0.3mm 0.498mm --set contact_law.tensile_strength=50MPa --set contact_law.shear_strength=363.1MPa --set contact_law.modulus=78.23GPa --set contact_law.bond_modulus=58.30GPa"
      "jiang_bond_tensile_2000MPa_13230 jiang_bond 0.15mm 0.249mm --set contact_law.tensile_strength=2000MPa"
      "jiang_bond_tensile_2000MPa_peak_drop_0.7_13230 jiang_bond 0.15mm 0.249mm --set contact_law.tensile_strength=2000MPa --set phases.1.stop.peak_drop=0.7"
      "jiang_bond_peak_drop_0.7_13230 jiang_bond 0.15mm 0.249mm --set phases.1.stop.peak_drop=0.7"
      "parallel_bond_peak_drop_0.7_13230 parallel_bond 0.15mm 0.249mm --set phases.1.stop.peak_drop=0.7"
      "jiang_bond_platen_0.0125_3308 jiang_bond 0.3mm 0.498mm --set phases.1.controllers.0.velocity=0.0125m/s"
      "jiang_bond_platen_0.003125_3308 jiang_bond 0.3mm 0.498mm --set phases.1.controllers.0.velocity=0.003125m/s"
      "jiang_bond_platen_0.0125_damping_0.2_3308 jiang_bond 0.3mm 0.498mm --set phases.1.controllers.0.velocity=0.0125m/s --set phases.1.local_damping=0.2")
jobs=()
for s in "${sets[@]}"; do
  read -r name law r_min r_max extra <<<"$s"
  for seed in 1 2 3 4 5; do
    jobs+=("$rockdem run $root/scenarios/flaws/double_flaw.yaml --set law=$law --set vars.r_min=$r_min --set vars.r_max=$r_max --set vars.angle=60deg --set seed=$seed ${extra:-} --out $work/$name/seed$seed --threads 1 --quiet")
  done
done
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} sh -c "{}"
for s in "${sets[@]}"; do
  read -r name _ <<<"$s"
  mkdir -p "$here/$name"
  /usr/bin/python3 "$here/../break_places.py" "$here/$name" "$work/$name"/seed{1,2,3,4,5} > "$here/$name/summary.md"
  echo "$name: $(grep -l '"coalescence_stress": [0-9]' "$work/$name"/seed*/report.json 2>/dev/null | wc -l) of 5 coalesced"
done
