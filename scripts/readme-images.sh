#!/usr/bin/env bash
# make readme-images: the README's pictures, made from the sample data with
# the demo's own commands at 480x270 into docs/images/; lx view's window
# (view.png, view_pick.png, view_split.png) under an Xvfb of its own,
# scripted, when Xvfb is installed. The
# map viewer's screenshot (docs/images/map.png) comes from make test-web with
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
# The viewer, under an Xvfb of its own, with its panels, driven by a script.
if [ -x /usr/bin/Xvfb ]; then
  display=:$((90 + RANDOM % 100))
  Xvfb "$display" -screen 0 1600x1000x24 -nolisten tcp > /dev/null 2>&1 &
  xvfb=$!
  for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X${display#:}" ] && break; sleep 0.1; done
  printf '%s\n' "set light-mode per-object" "set max-lights 8" "set debug-lights on" "wait 3" \
    "screenshot $PWD/$out/view.png" quit > "$tmp/view.txt"
  DISPLAY=$display "$lx" view --quiet --openmw-cfg "$tmp/data/openmw.cfg" --cell "Lx Sample Hall" \
    --width 960 --height 540 --script "$tmp/view.txt" || { kill $xvfb; exit 1; }
  # A pick on the floor, 4 lights a draw (outlined, the Object panel with the lights it got and lost), and the
  # ray tracer in the window beside the rasterizer: raster | trace | difference.
  printf '%s\n' "set light-mode per-object" "set max-lights 4" "click 420 510" "wait 3" \
    "screenshot $PWD/$out/view_pick.png" "set panels off" "set view split" "trace 8" \
    "screenshot $PWD/$out/view_split.png" quit > "$tmp/pick.txt"
  DISPLAY=$display "$lx" view --quiet --openmw-cfg "$tmp/data/openmw.cfg" --cell "Lx Sample Hall" \
    --width 960 --height 540 --light-samples 8 --compare-tolerance 32 --script "$tmp/pick.txt" || { kill $xvfb; exit 1; }
  kill $xvfb
fi
if command -v chromium > /dev/null; then
  LX_UPDATE_DOCS=1 bash scripts/test-web.sh > "$tmp/web.log" || { cat "$tmp/web.log"; exit 1; }
fi
ls -l "$out"/*.png
