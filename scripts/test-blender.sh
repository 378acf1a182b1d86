#!/usr/bin/env bash
# make test-blender: Blender as a real glTF client. Exports the sample hall
# with `lx export` and has Blender (Debian's package, headless) import it and
# check it: tests/blender/check_import.py says what is checked.
#   LX=path/to/lx                     the lx binary (default: the release build)
#   LX_BLENDER_THREADS=N              Cycles threads (default 2)
#   LX_BLENDER_SAMPLES=N              Cycles samples (default 16)
#   LX_BLENDER_KEEP=DIR               write into DIR and keep it (default: a temporary folder)
set -euo pipefail
cd "$(dirname "$0")/.."

LX=${LX:-build/release/apps/lx/lx}
CELL="Lx Sample Hall"

now() { date +%s.%N; }
took() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }

# blender: the program. python3-numpy: Blender 3.4's glTF importer imports
# numpy, and Debian's blender package does not depend on it (not even as a
# recommends), so --no-install-recommends alone leaves the importer broken.
t=$(now)
bash scripts/install-deps.sh blender python3-numpy
echo "test-blender: install check: $(took "$t") s"

if [ ! -x "$LX" ]; then
  echo "test-blender: $LX not found or not executable (run make build, or set LX)" >&2
  exit 1
fi

if [ -n "${LX_BLENDER_KEEP:-}" ]; then
  dir=$LX_BLENDER_KEEP
  mkdir -p "$dir"
else
  dir=$(mktemp -d "${TMPDIR:-/tmp}/lx-test-blender.XXXXXX")
  trap 'rm -rf "$dir"' EXIT
fi

t=$(now)
"$LX" export --cell "$CELL" --out "$dir/hall.glb" --json >"$dir/export.json"
"$LX" cells --json >"$dir/cells.json"
echo "test-blender: lx export + lx cells: $(took "$t") s ($(stat -c %s "$dir/hall.glb") bytes)"

t=$(now)
status=0
LX_BLENDER_RENDER="$dir/render.png" LX_BLENDER_T0=$t \
  nice -n 10 blender -b --factory-startup --python-exit-code 1 \
    --python tests/blender/check_import.py -- "$dir/hall.glb" "$dir/export.json" "$dir/cells.json" \
    >"$dir/blender.log" 2>&1 || status=$?
# Blender prints a progress line per render step; keep the log readable.
grep -v -E '^Fra:[0-9]+ ' "$dir/blender.log" || true
echo "test-blender: blender (start, import, checks, renders): $(took "$t") s"
fail() {
  echo "test-blender: FAILED: $1 (log: $dir/blender.log)" >&2
  if [ -z "${LX_BLENDER_KEEP:-}" ]; then
    trap - EXIT
    echo "test-blender: kept $dir" >&2
  fi
  exit 1
}
[ "$status" -eq 0 ] || fail "blender exited with $status"
grep -q '^check_import: ok:' "$dir/blender.log" || fail "check_import.py did not report ok"
echo "test-blender: ok"
