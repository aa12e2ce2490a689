#!/usr/bin/env bash
# Remakes trials.csv: the rigid-grain model (the disc specimen's Voronoi grains made rigid clumps, `rigid: true`)
# at several grain sizes and residual frictions, uniaxial compression and direct tension, seed 1, the shipped
# laws/jiang_bond.yaml with the changes named in each row. Two threads each (the same bytes as one).
#   scenarios/ldb/measured/rigid_grains/run_trials.sh          (ROCKDEM=build/rockdem)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
out="$root/runs/rigid_grain_trials"
mkdir -p "$out"
csv="$here/trials.csv"
echo "grain_size_mm,friction,modulus_GPa,seed,E_GPa,nu,UCS_MPa,sigma_ci_MPa,sigma_cd_MPa,DT_MPa,peak_strain,grains,clumps" > "$csv"
for row in "2.0 1.0 140" "2.5 1.0 140" "3.5 1.0 140" "5.0 1.0 140" \
           "2.0 0.5 140" "2.5 0.5 140" "3.0 0.5 140" "3.5 0.5 140" "2.5 0.5 65" "2.5 0.7 65"; do
  read -r g mu e <<< "$row"
  sets=(--set law=jiang_bond --set seed=1 --set "vars.grain_size=${g}mm" --set phases.0.modifiers.0.rigid=true
        --set contact_law.friction=$mu --set "contact_law.modulus=${e}GPa")
  u="$out/g${g}_mu${mu}_E${e}_uniaxial" t="$out/g${g}_mu${mu}_E${e}_tension"
  rm -rf "$u" "$t"
  "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --quiet --threads 2 --out "$u" "${sets[@]}"
  "$rockdem" run "$root/scenarios/ldb/tension.yaml" --quiet --threads 2 --out "$t" "${sets[@]}"
  grains=$(grep -o '[0-9]* grains of mean size' "$u/log.txt" | head -1 | cut -d' ' -f1)
  clumps=$(grep -o '[0-9]* grains made rigid clumps' "$u/log.txt" | head -1 | cut -d' ' -f1)
  /usr/bin/python3 - "$u/report.json" "$t/report.json" "$g,$mu,$e,1" "$grains,$clumps" >> "$csv" <<'PY'
import json, sys
u, t = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
print(",".join([sys.argv[3]] + ["%.4g" % x for x in (u["young_modulus"] / 1e9, u["poisson_ratio"], u["ucs"] / 1e6,
      u["sigma_ci"] / 1e6, u["sigma_cd"] / 1e6, t["tensile_strength"] / 1e6, u["peak_strain"])] + [sys.argv[4]]))
PY
done
cat "$csv"
