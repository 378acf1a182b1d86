#!/usr/bin/env bash
# make demo: show what lxengine does, on data it makes itself.
set -euo pipefail
lx=$1
out=$2
mkdir -p "$out"
echo "lx is built at $lx"
"$lx" --help
