#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, the prefix moved elsewhere (it must be relocatable), then the main
# job run by the installed program from another folder: it must find its scenarios, law files and Lua library
# under the prefix, with no way back to the source tree (no build-tree file beside it, no ROCKDEM_DATA); and the
# installed documentation, whose relative links must all resolve there.
# Usage: installed_run.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/rockdem_install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
mv "$tmp/prefix" "$tmp/moved"
prefix=$tmp/moved
for f in bin/rockdem share/rockdem/scenarios/ldb/uniaxial.yaml share/rockdem/scenarios/ldb/laws/jiang_bond.yaml \
         share/rockdem/scenarios/ldb/lac_du_bonnet.yaml share/rockdem/scenarios/bench/granular_10k.yaml \
         share/rockdem/lua/rockdem.lua share/doc/rockdem/README.md share/doc/rockdem/framework/RUN_FOLDER.md \
         share/doc/rockdem/scenarios/ldb/README.md; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
# The documentation is installed at its source paths relative to the README: every relative link resolves there.
/usr/bin/python3 "$source/tests/structure/markdown_links.py" "$prefix/share/doc/rockdem"
if [ -n "$(find "$prefix" -name 'test_*' -o -name rockdem-data-dir)" ]; then echo "tests or the build-tree file were installed"; exit 1; fi
if grep -qF "$source" "$prefix/bin/rockdem"; then echo "the installed binary holds the source path $source"; exit 1; fi
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
run=(env -u ROCKDEM_DATA -u ROCKDEM_PATH ROCKDEM_SPECIMEN_CACHE="$tmp/cache" "$prefix/bin/rockdem")
# The main job on coarser discs (about 120), to keep the test to seconds: the same scenario, specimen and law files.
"${run[@]}" run "$prefix/share/rockdem/scenarios/ldb/uniaxial.yaml" --set vars.r_min=1.2mm --set vars.r_max=2mm \
  --quiet --out "$tmp/out"
[ -s "$tmp/out/report.json" ] || { echo "no report.json"; exit 1; }
grep -q '"law": "jiang_bond"' "$tmp/out/report.json" || { echo "report.json names another law"; exit 1; }
# The Lua library, by `require`, and the default benchmark, both from the data folder.
"${run[@]}" check "$prefix/share/rockdem/scenarios/lua/biaxial_granular.lua" >/dev/null
"${run[@]}" check "$prefix/share/rockdem/scenarios/bench/granular_10k.yaml" >/dev/null
echo "installed rockdem ran the main job from $tmp/elsewhere"
