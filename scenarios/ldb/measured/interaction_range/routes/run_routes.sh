#!/usr/bin/env bash
# Remakes routes.csv and routes.md: the interaction range γ (1, 1.1, 1.2; to 1.4 on discs and rigid grains) on each route of the route table at its
# calibrated best point (the six sweep files beside this script), seeds 1–5, the 827-body specimens (1,654 discs as clumps); then the
# bonds each installer made and how many bridge a gap (from the uniaxial runs' logs) and the table by summarise.py.
#   scenarios/ldb/measured/interaction_range/routes/run_routes.sh [ROUTE...]   (ROCKDEM=build/rockdem, JOBS=2)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
routes=("$@")
[ ${#routes[@]} -gt 0 ] || routes=(discs_jiang_bond discs_parallel_bond clumps_jiang_bond clumps_parallel_bond
                                    rigid_grains_jiang_bond rigid_grains_parallel_bond)
for r in "${routes[@]}"; do
  "$rockdem" sweep "$here/$r.yaml" --quiet --jobs "${JOBS:-2}" --out "$root/runs/range_routes/$r"
done
/usr/bin/python3 "$here/summarise.py" "$root/runs/range_routes" > "$here/routes.md"
cat "$here/routes.md"
