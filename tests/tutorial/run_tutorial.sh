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
echo "ok: $n commands of the tutorial ran as printed"
