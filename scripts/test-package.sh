#!/usr/bin/env bash
# make test-package: the .deb make package built, installed and run. As root
# with CI=true (a throwaway machine) it is installed for real with dpkg -i,
# which also checks that its Depends are Debian packages that are there, and
# removed afterwards; elsewhere it is unpacked with dpkg -x into a temporary
# root and run from there. Either way:
#   - Depends names the runtime libraries (dpkg-shlibdeps found them);
#   - lx --version names the package's version; lx sample writes the sample;
#   - the man page, the bash completion, the CMake package and the Python
#     module are where Debian looks for them, and the module imports;
#   - installed for real, examples/ builds against it with no hints.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build/package}
say() { echo "test-package: $*"; }
fail() { echo "test-package: FAILED: $*" >&2; exit 1; }
SECONDS=0
deb=$(ls "$dir"/lxengine_*_amd64.deb 2>/dev/null | head -1)
[ -n "$deb" ] || fail "no lxengine_*_amd64.deb in $dir (make package)"
version=$(dpkg-deb -f "$deb" Version)
depends=$(dpkg-deb -f "$deb" Depends)
say "$(basename "$deb"): version $version, $(du -k "$deb" | cut -f1) KiB"
for lib in libembree libtbb libassimp libopenexr libpng libepoxy libglfw libegl-mesa0; do
  grep -q "$lib" <<< "$depends" || fail "Depends does not name $lib: $depends"
done

tmp=$(mktemp -d /tmp/lx-test-package.XXXXXX)
installed=0
cleanup() {
  if [ $installed = 1 ]; then dpkg -r lxengine > /dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
if [ "${CI:-}" = true ] && [ "$(id -u)" = 0 ]; then
  dpkg -i "$deb" > "$tmp/dpkg.log" || { cat "$tmp/dpkg.log"; fail "dpkg -i"; }
  installed=1
  root=
  say "installed with dpkg -i"
else
  dpkg -x "$deb" "$tmp/root"
  root="$tmp/root"
  say "unpacked with dpkg -x into a temporary root"
fi
lx="$root/usr/bin/lx"
[ -x "$lx" ] || fail "no /usr/bin/lx in the package"
"$lx" --version | grep -qF "$version" || fail "lx --version does not name $version: $("$lx" --version)"
(cd "$tmp" && HOME="$tmp" "$lx" --quiet sample "$tmp/data" > /dev/null)
[ -f "$tmp/data/openmw.cfg" ] || fail "lx sample wrote no openmw.cfg"
(cd "$tmp" && HOME="$tmp" "$lx" cells --json --openmw-cfg "$tmp/data/openmw.cfg" > "$tmp/cells.json")
say "lx --version, lx sample and lx cells run from the package"

for f in usr/share/man/man1/lx.1.gz usr/share/bash-completion/completions/lx usr/lib/pkgconfig/lxengine.pc \
         usr/include/lxengine/tes3/world.h; do
  [ -f "$root/$f" ] || fail "no /$f in the package"
done
ls "$root"/usr/lib/cmake/lxengine/lxengineConfig.cmake > /dev/null || fail "no CMake package"
zcat "$root/usr/share/man/man1/lx.1.gz" | grep -q '^\.TH' || fail "the man page has no .TH"
module=$(ls "$root"/usr/lib/python3/dist-packages/ | grep -i lxengine | head -1)
[ -n "$module" ] || fail "no lxengine module in /usr/lib/python3/dist-packages"
if [ -z "$root" ]; then
  (cd "$tmp" && /usr/bin/python3 -c 'import lxengine, sys; print(lxengine.__file__)') > "$tmp/py.txt"
  grep -q '^/usr/lib/python3/dist-packages/' "$tmp/py.txt" || fail "import lxengine found $(cat "$tmp/py.txt")"
else
  (cd "$tmp" && PYTHONPATH="$root/usr/lib/python3/dist-packages" /usr/bin/python3 -c 'import lxengine')
fi
if [ -z "$root" ]; then
  # Installed in /usr: find_package(lxengine) finds it with no hint at all.
  cmake -S examples -B "$tmp/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release > "$tmp/examples.log" 2>&1 &&
    cmake --build "$tmp/examples" >> "$tmp/examples.log" 2>&1 || { cat "$tmp/examples.log"; fail "examples/ on /usr"; }
  "$tmp/examples/list_cells" "$tmp/data/lxsample.esm" | grep -q "^interior  Lx Sample Hall  " || fail "list_cells"
  say "examples/ built against the package in /usr and run"
fi
say "man page, bash completion, CMake and pkg-config files, and the Python module ($module) are in place"
say "ok (${SECONDS} s)"
