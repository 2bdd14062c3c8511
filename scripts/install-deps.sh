#!/usr/bin/env bash
# Installs every dependency of uwblast from Debian 12 packages (run as root, or with sudo).
# Nothing is downloaded at build time; this script is the one place that installs things.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config clang-format
  libtomlplusplus-dev libcli11-dev libfmt-dev libeigen3-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libhypre-dev libopenmpi-dev openmpi-bin
  libhdf5-openmpi-dev
  # Zoltan (recursive coordinate bisection of the grid over MPI ranks); its CMake target links
  # the Scotch libraries and zlib by path, so their -dev packages come with it.
  libtrilinos-zoltan-dev libptscotch-dev libscotch-dev zlib1g-dev
  python3 python3-matplotlib python3-numpy
)
# clang-14 with libFuzzer (libclang-rt-14-dev): the case loader's fuzz target (scripts/fuzz.sh)
PKGS+=(clang-14 libclang-rt-14-dev)
# chromium: the report test opens the HTML report in a headless browser
PKGS+=(chromium)
# python3-paraview: pvpython reads the flat-faced blocks' VTK series back (tests/vtk_blocks.sh)
PKGS+=(python3-paraview)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get install -y --no-install-recommends "${missing[@]}" || {
    $SUDO apt-get update
    $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
  }
fi
