#!/usr/bin/env bash
# make demo: lxengine on data it makes itself. Generates the sample data set
# with lxengine's own writers, inspects it with the lx tool, and renders the
# sample hall with both renderers into OUT.
set -euo pipefail
lx=$1
out=${2:-out}
data="$out/data"
mkdir -p "$out"

step() { printf '\n\033[1m== %s\033[0m\n' "$*"; }

step "lx sample $data   (ESM, ESP, BSA with NIF models and DXT textures, all written by lxengine)"
"$lx" sample "$data" --force

step "lx info $data/lxsample.esm"
"$lx" info "$data/lxsample.esm"
step "lx esm stats $data/lxsample_patch.esp"
"$lx" esm stats "$data/lxsample_patch.esp"
step "lx bsa list $data/lxsample.bsa   (first entries)"
"$lx" bsa list "$data/lxsample.bsa" | head -n 12
step "lx nif tree (a wall torch, from inside the archive)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$lx" bsa extract "$data/lxsample.bsa" "$tmp" --match 'meshes\lx\wall_torch*' >/dev/null
torch=$(find "$tmp" -iname '*.nif' | head -n 1)
[[ -n "$torch" ]] || { echo "demo: the sample archive holds no wall torch" >&2; exit 1; }
"$lx" nif tree "$torch"

cfg=(--openmw-cfg "$data/openmw.cfg")
step "lx cells"
"$lx" cells "${cfg[@]}"
step "lx scene --cell 'Lx Sample Hall'"
"$lx" scene "${cfg[@]}" --cell "Lx Sample Hall"

if "$lx" render --help >/dev/null 2>&1; then
  step "lx render: the sample hall, headless"
  r=(render "${cfg[@]}" --cell "Lx Sample Hall" --width 960 --height 540 --quiet)
  "$lx" "${r[@]}" --out "$out/hall.png"
  "$lx" "${r[@]}" --glow --out "$out/hall_glow.png"
  "$lx" "${r[@]}" --debug-lights --debug-radius 24 --out "$out/hall_debug_lights.png"
  "$lx" "${r[@]}" --light-mode per-object --max-lights 8 --out "$out/hall_8_lights.png"
  "$lx" "${r[@]}" --renderer trace --shadows soft --spp 4 --light-samples 16 --out "$out/hall_traced.png"
  "$lx" "${r[@]}" --renderer compare --spp 2 --light-samples 8 --compare-tolerance 32 --out "$out/compare.png"
  "$lx" render "${cfg[@]}" --cell 0,0 --radius 1 --width 960 --height 540 --quiet --out "$out/exterior.png"
  step "renders"
  ls -1 "$out"/*.png
fi
