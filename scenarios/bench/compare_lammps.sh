#!/usr/bin/env bash
# Times rockdem and LAMMPS on scene A of granular_10k back to back, `rounds` times each, and prints the
# ratio of the medians. A machine this noisy supports only ratios measured in one run.
# Needs LAMMPS: apt-get install lammps.  Usage: scenarios/bench/compare_lammps.sh [build_dir] [rounds]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
rounds=${2:-3}
command -v lmp >/dev/null || { echo "LAMMPS (lmp) not found: apt-get install lammps" >&2; exit 2; }
rd=() lm=()
for ((k = 0; k < rounds; k++)); do
  r=$("$build/rockdem" bench "$here/granular_10k.yaml" --json --threads 1)
  rd+=($(sed -E 's/.*"us_per_particle_step": ?([0-9.e+-]+).*/\1/' <<<"$r"))
  loop=$(cd "$here/granular_10k" && OMP_NUM_THREADS=1 lmp -in lammps_sceneA.in -log none | sed -nE 's/^Loop time of ([0-9.e+-]+).*/\1/p')
  lm+=($(awk -v t="$loop" 'BEGIN { printf "%.6f", t * 1e6 / (10000 * 10000) }'))
  echo "round $((k + 1)): rockdem ${rd[-1]} us/particle-step, LAMMPS ${lm[-1]}"
done
median() { printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
mr=$(median "${rd[@]}") ml=$(median "${lm[@]}")
awk -v r="$mr" -v l="$ml" -v n="$rounds" 'BEGIN { printf "median of %d: rockdem %.4f, LAMMPS %.4f us/particle-step; rockdem/LAMMPS = %.3f\n", n, r, l, r / l }'
