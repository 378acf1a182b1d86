#!/usr/bin/env bash
# make test-web: the map viewer in a real browser. `lx map` renders the
# sample data's exterior into a tiled map folder; a local server serves it and
# Debian's chromium, driven by playwright-core (tools/web), loads the viewer
# and uses it: tests/web/check_map.mjs says what is checked.
#   LX=path/to/lx             the lx binary (default: the release build)
#   LX_MAP_DIR=DIR            check this existing map folder instead of running lx map
#   LX_WEB_KEEP=DIR           write into DIR and keep it (default: a temporary folder)
#   LX_UPDATE_DOCS=1          write the screenshot to docs/images/map.png (default: into the folder)
#   LX_CHROMIUM=PATH          the browser (default: /usr/bin/chromium, installed if missing)
set -euo pipefail
cd "$(dirname "$0")/.."

LX=${LX:-build/release/apps/lx/lx}

now() { date +%s.%N; }
took() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }

t=$(now)
if [ -z "${LX_CHROMIUM:-}" ] && [ ! -x /usr/bin/chromium ]; then
  bash scripts/install-deps.sh chromium
fi
bash scripts/install-node-deps.sh
echo "test-web: install check: $(took "$t") s"

if [ -n "${LX_WEB_KEEP:-}" ]; then
  dir=$LX_WEB_KEEP
  mkdir -p "$dir"
else
  dir=$(mktemp -d "${TMPDIR:-/tmp}/lx-test-web.XXXXXX")
fi
server=
cleanup() {
  if [ -n "$server" ]; then
    kill "$server" 2>/dev/null || true
    wait "$server" 2>/dev/null || true
  fi
  [ -n "${LX_WEB_KEEP:-}" ] || rm -rf "$dir"
}
trap cleanup EXIT
fail() {
  echo "test-web: FAILED: $1" >&2
  if [ -z "${LX_WEB_KEEP:-}" ]; then
    LX_WEB_KEEP=$dir  # keep the folder to look at
    echo "test-web: kept $dir" >&2
  fi
  exit 1
}

if [ -n "${LX_MAP_DIR:-}" ]; then
  map=$LX_MAP_DIR
else
  [ -x "$LX" ] || fail "$LX not found or not executable (run make build, or set LX)"
  map=$dir/map
  t=$(now)
  nice -n 10 "$LX" map --out "$map" --quiet || fail "lx map --out $map exited with $?"
  echo "test-web: lx map: $(took "$t") s ($(find "$map/tiles" -name '*.png' | wc -l) tiles)"
fi

# The server picks a free port and prints it; wait for that line.
node tests/web/serve.mjs "$map" >"$dir/serve.port" 2>"$dir/serve.log" &
server=$!
port=
for _ in $(seq 100); do
  port=$(head -n 1 "$dir/serve.port" 2>/dev/null || true)
  [ -n "$port" ] && break
  kill -0 "$server" 2>/dev/null || fail "the server exited: $(cat "$dir/serve.log")"
  sleep 0.1
done
[ -n "$port" ] || fail "the server printed no port within 10 s"

shot=$dir/map.png
[ "${LX_UPDATE_DOCS:-}" = 1 ] && shot=docs/images/map.png
t=$(now)
node tests/web/check_map.mjs --map "$map" --url "http://127.0.0.1:$port/" --screenshot "$shot" \
  >"$dir/check.json" || fail "tests/web/check_map.mjs (above)"
cat "$dir/check.json"
echo "test-web: browser checks: $(took "$t") s; screenshot: $shot"
echo "test-web: ok"
