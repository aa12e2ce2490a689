#!/usr/bin/env bash
# The seed-7 runs that "A faster recipe" (README.md) reads its locked-in stresses from: the 13,230-disc version of
# scenarios/ldb/specimen.yaml with FIRE and radii grown over 30,000 steps, the installation at a disc friction of 0.5
# with the walls at 0.5, at the shipped 0.1 and frictionless; the first run on for 150,000 install steps; and the
# packer consolidating at the installation stress (0.1 MPa) instead of 1 MPa. Two threads; about 9 minutes here.
#   scenarios/ldb/measured/settling/run_seed7_variants.sh
# Writes seed7_variants.csv beside this script: one row per run and phase (its steps; reached: ended at its
# equilibrium stop, not at a step count), with the run's wall seconds and its end state; work folders under
# ${TMPDIR:-/tmp}/rockdem_seed7.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$here/../../../..
rockdem=${ROCKDEM:-$root/build/rockdem}
work=${TMPDIR:-/tmp}/rockdem_seed7
rm -rf "$work"
mkdir -p "$work"
out=$here/seed7_variants.csv
echo "variant,phase,steps,reached,wall_seconds,sxx_contacts,syy_contacts,touching_coordination,unbalanced_ratio" > "$out"
fast=(--set specimen.minimiser=fire --set specimen.growth_steps=30000 --set contact_law.friction=0.5
      --set "packing_contact_law={friction: 0.1}")
run() {  # variant, then rockdem settings
  local variant=$1 dir=$work/$1 t0
  shift
  t0=$(date +%s.%N)
  "$rockdem" run "$root/scenarios/ldb/specimen.yaml" --threads 2 --quiet --out "$dir" \
    --set vars.r_min=0.15mm --set vars.r_max=0.249mm "$@" > /dev/null
  /usr/bin/python3 - "$variant" "$dir" "$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')" >> "$out" <<'PY'
import csv, re, sys
variant, d, seconds = sys.argv[1:]
last = list(csv.DictReader(open(d + "/series.csv")))[-1]
end = [last["sxx_contacts[Pa]"], last["syy_contacts[Pa]"], last["coordination[-]"], last["unbalanced_ratio[-]"]]
for line in open(d + "/log.txt"):
    m = re.match(r"phase (\w+): ended after (\d+) steps \((\w+)", line)
    if m:
        print(",".join([variant, m[1], m[2], "yes" if m[3] == "equilibrium" else "no", seconds] + end))
PY
}
run walls_0.5 "${fast[@]}"
run walls_0.5_run_on "${fast[@]}" --set 'phases.0.stop={steps: 150000}'
run walls_0.1 "${fast[@]}" --set "wall_contact_law={friction: 0.1}"
run walls_0 "${fast[@]}" --set "wall_contact_law={friction: 0}"
run packed_at_0.1MPa --set specimen.minimiser=fire --set specimen.stress=0.1MPa
cat "$out"
