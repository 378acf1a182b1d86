#!/usr/bin/env bash
# make bench-cycles: lxengine's ray tracer against Blender's Cycles on the
# same cells, the same picture, and the time each takes to reach the same
# error. README.md beside this file says what is set up and why; in short:
#   1. lx export each scene to .glb (the sample hall; an OAAB cell, with 50%
#      grey stand-ins for the textures that live in Morrowind.esm's BSAs);
#   2. lxengine renders two independent reference halves and a ladder of
#      sample counts for a few --light-samples settings (the camera taken
#      from the exported file, so that both render the same view);
#   3. one Blender process imports the .glb, sets Cycles up to compute the
#      same thing (cycles_render.py) and renders its reference halves and
#      its ladder;
#   4. analyse.py checks that the two references agree (it exits non-zero,
#      and so does this script, when they do not), measures each ladder
#      render's RMSE against its own renderer's reference, interpolates the
#      time to the target RMSE, and writes the table and the plot.
#
# Environment (defaults in brackets):
#   LX                    the lx binary [build/release/apps/lx/lx]
#   LX_BENCH_OUT          output folder [build/bench-cycles]
#   LX_BENCH_SCENES       which scenes, of: hall oaab [hall oaab]
#   LX_BENCH_OAAB         OAAB's Data Files [../shared/realdata/mods/oaab/Data Files]
#   LX_BENCH_OAAB_CELL    the OAAB cell [OAAB_Ships]
#   LX_BENCH_SIZE         WxH [160x90]
#   LX_BENCH_THREADS      threads for both renderers [2]
#   LX_BENCH_TARGET       target RMSE, relative to the mean lit value [0.10]; 2% is reported too
#   LX_BENCH_WAIT         seconds to wait for a quiet machine (load < 0.7) [900]
#   LX_BENCH_DOCS=1       also copy the plot to docs/cycles_rmse.png
#   LX_BENCH_QUICK=1      a short run (small ladders and references) to try the pipeline
#   LX_BENCH_LX_REF_SPP, LX_BENCH_LX_REF_LS, LX_BENCH_LX_LADDER_{1,4,16}, LX_BENCH_LX_LADDER_ONE_{1,4},
#   LX_BENCH_CY_REF, LX_BENCH_CY_LADDER   the sample counts (see below)
set -euo pipefail
cd "$(dirname "$0")/../.."

LX=${LX:-build/release/apps/lx/lx}
OUT=${LX_BENCH_OUT:-build/bench-cycles}
SCENES=${LX_BENCH_SCENES:-hall oaab}
OAAB=${LX_BENCH_OAAB:-../shared/realdata/mods/oaab/Data Files}
OAAB_CELL=${LX_BENCH_OAAB_CELL:-OAAB_Ships}
SIZE=${LX_BENCH_SIZE:-160x90}
W=${SIZE%x*}
H=${SIZE#*x}
THREADS=${LX_BENCH_THREADS:-2}
TARGET=${LX_BENCH_TARGET:-0.10}
WAIT=${LX_BENCH_WAIT:-900}
PY=/usr/bin/python3 # Debian's, with python3-numpy and python3-matplotlib (not a pyenv shim)

# Sampling. lxengine: references of 2 x LX_REF_SPP pixel samples at
# LX_REF_LS light samples; ladders of pixel samples for each light-sample
# count. Cycles: references of 2 x CY_REF samples, a ladder of sample counts.
# shellcheck disable=SC2034  # LX_LADDER_<n> are read as ${!var} below
LX_REF_SPP=${LX_BENCH_LX_REF_SPP:-1024}
LX_REF_LS=${LX_BENCH_LX_REF_LS:-2}
LX_LADDER_1=${LX_BENCH_LX_LADDER_1:-"4 8 16 32 64 128 256 512"}
LX_LADDER_4=${LX_BENCH_LX_LADDER_4:-"2 4 8 16 32 64 128"}
LX_LADDER_16=${LX_BENCH_LX_LADDER_16:-"1 2 4 8 16"}
# --light-pick one: the light samples go to lights drawn by their light at
# the point, not to each light.
LX_LADDER_ONE_1=${LX_BENCH_LX_LADDER_ONE_1:-"4 8 16 32 64 128 256 512 1024"}
LX_LADDER_ONE_4=${LX_BENCH_LX_LADDER_ONE_4:-"2 4 8 16 32 64 128 256"}
CY_REF=${LX_BENCH_CY_REF:-4096}
CY_LADDER=${LX_BENCH_CY_LADDER:-"8 16 32 64 128 256 512 1024"}
if [ -n "${LX_BENCH_QUICK:-}" ]; then
  LX_REF_SPP=32 LX_REF_LS=4
  # shellcheck disable=SC2034  # read as ${!var} below
  LX_LADDER_1="4 16" LX_LADDER_4="2 8" LX_LADDER_16="1 4" LX_LADDER_ONE_1="4 16" LX_LADDER_ONE_4="2 8"
  CY_REF=128 CY_LADDER="8 32"
fi

now() { date +%s.%N; }
took() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }
say() { echo "bench-cycles: $*"; }

T_ALL=$(now)
bash scripts/install-deps.sh blender python3-numpy python3-matplotlib
if [ ! -x "$LX" ]; then
  say "$LX not found or not executable (run make build, or set LX)" >&2
  exit 1
fi
LX=$(realpath "$LX")
mkdir -p "$OUT"
OUT=$(realpath "$OUT")

# ------------------------------------------------------------------ machine
CPU=$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -1)
FLAGS=$(grep -m1 '^flags' /proc/cpuinfo || true)
SIMD=$(for f in avx2 avx512f; do grep -qw "$f" <<<"$FLAGS" && printf '%s ' "$f"; done)
BLENDER=$(blender --version 2>/dev/null | head -1)
say "CPU: $CPU (${SIMD:-no AVX2}), $(nproc) cores; $BLENDER; $SIZE, $THREADS threads"

# Timing hygiene: wait (up to LX_BENCH_WAIT s) for the 1-minute load to fall below 0.7.
waited=0
while awk '{ exit !($1 >= 0.7) }' /proc/loadavg && [ "$waited" -lt "$WAIT" ]; do
  [ "$waited" -eq 0 ] && say "waiting for a quiet machine (load $(cut -d' ' -f1-3 /proc/loadavg))"
  sleep 30
  waited=$((waited + 30))
done
LOAD_START=$(cut -d' ' -f1-3 /proc/loadavg)
say "load at start: $LOAD_START (waited ${waited} s)"

# ------------------------------------------------------------------ one scene
lx_trace() { # name spp light-samples seed [more lx render options]
  local name=$1 spp=$2 ls=$3 seed=$4
  shift 4
  local t
  t=$(now)
  "$LX" render "${DATA[@]}" --cell "$CELL" --camera "$CAM" --look-at "$LOOK" --fov "$FOV" \
    --renderer trace --attenuation inverse-square --no-clamp --no-ambient --no-fog \
    --shadows soft --area-mode soft-shadow --light-mode all --bounces 0 \
    --spp "$spp" --light-samples "$ls" --seed "$seed" --threads "$THREADS" \
    --width "$W" --height "$H" --exr "$dir/$name.exr" --out "$dir/$name.png" --json "$@" \
    >"$dir/$name.json" 2>>"$dir/lx.log" || {
    say "lx render $name failed (log: $dir/lx.log)" >&2
    return 1
  }
  took "$t" >"$dir/$name.wall"
}

run_scene() { # key
  local key=$1 t
  dir=$OUT/$key
  rm -rf "$dir"
  mkdir -p "$dir"
  case "$key" in
    hall)
      LABEL="Lx Sample Hall"
      CELL="Lx Sample Hall"
      DATA=()
      ;;
    oaab)
      if [ ! -d "$OAAB" ]; then
        say "OAAB's data ($OAAB) is not here: skipping the OAAB scene" >&2
        return 0
      fi
      LABEL=$OAAB_CELL
      CELL=$OAAB_CELL
      # Stand-ins for the textures OAAB takes from Morrowind.esm's data
      # (not here): a flat 50% grey, the same file for lxengine and (through
      # the export) for Blender, instead of lx's magenta placeholder, which
      # the export leaves out (Blender would get an untextured material).
      local base=(--data "$(realpath "$OAAB")" --content OAAB_Data.esm --content OAAB_Cells.ESP)
      "$LX" check "${base[@]}" --json >"$dir/check.json" 2>/dev/null || true
      mkdir -p "$dir/standins"
      $PY bench/cycles/analyse.py grey-tga "$dir/grey.tga"
      "$LX" image convert "$dir/grey.tga" "$dir/grey.dds" --format rgba --mips >/dev/null
      local n
      n=$($PY bench/cycles/analyse.py standins "$dir/check.json" "$CELL" "$dir/standins" "$dir/grey.dds")
      say "$CELL: $n missing textures get the grey stand-in"
      DATA=("${base[@]}" --data "$dir/standins")
      ;;
    *)
      say "unknown scene '$key' (hall, oaab)" >&2
      return 1
      ;;
  esac

  t=$(now)
  # lx warns (exit 1) when a plugin's masters are not loaded (Morrowind.esm
  # for OAAB): what resolves is exported; the file must be there.
  "$LX" export "${DATA[@]}" --cell "$CELL" --out "$dir/scene.glb" --json >"$dir/export.json" 2>"$dir/export.log" || true
  [ -s "$dir/scene.glb" ] || { say "lx export wrote no $dir/scene.glb" >&2; cat "$dir/export.log" >&2; return 1; }
  read -r CAM LOOK FOV < <($PY bench/cycles/analyse.py camera "$dir/scene.glb")
  say "$LABEL: exported in $(took "$t") s ($(stat -c %s "$dir/scene.glb") bytes); camera $CAM -> $LOOK, fov $FOV"

  # lxengine: references, then the ladders.
  t=$(now)
  lx_trace lx_refA "$LX_REF_SPP" "$LX_REF_LS" 1001
  lx_trace lx_refB "$LX_REF_SPP" "$LX_REF_LS" 1002
  say "$LABEL: lxengine references (2 x $LX_REF_SPP spp x $LX_REF_LS light samples) in $(took "$t") s"
  t=$(now)
  for ls in 1 4 16; do
    local var=LX_LADDER_$ls
    for spp in ${!var}; do
      lx_trace "lx_l${ls}_s${spp}" "$spp" "$ls" 1
    done
  done
  for ls in 1 4; do
    local var=LX_LADDER_ONE_$ls
    for spp in ${!var}; do
      lx_trace "lx_l${ls}one_s${spp}" "$spp" "$ls" 1 --light-pick one
    done
  done
  say "$LABEL: lxengine ladders in $(took "$t") s"

  # Cycles: one Blender process, references then the ladder.
  local renders=(--render "refA:$CY_REF:1001" --render "refB:$CY_REF:1002")
  for n in $CY_LADDER; do renders+=(--render "s$n:$n:1"); done
  t=$(now)
  local status=0
  LX_T0=$t blender -b --factory-startup --debug-cycles --python-exit-code 1 \
    --python bench/cycles/cycles_render.py -- --glb "$dir/scene.glb" --out "$dir" \
    --width "$W" --height "$H" --threads "$THREADS" "${renders[@]}" >"$dir/blender.log" 2>&1 || status=$?
  say "$LABEL: Blender (start, import, set-up, 2 x $CY_REF + ladder) in $(took "$t") s"
  if [ "$status" -ne 0 ]; then
    grep -E '^cycles_render|Error|Traceback' "$dir/blender.log" | tail -20 >&2
    say "blender exited with $status (log: $dir/blender.log)" >&2
    return 1
  fi

  cat >"$dir/meta.json" <<EOF
{"cell": "$CELL", "width": $W, "height": $H, "threads": $THREADS,
 "lx_ref": "2 x $LX_REF_SPP spp x $LX_REF_LS ls", "load_start": "$LOAD_START", "load_end": "$(cut -d' ' -f1-3 /proc/loadavg)"}
EOF
  $PY bench/cycles/analyse.py scene "$dir" --name "$LABEL" --target "$TARGET"
}

done_dirs=()
for key in $SCENES; do
  run_scene "$key" # set -e: a failed step ends the run
  if [ -f "$OUT/$key/result.json" ]; then done_dirs+=("$OUT/$key"); fi
done
[ ${#done_dirs[@]} -gt 0 ] || exit 1

LOAD_END=$(cut -d' ' -f1-3 /proc/loadavg)
rstatus=0
$PY bench/cycles/analyse.py report "${done_dirs[@]}" --md "$OUT/table.md" --png "$OUT/cycles_rmse.png" || rstatus=$?
{
  echo
  echo "CPU: $CPU (${SIMD:-no AVX2}), $(nproc) cores; $BLENDER; load averages (1, 5, 15 min) before the run" \
    "$LOAD_START, after it $LOAD_END (the run itself keeps $THREADS threads busy)."
} | tee -a "$OUT/table.md"
if [ -n "${LX_BENCH_DOCS:-}" ]; then
  cp "$OUT/cycles_rmse.png" docs/cycles_rmse.png
  say "copied the plot to docs/cycles_rmse.png"
fi
say "whole run: $(took "$T_ALL") s; results in $OUT"
if [ "$rstatus" -eq 3 ]; then
  say "FAILED: the two references disagree by more than the tolerance on at least one scene (table above)" >&2
  exit 1
fi
exit "$rstatus"
