#!/usr/bin/env bash
# Remakes the rows of variants.csv, uniaxial and direct tension, seeds 1–5:
#   rigid_grains          the disc specimen with voronoi_grains at 5 mm made rigid (`rigid: true`), both laws
#   clumps_modulus_79GPa  the clump specimen, jiang_bond with the bond modulus lowered to 79 GPa
#   grain_based           the disc specimen with laws/jiang_bond_grains.yaml (stronger bonds inside 5 mm grains)
#   clumps_sigma_c_4GPa   laws/jiang_bond_clumps.yaml with the strip's σ_c at 4 GPa and τ at 460 MPa (inside the
#                         strip's Coulomb cohesion √(σ_c·σ_t)/2 = 464 MPa): more shear capacity, seeds 1–3
#   clumps_all_bonded     laws/jiang_bond_clumps.yaml with every touching pair bonded (unbonded_fraction 0), seeds 1–3
#   scenarios/ldb/measured/clumps/run_variants.sh [VARIANT ...]      (default: all; ROCKDEM=build/rockdem)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../../../.."
rockdem="${ROCKDEM:-$root/build/rockdem}"
out="$root/runs/clumps_variants"
mkdir -p "$out"
csv="$here/variants.csv"
[ -f "$csv" ] || echo "variant,law,seed,E_GPa,nu,UCS_MPa,sigma_ci_MPa,sigma_cd_MPa,DT_MPa" > "$csv"
variants=("$@")
[ ${#variants[@]} -gt 0 ] || variants=(rigid_grains clumps_modulus_79GPa grain_based clumps_sigma_c_4GPa clumps_all_bonded)
rows=$(mktemp)
run_pair() {  # variant law seed [--set ...]
  local variant=$1 law=$2 seed=$3; shift 3
  local u="$out/${variant}_${law}_${seed}_uniaxial" t="$out/${variant}_${law}_${seed}_tension"
  rm -rf "$u" "$t"
  "$rockdem" run "$root/scenarios/ldb/uniaxial.yaml" --quiet --out "$u" --set law=$law --set seed=$seed "$@"
  "$rockdem" run "$root/scenarios/ldb/tension.yaml" --quiet --out "$t" --set law=$law --set seed=$seed "$@"
  "$here/figures.py" "$u/report.json" "$t/report.json" "$variant" "$law" "$seed" >> "$rows"
}
for variant in "${variants[@]}"; do
  for seed in 1 2 3 4 5; do
    case $variant in
      rigid_grains)
        run_pair $variant jiang_bond $seed --set phases.0.modifiers.0.rigid=true
        run_pair $variant parallel_bond $seed --set phases.0.modifiers.0.rigid=true ;;
      clumps_modulus_79GPa)
        run_pair $variant jiang_bond $seed --set specimen.scenario=specimen_clumps.yaml --set contact_law.modulus=79GPa ;;
      grain_based)
        run_pair $variant jiang_bond_grains $seed ;;
      clumps_sigma_c_4GPa)
        [ $seed -le 3 ] || continue
        run_pair $variant jiang_bond_clumps $seed --set specimen.scenario=specimen_clumps.yaml \
          --set contact_law.compressive_strength=4GPa --set contact_law.shear_strength=460MPa ;;
      clumps_all_bonded)
        [ $seed -le 3 ] || continue
        run_pair $variant jiang_bond_clumps $seed --set specimen.scenario=specimen_clumps.yaml --set contact_law.unbonded_fraction=0 ;;
      *) echo "unknown variant $variant" >&2; exit 2 ;;
    esac
  done
done
# The new rows replace those of the same variants.
/usr/bin/python3 - "$csv" "$rows" "${variants[@]}" <<'PY'
import sys
csv, rows, variants = sys.argv[1], sys.argv[2], set(sys.argv[3:])
old = open(csv).read().splitlines()
kept = [old[0]] + [l for l in old[1:] if l.split(",")[0] not in variants]
open(csv, "w").write("\n".join(kept + open(rows).read().splitlines()) + "\n")
PY
rm -f "$rows"
