#!/usr/bin/env bash
# Builds the libFuzzer targets (build/fuzz, preset `fuzz`) and runs them.
#
#   scripts/fuzz.sh smoke [SECONDS]     every target for SECONDS (30) each, one after another
#   scripts/fuzz.sh run TARGET SECONDS  one target (or `all`)
#
# Seeds are read in place: the real third-party files under $LX_REALDATA
# (default ../shared/realdata beside the checkout) and the sample data set,
# which fuzz/lx_fuzz_sample writes into build/fuzz/sample. The seed folders
# under build/fuzz/seeds hold only symbolic links to those files. New inputs
# go to build/fuzz/corpus/TARGET, crashes, leaks, timeouts and OOMs to
# build/fuzz/findings/TARGET, logs to build/fuzz/logs/TARGET.log; nothing is
# written into the source tree. Exits non-zero when a target found something.
#
# Environment: JOBS (build parallelism, default nproc), NICE (niceness of
# the build and the fuzzers, default 10), FUZZ_ARGS (more libFuzzer flags).
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
build="$root/build/fuzz"
targets=(esm bsa nif dds raster config cell model)
realdata="${LX_REALDATA:-$root/../shared/realdata}"
# Absolute, so that the seed links work from build/fuzz/seeds.
[ -d "$realdata" ] && realdata="$(cd "$realdata" && pwd)"
jobs="${JOBS:-$(nproc)}"
nice_n="${NICE:-10}"

usage() {
  echo "usage: $0 smoke [SECONDS] | run TARGET|all SECONDS   (targets: ${targets[*]})" >&2
  exit 2
}

# Inputs above these are cut by libFuzzer; plugins and archives get room for
# several records or entries, models for the 3 MB Collada seed, the rest
# 1 MiB (64 KiB of config text).
max_len() {
  case "$1" in
    esm | bsa | model) echo $((4 << 20)) ;;
    config) echo $((64 << 10)) ;;
    *) echo $((1 << 20)) ;;
  esac
}

build_targets() {
  bash scripts/install-fuzz-deps.sh
  [ -f "$build/build.ninja" ] || nice -n "$nice_n" cmake --preset fuzz
  nice -n "$nice_n" cmake --build "$build" -j "$jobs"
}

# link DIR FILE...: a symbolic link in DIR to each file, named after its path.
link() {
  local dir="$1" f name
  shift
  for f in "$@"; do
    [ -f "$f" ] || continue
    name="${f#"$realdata"/}"
    name="${name#"$build"/}"
    ln -sf "$f" "$dir/${name//\//_}"
  done
}

# find_ext FOLDER EXT...: the files below FOLDER (realdata) with those extensions.
find_ext() {
  local dir="$realdata/$1" args=() e
  shift
  [ -d "$dir" ] || return 0
  for e in "$@"; do args+=(-o -iname "*.$e"); done
  find "$dir" -type f \( "${args[@]:1}" \) | sort
}

make_seeds() {
  local s="$build/sample" seeds="$build/seeds"
  nice -n "$nice_n" "$build/fuzz/lx_fuzz_sample" "$s" >/dev/null
  rm -rf "$seeds"
  for t in "${targets[@]}"; do mkdir -p "$seeds/$t" "$build/corpus/$t" "$build/findings/$t"; done
  mkdir -p "$build/logs"
  [ -d "$realdata" ] || echo "fuzz: no realdata folder at $realdata (set LX_REALDATA); sample seeds only" >&2
  mapfile -t esm < <(find_ext esm esm esp omwgame)
  link "$seeds/esm" "${esm[@]}" "$s/lxsample.esm" "$s/lxsample_patch.esp"
  link "$seeds/cell" "${esm[@]}" "$s/lxsample_patch.esp"
  mapfile -t f < <(find_ext bsa bsa ba2)
  link "$seeds/bsa" "${f[@]}" "$s/lxsample.bsa"
  mapfile -t f < <(find_ext nif nif kf)
  link "$seeds/nif" "${f[@]}" "$s"/entries/*.nif
  mapfile -t f < <(find_ext dds dds)
  link "$seeds/dds" "${f[@]}" "$s"/entries/*.dds
  mapfile -t f < <(find_ext tga tga; find_ext bmp bmp)
  link "$seeds/raster" "${f[@]}" "$s"/entries/*.tga "$s"/entries/*.bmp
  link "$seeds/config" "$s/openmw.cfg"
  # Morrowind.ini as the game writes its two sections (made here, in build/).
  printf '[Game Files]\r\nGameFile0=Morrowind.esm\r\nGameFile1=Tribunal.esm\r\n[Archives]\r\nArchive 0=Tribunal.bsa\r\n' \
    >"$seeds/config/Morrowind.ini"
  printf 'data="/x/&"y&&"\ndata-local=rel\ncontent=a.esm\nfallback-archive=b.bsa\nencoding=win1251\nreplace=content\n' \
    >"$seeds/config/quoting.cfg"
  # Models for the Assimp path: the Collada files of the OpenMW example suite,
  # and a small OBJ and glTF (one triangle, its buffer inline) made here.
  mapfile -t f < <(find_ext mods dae)
  link "$seeds/model" "${f[@]}"
  printf 'mtllib none.mtl\no quad\nv 0 0 0\nv 64 0 0\nv 64 64 0\nv 0 64 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n' \
    >"$seeds/model/quad.obj"
  printf '%s' '{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],'\
'"meshes":[{"primitives":[{"attributes":{"POSITION":1},"indices":0}]}],'\
'"buffers":[{"uri":"data:application/octet-stream;base64,AAABAAIAAAAAAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAAAAAACAPwAAAAA=","byteLength":44}],'\
'"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":6,"target":34963},{"buffer":0,"byteOffset":8,"byteLength":36,"target":34962}],'\
'"accessors":[{"bufferView":0,"componentType":5123,"count":3,"type":"SCALAR","max":[2],"min":[0]},'\
'{"bufferView":1,"componentType":5126,"count":3,"type":"VEC3","max":[1,1,0],"min":[0,0,0]}]}' \
    >"$seeds/model/triangle.gltf"
}

# run_one TARGET SECONDS: returns libFuzzer's status.
run_one() {
  local t="$1" secs="$2" log="$build/logs/$1.log" rc=0
  echo "fuzz: $t for ${secs}s (log: ${log#"$root"/})"
  ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}" \
  UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
    nice -n "$nice_n" "$build/fuzz/fuzz_$t" "$build/corpus/$t" "$build/seeds/$t" \
    -max_total_time="$secs" -max_len="$(max_len "$t")" -rss_limit_mb=2048 -timeout=10 \
    -artifact_prefix="$build/findings/$t/" -print_final_stats=1 ${FUZZ_ARGS:-} >"$log" 2>&1 || rc=$?
  grep -E '^(stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb)|^#[0-9]+ *DONE' "$log" |
    sed 's/^/  /' || true
  echo "  corpus: $(find "$build/corpus/$t" -type f | wc -l) files; findings: $(find "$build/findings/$t" -type f | wc -l)"
  [ "$rc" -eq 0 ] || { echo "fuzz: $t FAILED (status $rc): see $log and build/fuzz/findings/$t" >&2; grep -m3 -E 'ERROR|runtime error|SUMMARY' "$log" >&2 || true; }
  return "$rc"
}

run_many() {
  local secs="$1" failed=()
  shift
  for t in "$@"; do run_one "$t" "$secs" || failed+=("$t"); done
  if [ ${#failed[@]} -gt 0 ]; then
    echo "fuzz: findings in: ${failed[*]}" >&2
    return 1
  fi
  echo "fuzz: all clean: $*"
}

case "${1:-}" in
  smoke)
    secs="${2:-30}"
    build_targets
    make_seeds
    run_many "$secs" "${targets[@]}"
    ;;
  run)
    [ $# -eq 3 ] || usage
    t="$2"
    if [ "$t" = all ]; then sel=("${targets[@]}"); else
      [[ " ${targets[*]} " == *" $t "* ]] || usage
      sel=("$t")
    fi
    build_targets
    make_seeds
    run_many "$3" "${sel[@]}"
    ;;
  *) usage ;;
esac
