#!/usr/bin/env bash
# Installs the npm packages the tests run through node (tools/*/package.json,
# pinned by their package-lock.json), only when they are missing or the lock
# changed. Node and npm come from Debian when the machine has none.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  bash scripts/install-deps.sh nodejs npm
fi

for dir in tools/*/; do
  [ -f "$dir/package-lock.json" ] || continue
  stamp="$dir/node_modules/.lx-lock"
  if [ -f "$stamp" ] && cmp -s "$stamp" "$dir/package-lock.json"; then
    continue
  fi
  echo "install-node-deps: npm ci in $dir"
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$dir/package-lock.json" "$stamp"
done
