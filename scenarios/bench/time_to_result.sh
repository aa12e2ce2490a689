#!/usr/bin/env bash
# Time to a result: the main job (scenarios/ldb/uniaxial.yaml) at about 830, 3,300 and 13,000 discs, its specimen's
# genesis (specimen.yaml, damped dynamics as shipped, then with FIRE, `--set specimen.minimiser=fire`) and its
# test (the uniaxial run on the built specimen) apart, each with how its phases ended; and the unit the settling
# target is written in, one run of the granular bench scene at the same thread count, measured in the same run.
# Wall seconds on this machine; the host's cores change speed over minutes, so the units are the figures to
# compare between runs.
#   scenarios/bench/time_to_result.sh [THREADS]          (default 2; ROCKDEM=build/rockdem)
set -euo pipefail
shopt -s inherit_errexit
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
threads=${1:-2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unit() {  # wall seconds of one granular bench run
  "$rockdem" bench "$root/scenarios/bench/granular_10k.yaml" --json --threads "$threads" | sed -E 's/.*"wall_seconds": ?([0-9.e+-]+).*/\1/'
}
seconds() {  # wall seconds of a command; a failed one stops the script, naming it
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > "$tmp/last.log" 2>&1 || { echo "$0: failed: $*" >&2; tail -3 "$tmp/last.log" >&2; exit 1; }
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}
ended() {  # how each phase of a run folder ended, from its log
  grep -oE 'phase [a-z_]+: ended after [0-9]+ steps \([a-z_ ]+\)' "$1/log.txt" | sed -E 's/phase ([a-z_]+): ended after ([0-9]+) steps \((.*)\)/\1 \2 (\3)/' | paste -sd ';' | sed 's/;/; /g'
}
u0=$(unit)
printf '| discs (r_min) | genesis, damped [s] | units | genesis, FIRE [s] | units | test [s] | units | phases (damped genesis) | phases (FIRE genesis) |\n|---|---|---|---|---|---|---|---|---|\n'
for r in 0.6 0.3 0.15; do
  rmax=$(echo "$r * 1.66" | bc -l | sed 's/0*$//')
  v=(--set "vars.r_min=${r}mm" --set "vars.r_max=${rmax}mm")
  gd=$(seconds "$rockdem" run "$root/scenarios/ldb/specimen.yaml" --threads "$threads" --quiet --out "$tmp/damped_$r" "${v[@]}")
  gf=$(seconds "$rockdem" run "$root/scenarios/ldb/specimen.yaml" --threads "$threads" --quiet --out "$tmp/fire_$r" "${v[@]}" --set specimen.minimiser=fire)
  seconds "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --threads "$threads" --quiet --out "$tmp/warm_$r" --specimen-cache "$tmp/cache" "${v[@]}" > /dev/null
  te=$(seconds "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --threads "$threads" --quiet --out "$tmp/test_$r" --specimen-cache "$tmp/cache" "${v[@]}")
  n=$(grep -oE '"particles": ?[0-9]+' "$tmp/damped_$r/specimen.json" | head -1 | grep -oE '[0-9]+$' || echo "?")
  printf '| %s (%s mm) | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %s | %s |\n' "$n" "$r" "$gd" "$(echo "$gd / $u0" | bc -l)" \
    "$gf" "$(echo "$gf / $u0" | bc -l)" "$te" "$(echo "$te / $u0" | bc -l)" "$(ended "$tmp/damped_$r")" "$(ended "$tmp/fire_$r")"
done
u1=$(unit)
echo
echo "unit: one granular_10k bench run at $threads threads, $u0 s before and $u1 s after (units above use the first)"
