#!/usr/bin/env bash
# make test-blender: Blender as a real glTF client. Exports the sample hall
# with `lx export` and has Blender (Debian's package, headless) import it and
# check it: tests/blender/check_import.py says what is checked. Then the ray
# tracer's image of the hall against Cycles' (bench/cycles, in small): they
# must agree.
#   LX=path/to/lx                     the lx binary (default: the release build)
#   LX_BLENDER_THREADS=N              Cycles threads (default 2)
#   LX_BLENDER_SAMPLES=N              Cycles samples (default 16)
#   LX_BLENDER_KEEP=DIR               write into DIR and keep it (default: a temporary folder)
#   LX_BLENDER_AGREE_SAMPLES=N        Cycles samples of the agreement stage (default 1024)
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

# The ray tracer against Cycles (bench/cycles, make bench-cycles, in small):
# the sample hall at 160x90 rendered by lxengine's tracer and by Cycles set
# up to compute the same thing (bench/cycles/cycles_render.py); the two must
# agree within bench/cycles/analyse.py's tolerance (mean absolute difference
# of 4x4-pixel blocks <= 10% of the mean lit value), so that the comparison
# cannot drift. Fixed seeds: both images are deterministic.
#   LX_BLENDER_AGREE_SAMPLES=N        Cycles samples (default 1024)
t=$(now)
read -r cam look fov < <(/usr/bin/python3 bench/cycles/analyse.py camera "$dir/hall.glb")
nice -n 10 "$LX" render --cell "$CELL" --camera "$cam" --look-at "$look" --fov "$fov" \
  --renderer trace --attenuation inverse-square --no-clamp --no-ambient --no-fog \
  --shadows soft --area-mode soft-shadow --light-mode all --bounces 0 \
  --spp 256 --light-samples 2 --seed 1 --threads "${LX_BLENDER_THREADS:-2}" \
  --width 160 --height 90 --exr "$dir/agree_lx.exr" --out "$dir/agree_lx.png" --json \
  >"$dir/agree_lx.json" 2>"$dir/agree_lx.log" || fail "lx render (the tracer's image) failed: $(tail -3 "$dir/agree_lx.log")"
echo "test-blender: agreement: lx render: $(took "$t") s"
t=$(now)
status=0
nice -n 10 blender -b --factory-startup --python-exit-code 1 \
  --python bench/cycles/cycles_render.py -- --glb "$dir/hall.glb" --out "$dir" \
  --width 160 --height 90 --threads "${LX_BLENDER_THREADS:-2}" \
  --render "agree:${LX_BLENDER_AGREE_SAMPLES:-1024}:1" >"$dir/agree_blender.log" 2>&1 || status=$?
grep '^cycles_render:' "$dir/agree_blender.log" || true
echo "test-blender: agreement: blender (start, import, set-up, render): $(took "$t") s"
[ "$status" -eq 0 ] || fail "blender (bench/cycles/cycles_render.py) exited with $status (log: $dir/agree_blender.log)"
/usr/bin/python3 bench/cycles/analyse.py agree "$dir/agree_lx.exr" "$dir/cycles_agree.exr" ||
  fail "the tracer's and Cycles' images of the sample hall disagree (bench/cycles/README.md)"
echo "test-blender: ok"
