#!/usr/bin/env bash
# FIRE against damped dynamics for the packer's consolidation (`specimen.minimiser`), over packing seeds:
# the specimen report's figures and the main job's (uniaxial.yaml on that specimen) for each.
# Friction makes the static state path-dependent, so the check is equivalence within the seeds' spread.
# Usage: scenarios/ldb/measured/fire/run_equivalence.sh [r_min r_max [seeds [variants]]]
#   (defaults: 0.6mm 0.996mm "1 2 3 4 5" "damped fire"; THREADS=N runs each at N threads, default 1)
# The variants: damped (the shipped recipe), fire (FIRE for the packer's consolidation), fast (FIRE, the radii
# grown over 30,000 steps instead of 2,000, and the installation and floaters phases at a disc friction of 0.5
# instead of 0.1, the packing and every wall contact at the shipped 0.1).
# Writes equivalence_<r_min>.csv beside this script (with variants other than the default,
# equivalence_<r_min>_<variants>.csv); work folders under ${TMPDIR:-/tmp}/rockdem_fire.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$here/../../../..
rockdem=${ROCKDEM:-$root/build/rockdem}
r_min=${1:-0.6mm} r_max=${2:-0.996mm} seeds=${3:-"1 2 3 4 5"} variants=${4:-"damped fire"}
work=${TMPDIR:-/tmp}/rockdem_fire
mkdir -p "$work"
out=$here/equivalence_$r_min.csv
[ "$variants" = "damped fire" ] || out=$here/equivalence_${r_min}_${variants// /_}.csv
recipe() {  # the variant's settings, into the array `settings`
  case $1 in
    damped|fire) settings=(--set specimen.minimiser="$1") ;;
    fast) settings=(--set specimen.minimiser=fire --set specimen.growth_steps=30000 --set contact_law.friction=0.5
                    --set "packing_contact_law={friction: 0.1}" --set "wall_contact_law={friction: 0.1}") ;;
    *) echo "$0: unknown variant $1" >&2; exit 2 ;;
  esac
}
echo "r_min,seed,minimiser,discs,pack_steps,pack_reached,install_steps,install_reached,genesis_seconds,porosity,coordination,floaters,locked_sxx,locked_syy,ucs,young_modulus,poisson_ratio,floaters_steps,floaters_reached" > "$out"
for seed in $seeds; do
  for m in $variants; do
    d=$work/${r_min}_${seed}_$m
    rm -rf "$d" "$d.uniaxial"
    start=$(date +%s.%N)
    recipe "$m"
    "$rockdem" run "$root/scenarios/ldb/specimen.yaml" --out "$d" --quiet --threads "${THREADS:-1}" --set seed=$seed \
      --set vars.r_min=$r_min --set vars.r_max=$r_max "${settings[@]}"
    seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
    steps() {  # "steps,reached" of a phase, or "NA,NA" when the log has no line for it (the columns stay aligned)
      local r
      r=$(sed -nE "s/^phase $1: ended after ([0-9]+) steps \\(([^)]*)\\).*/\\1,\\2/p" "$d/log.txt" | sed 's/,equilibrium$/,yes/; s/,max_steps.*$/,no/')
      echo "${r:-NA,NA}"
    }
    "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --out "$d.uniaxial" --quiet --threads "${THREADS:-1}" \
      --set "specimen={packer: load, file: $d/specimen.h5}"
    /usr/bin/python3 - "$d" "$r_min" "$seed" "$m" "$(steps pack)" "$(steps install)" "$seconds" "$(steps floaters)" >> "$out" <<'PY'
import json, sys
d, r_min, seed, m, pack, install, seconds, floaters = sys.argv[1:]
s = json.load(open(d + "/specimen.json"))
r = json.load(open(d + ".uniaxial/report.json"))
f = r.get("figures", r)
print(",".join(str(x) for x in [r_min, seed, m, s["particles"], pack, install, seconds, s["porosity"], s["coordination"],
                                s["floaters"], s["locked_in_stress"]["sxx"], s["locked_in_stress"]["syy"],
                                f.get("ucs"), f.get("young_modulus"), f.get("poisson_ratio"), floaters]))
PY
    tail -1 "$out"
  done
done
