#!/usr/bin/env bash
# make readme-images: the README's pictures, made from the sample data with
# the demo's own commands at 480x270 into docs/images/. The map viewer's
# screenshot (docs/images/map.png) comes from make test-web with
# LX_UPDATE_DOCS=1, since it needs Chromium; it is made here too when
# Chromium is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
lx=${1:-build/release/apps/lx/lx}
out=docs/images
mkdir -p "$out"
tmp=$(mktemp -d /tmp/lx-readme-images.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
"$lx" --quiet sample "$tmp/data" > /dev/null
r=(render --quiet --openmw-cfg "$tmp/data/openmw.cfg" --width 480 --height 270)
hall=("${r[@]}" --cell "Lx Sample Hall")
"$lx" "${hall[@]}" --out "$out/hall.png"
"$lx" "${hall[@]}" --debug-lights --debug-radius 24 --out "$out/hall_debug_lights.png"
"$lx" "${hall[@]}" --renderer trace --shadows soft --spp 8 --light-samples 16 --out "$out/hall_traced.png"
"$lx" "${hall[@]}" --renderer compare --spp 2 --light-samples 8 --compare-tolerance 32 --out "$out/compare.png"
"$lx" "${r[@]}" --cell 0,0 --radius 1 --out "$out/exterior.png"
if command -v chromium > /dev/null; then
  LX_UPDATE_DOCS=1 bash scripts/test-web.sh > "$tmp/web.log" || { cat "$tmp/web.log"; exit 1; }
fi
ls -l "$out"/*.png
