#!/usr/bin/env bash
# Renders the golden images that apps/lx/render_cli_test.cpp compares with:
# each line of apps/lx/testdata/goldens/cases.txt through `lx render` on a
# freshly written sample data set. Run it (after `make build`) when a change
# to the renderer or the sample is meant to change the pictures, look at the
# new PNGs, and commit them with that change.
#
#   scripts/make-goldens.sh [path/to/lx]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lx=${1:-$root/build/release/apps/lx/lx}
dir=$root/apps/lx/testdata/goldens
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$lx" sample "$tmp/data" --quiet >/dev/null
while read -r name args; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  # shellcheck disable=SC2086  # the arguments are words on purpose
  "$lx" render --openmw-cfg "$tmp/data/openmw.cfg" --cell "Lx Sample Hall" $args --quiet --out "$dir/$name.png"
done <"$dir/cases.txt"
