#!/usr/bin/env bash
# Installs what the fuzzing build needs beyond scripts/install-deps.sh: clang
# and libFuzzer (Debian 12 ships libFuzzer's runtime in libclang-rt-14-dev,
# which plain `clang` does not pull in). Idempotent, through install-deps.sh.
# `make test` never calls this.
set -euo pipefail
exec bash "$(dirname "$0")/install-deps.sh" clang libclang-rt-14-dev
