#!/usr/bin/env bash
# Remakes interior.csv: E and ν of the shipped disc set (laws/jiang_bond.yaml, uniaxial.yaml, 827 discs), seeds 1–5,
# from the boundary (the platens and the specimen's width) and from the interior (the interior discs' strain and
# Love–Weber stress, contact_laws/README.md §9.1). One thread each.
#   scenarios/ldb/measured/interior_moduli/run.sh          (ROCKDEM=build/rockdem)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
out="$root/runs/interior_moduli"
mkdir -p "$out"
csv="$here/interior.csv"
echo "seed,E_GPa,nu,E_interior_GPa,nu_interior,interior_discs,UCS_MPa" > "$csv"
for seed in 1 2 3 4 5; do
  rm -rf "$out/$seed"
  "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --quiet --threads 1 --out "$out/$seed" --set seed=$seed
  /usr/bin/python3 - "$out/$seed/report.json" "$seed" >> "$csv" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(",".join([sys.argv[2], "%.4g" % (r["young_modulus"] / 1e9), "%.4g" % r["poisson_ratio"], "%.4g" % (r["young_modulus_interior"] / 1e9),
                "%.4g" % r["poisson_ratio_interior"], str(r["interior_discs"]), "%.4g" % (r["ucs"] / 1e6)]))
PY
done
cat "$csv"
