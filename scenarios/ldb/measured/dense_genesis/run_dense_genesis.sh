#!/usr/bin/env bash
# The suite on a denser specimen: scenarios/ldb copied to a work folder with the three specimen files' packers
# frictionless (`packing_contact_law: {friction: 0}`; the later phases and the tests as shipped, but the Brazilian
# disc's installation runs inside its packer, so it is frictionless too), then
# the shipped jiang_bond set over bond seeds 1-5 on packing 7 (827 discs), as suite_sweep.yaml runs it; and the
# double flaw of scenarios/flaws at 60 degrees on the 3,308-disc specimen, both laws, seeds 1-5; and, to compare,
# the shipped 827- and 3,308-disc specimens of packing 7 built as shipped. About 3 minutes here, two runs at once.
#   scenarios/ldb/measured/dense_genesis/run_dense_genesis.sh
# Writes sweep.md, sweep.csv, double_flaw_60_3308.md, double_flaw_60_3308.csv and specimens.md (each specimen's
# log lines: its phases' steps, porosity, coordination) beside this script; the work folder is
# ${TMPDIR:-/tmp}/rockdem_dense_genesis.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$here/../../../..
rockdem=${ROCKDEM:-$root/build/rockdem}
work=${TMPDIR:-/tmp}/rockdem_dense_genesis
rm -rf "$work"
mkdir -p "$work/ldb" "$work/flaws"
cp -r "$root"/scenarios/ldb/*.yaml "$root/scenarios/ldb/laws" "$work/ldb/"
cp -r "$root"/scenarios/flaws/*.yaml "$root/scenarios/flaws/laws" "$work/flaws/"
law='contact_law: {name: linear, modulus: 60 GPa, stiffness_ratio: 2.5, friction: 0.1}'
for f in specimen.yaml specimen_disc.yaml specimen_disc_circle.yaml; do
  grep -qx "$law" "$work/ldb/$f" || { echo "$0: $f has no line '$law'" >&2; exit 1; }
  sed -i "s/^$law\$/&\npacking_contact_law: {friction: 0}/" "$work/ldb/$f"
done
cat > "$work/ldb/sweep_dense.yaml" <<'YAML'
sweep: dense_genesis
description: The suite on specimens packed without friction, jiang_bond, bond seeds 1-5, packing 7, 827 discs.
scenario: suite.yaml
axes:
  - {key: law, values: [jiang_bond]}
seeds: ["1", "2", "3", "4", "5"]
figures: [young_modulus, poisson_ratio, ucs, sigma_ci, sigma_cd, tensile_strength, direct_tensile_strength, friction_angle,
          cohesion, ucs_to_tensile_ratio]
YAML
"$rockdem" sweep "$work/ldb/sweep_dense.yaml" --out "$work/run" --jobs 2 --quiet > /dev/null
cp "$work/run/sweep.md" "$work/run/sweep.csv" "$here/"
cat > "$work/flaws/double_flaw_60_3308.yaml" <<'YAML'
sweep: double_flaw_60_3308_dense_genesis
description: The double flaw at 60 degrees on the 3,308-disc specimen packed without friction, both laws, seeds 1-5, packing 7.
scenario: double_flaw.yaml
set: [vars.r_min=0.3mm, vars.r_max=0.498mm, vars.angle=60deg]
axes:
  - {key: law, values: [jiang_bond, parallel_bond]}
seeds: ["1", "2", "3", "4", "5"]
figures: [peak_stress, first_crack_stress, first_crack_type, coalescence_stress, coalescence_category, young_modulus, macro_cracks]
YAML
"$rockdem" sweep "$work/flaws/double_flaw_60_3308.yaml" --out "$work/flaws_run" --jobs 2 --quiet > /dev/null
cp "$work/flaws_run/sweep.md" "$here/double_flaw_60_3308.md"
cp "$work/flaws_run/sweep.csv" "$here/double_flaw_60_3308.csv"
for size in "0.6mm 0.996mm" "0.3mm 0.498mm"; do
  read -r r_min r_max <<< "$size"
  "$rockdem" run "$root/scenarios/ldb/specimen.yaml" --threads 2 --quiet --out "$work/shipped_$r_min" \
    --set "vars.r_min=$r_min" --set "vars.r_max=$r_max" > /dev/null
done
{
  echo "# The specimens' genesis (their log.txt): packed without friction, then the shipped ones (shipped_*)"
  for log in "$work"/run/specimens/*/log.txt "$work"/flaws_run/specimens/*/log.txt "$work"/shipped_*/log.txt; do
    echo
    echo "## $(basename "$(dirname "$log")")"
    echo
    { grep -E "^phase [a-z_]+: ended|packed [0-9]+ discs|^floaters: [0-9]|^specimen_report" "$log" || true; } | sed 's/^/    /'
  done
} > "$here/specimens.md"
cat "$here/sweep.md" "$here/double_flaw_60_3308.md" "$here/specimens.md"
