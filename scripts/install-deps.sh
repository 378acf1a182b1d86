#!/usr/bin/env bash
# Installs the Debian packages lxengine needs, only when one is missing.
# Idempotent: a machine that has everything runs no apt-get at all.
#   scripts/install-deps.sh             the build's and the tests' packages
#   scripts/install-deps.sh PKG...      these instead (install-fuzz-deps.sh)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libfmt-dev libcli11-dev nlohmann-json3-dev
  libstb-dev libsquish-dev libpng-dev zlib1g-dev libglm-dev
  libepoxy-dev libglfw3-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libembree-dev libtbb-dev libopenexr-dev libassimp-dev libtinygltf-dev libxxhash-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-pil
  libimgui-dev xvfb xauth
)
[ $# -gt 0 ] && packages=("$@")

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    SUDO=sudo
  else
    echo "install-deps: not root; run:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${missing[*]}"
