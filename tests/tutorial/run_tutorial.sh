#!/usr/bin/env bash
# Runs every command of scenarios/tutorial/README.md as printed (each line of its ```sh blocks), from a folder laid
# out like the repository's top (scenarios/ and lua/ of the source, build/rockdem the built program), and checks
# that each ends with status 0 and that the files the tutorial tells the user to open exist.
# Usage: run_tutorial.sh SOURCE_DIR ROCKDEM
set -euo pipefail
source=$1 rockdem=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ln -s "$source/scenarios" "$tmp/scenarios"
ln -s "$source/lua" "$tmp/lua"
mkdir "$tmp/build"
ln -s "$rockdem" "$tmp/build/rockdem"
export ROCKDEM_SPECIMEN_CACHE="$tmp/cache"
commands=$(awk '/^```sh$/ { inside = 1; next } /^```$/ { inside = 0 } inside && !/^#/ && NF' "$source/scenarios/tutorial/README.md")
[ -n "$commands" ] || { echo "no commands found in scenarios/tutorial/README.md"; exit 1; }
n=0
while IFS= read -r line; do
  n=$((n + 1))
  echo "== $line"
  if ! (cd "$tmp" && bash -c "$line" > "$tmp/out.txt" 2>&1); then
    cat "$tmp/out.txt"
    echo "FAILED: command $n of the tutorial: $line"
    exit 1
  fi
done <<< "$commands"
for f in runs/tutorial_specimen/specimen.md runs/tutorial_biaxial_5MPa/report.md runs/tutorial_biaxial_10MPa/report.json \
         runs/tutorial_biaxial_5MPa/xdmf/discs.xdmf runs/tutorial_compare/compare.md runs/tutorial_compare/parallel_bond/biaxial/report.json \
         runs/tutorial_curves.png; do
  [ -s "$tmp/$f" ] || { echo "the tutorial promises $f, which is missing or empty"; exit 1; }
done
# What step 3 tells the user to read: the flag not_quasi_static, set exactly when the platen stresses at the peak
# differ by more than 5 % or the kinetic energy exceeds 1 % of the strain energy.
for r in runs/tutorial_biaxial_5MPa runs/tutorial_biaxial_10MPa; do
  /usr/bin/python3 - "$tmp/$r/report.json" <<'PY' || exit 1
import json, sys
r = json.load(open(sys.argv[1]))
moving = abs(r["platen_stress_ratio_at_peak"] - 1) > 0.05 or r["kinetic_to_strain_energy_at_peak"] > 0.01
flagged = "not_quasi_static" in r["flags"]
print("%s: platen ratio %.3f, kinetic/strain %.2g, flags %s" % (sys.argv[1].split("/runs/")[-1], r["platen_stress_ratio_at_peak"],
      r["kinetic_to_strain_energy_at_peak"], r["flags"]))
sys.exit(0 if moving == flagged else "not_quasi_static does not match the platen ratio and energy at the peak")
PY
done
echo "ok: $n commands of the tutorial ran as printed"
