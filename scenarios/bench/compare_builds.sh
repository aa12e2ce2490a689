#!/usr/bin/env bash
# What a change of the step loop must report: two builds of rockdem on the granular (scene A) and bonded
# (scene B, jiang_bond) benches, alternated back to back in each round. This host's two cores differ in speed
# and change it over minutes, so each round runs every build pinned to core 0, then to core 1, then on both
# (2 threads), and the figures are per-round ratios, never figures of different rounds compared.
# For the two-thread run the round's ideal is 1/(1/t0 + 1/t1) from the same build's one-thread runs on the two
# cores: two threads can do no better than both cores, each at its own speed, with no serial part.
# Usage: scenarios/bench/compare_builds.sh OLD_ROCKDEM NEW_ROCKDEM [rounds]
# Example (the previous commit built beside this one):
#   git worktree add /tmp/prev HEAD~1 && cmake -S /tmp/prev -B /tmp/prev/build && cmake --build /tmp/prev/build --target rockdem
#   scenarios/bench/compare_builds.sh /tmp/prev/build/rockdem build/rockdem 3
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 2 ] || { echo "usage: $0 OLD_ROCKDEM NEW_ROCKDEM [rounds]" >&2; exit 2; }
old=$1 new=$2 rounds=${3:-3}
for b in "$old" "$new"; do [ -x "$b" ] || { echo "$0: $b is not an executable" >&2; exit 2; }; done
command -v taskset >/dev/null || { echo "$0: taskset (util-linux) not found" >&2; exit 2; }

us() {  # us BINARY SCENE CPUS THREADS: µs per particle-step of one bench run
  local v
  v=$(taskset -c "$3" "$1" bench "$here/$2.yaml" --json --threads "$4" | sed -E 's/.*"us_per_particle_step": ?([0-9.e+-]+).*/\1/')
  [[ $v =~ ^[0-9.]+(e[+-]?[0-9]+)?$ ]] || { echo "$0: no us_per_particle_step from $1 bench $2" >&2; exit 1; }
  echo "$v"
}
rows=()
for ((k = 1; k <= rounds; k++)); do
  for scene in granular_10k bonded_10k; do
    declare -A t=()
    for b in old new; do
      bin=$old; [ $b = new ] && bin=$new
      t[$b,0]=$(us "$bin" $scene 0 1)
      t[$b,1]=$(us "$bin" $scene 1 1)
      t[$b,2]=$(us "$bin" $scene 0,1 2)
    done
    for b in old new; do
      row=$(awk -v r=$k -v s=$scene -v b=$b -v t0="${t[$b,0]}" -v t1="${t[$b,1]}" -v t2="${t[$b,2]}" -v o0="${t[old,0]}" -v o1="${t[old,1]}" -v o2="${t[old,2]}" \
        'BEGIN { ideal = 1 / (1 / t0 + 1 / t1);
                 printf "%d %s %s %.4f %.4f %.4f %.4f %.3f %.3f %.3f %.3f\n", r, s, b, t0, t1, t2, ideal, ideal / t2, t0 / o0, t1 / o1, t2 / o2 }')
      rows+=("$row")
      echo "$row" | awk '{ printf "round %d %-13s %-3s core0 %s core1 %s two threads %s (ideal %s, %.3f of it); over old: %s %s %s\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11 }'
    done
    unset t
  done
done
median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
echo
echo "medians over $rounds rounds (µs per particle-step; ratios per round, then the median)"
printf '%-13s %-5s %-8s %-8s %-8s %-13s %-15s %-15s %-15s\n' scene build core0 core1 2threads "2t/ideal" "core0 new/old" "core1 new/old" "2t new/old"
for scene in granular_10k bonded_10k; do
  for b in old new; do
    col() { printf '%s\n' "${rows[@]}" | awk -v s=$scene -v b=$b -v c=$1 '$2 == s && $3 == b { print $c }' | median; }
    printf '%-13s %-5s %-8s %-8s %-8s %-13s %-15s %-15s %-15s\n' $scene $b "$(col 4)" "$(col 5)" "$(col 6)" "$(col 8)" "$(col 9)" "$(col 10)" "$(col 11)"
  done
done
