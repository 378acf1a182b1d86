#!/usr/bin/env bash
# make test-install: lxengine as a user's project sees it. cmake --install
# puts the release build under a temporary prefix; examples/ is configured
# against that prefix alone (find_package(lxengine), nothing from the source
# or build tree), built, and run on the sample data the installed lx writes:
#   - list_cells lists as many cells as lx esm stats counts CELL records;
#   - render_cell draws the sample hall to a PNG that is not one colour;
#   - list_cells built again through pkg-config (lxengine.pc) prints the same.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
tmp=$(mktemp -d /tmp/lx-test-install.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
say() { echo "test-install: $*"; }
fail() { echo "test-install: FAILED: $*" >&2; exit 1; }

SECONDS=0
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
prefix="$tmp/prefix"
[ -x "$prefix/bin/lx" ] || fail "no bin/lx under the prefix"
[ -f "$prefix/include/lxengine/engine/cell_scene.h" ] || fail "no engine headers under include/lxengine"
if grep -rlF "$PWD" "$prefix"/lib*/cmake "$prefix"/lib*/pkgconfig 2>/dev/null; then
  fail "the installed CMake or pkg-config files name the source tree (above)"
fi
say "installed into a temporary prefix: $(find "$prefix" -type f | wc -l) files"

cmake -S examples -B "$tmp/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
  > "$tmp/configure.log" || { cat "$tmp/configure.log"; fail "examples/ does not configure against the prefix"; }
cmake --build "$tmp/examples" -j "${JOBS:-2}" > "$tmp/build.log" || { cat "$tmp/build.log"; fail "examples/ does not build"; }
grep -qF "$PWD/src" "$tmp/examples/build.ninja" && fail "the examples were compiled against the source tree"

"$prefix/bin/lx" --quiet sample "$tmp/data" > /dev/null
esm="$tmp/data/lxsample.esm"
"$tmp/examples/list_cells" "$esm" > "$tmp/cells.txt"
want=$("$prefix/bin/lx" esm stats --json "$esm" | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["types"]["CELL"])')
got=$(grep -c -E '^(interior|exterior)  ' "$tmp/cells.txt")
[ "$got" = "$want" ] || fail "list_cells printed $got cells, lx esm stats counts $want"
grep -q "^interior  Lx Sample Hall  " "$tmp/cells.txt" || fail "list_cells did not list the sample hall"
say "list_cells: $got cells, as lx esm stats counts"

"$tmp/examples/render_cell" "$tmp/data/openmw.cfg" "Lx Sample Hall" "$tmp/hall.png" > "$tmp/render.txt"
/usr/bin/python3 - "$tmp/hall.png" <<'PY' || fail "render_cell's picture"
import sys, zlib, struct
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
w, h = struct.unpack(">II", data[16:24])
assert (w, h) == (320, 180), (w, h)
idat = b"".join(data[i + 8:i + 8 + struct.unpack(">I", data[i:i + 4])[0]]
                for i in range(8, len(data)) if data[i + 4:i + 8] == b"IDAT")
raw = zlib.decompress(idat)
assert len(raw) == h * (1 + w * 4), len(raw)  # RGBA8 rows, each after its filter byte
# One colour, filtered, leaves a handful of byte values; a lit hall, hundreds.
assert len(set(raw)) > 64, "nearly one colour: %d byte values" % len(set(raw))
PY
say "render_cell: $(cat "$tmp/render.txt")"

pc="$(find "$prefix" -name lxengine.pc | head -1)"
flags=$(PKG_CONFIG_PATH="$(dirname "$pc")" pkg-config --cflags --libs lxengine)
g++ -O1 examples/list_cells.cpp $flags -o "$tmp/list_cells_pc"
"$tmp/list_cells_pc" "$esm" | cmp -s - "$tmp/cells.txt" || fail "list_cells through pkg-config printed otherwise"
say "pkg-config: list_cells built with lxengine.pc prints the same"
say "ok (${SECONDS} s)"
