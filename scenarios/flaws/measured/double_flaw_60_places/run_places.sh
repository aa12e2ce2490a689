#!/usr/bin/env bash
# The double flaw at 60° (scenarios/flaws/double_flaw.yaml), seeds 1–5: jiang_bond at 827, 3,308 and 13,230
# discs and parallel_bond at 3,308, then break_places.py on each set. Two runs at once, one thread each; 5 minutes
# on the project's 2-core machine with the specimens in the cache (building the 13,230-disc one takes about 4 more).
# Usage: scenarios/flaws/measured/double_flaw_60_places/run_places.sh [ROCKDEM] [WORK_FOLDER]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../../.." && pwd)
rockdem=${1:-$root/build/rockdem}
work=${2:-$(mktemp -d)}
[ -x "$rockdem" ] || { echo "$0: $rockdem is not an executable" >&2; exit 2; }
sets=("jiang_bond_827 jiang_bond 0.6mm 0.996mm" "jiang_bond_3308 jiang_bond 0.3mm 0.498mm"
      "parallel_bond_3308 parallel_bond 0.3mm 0.498mm" "jiang_bond_13230 jiang_bond 0.15mm 0.249mm")
jobs=()
for s in "${sets[@]}"; do
  read -r name law r_min r_max <<<"$s"
  for seed in 1 2 3 4 5; do
    jobs+=("$rockdem run $root/scenarios/flaws/double_flaw.yaml --set law=$law --set vars.r_min=$r_min --set vars.r_max=$r_max --set vars.angle=60deg --set seed=$seed --out $work/$name/seed$seed --threads 1 --quiet")
  done
done
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} sh -c "{}"
for s in "${sets[@]}"; do
  read -r name _ <<<"$s"
  /usr/bin/python3 "$here/../break_places.py" "$here/$name" "$work/$name"/seed{1,2,3,4,5} > "$here/$name/summary.md"
  echo "$name: $(grep -l '"coalescence_stress": [0-9]' "$work/$name"/seed*/report.json 2>/dev/null | wc -l) of 5 coalesced"
done
