#!/usr/bin/env bash
# `cpack -G DEB` on the build folder: a .deb that installs bin/rockdem and its data under /usr, with Depends
# read from the binary's shared libraries.
# Usage: deb_package.sh BUILD_DIR
set -euo pipefail
build=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/rockdem_deb.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp" >"$tmp/cpack.log" 2>&1 || { cat "$tmp/cpack.log"; exit 1; }
deb=$(find "$tmp" -maxdepth 1 -name 'rockdem_*.deb')
[ -n "$deb" ] || { echo "no .deb in $tmp"; cat "$tmp/cpack.log"; exit 1; }
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/rockdem ./usr/share/rockdem/scenarios/ldb/uniaxial.yaml ./usr/share/rockdem/lua/rockdem.lua; do
  grep -qF " $f" <<<"$contents" || { echo "$deb lacks $f"; exit 1; }
done
depends=$(dpkg-deb -f "$deb" Depends)
grep -q 'libyaml-cpp' <<<"$depends" || { echo "Depends lacks libyaml-cpp: $depends"; exit 1; }
echo "$(basename "$deb"): Depends: $depends"
