#!/usr/bin/env bash
# Installs every Debian package meso needs, installs the npm reference tools the tests use,
# configures (Release, Ninja), builds, and runs `meso info` on the bundled samples.
# Usage: ./setup.sh [--sanitize]   (--sanitize builds build-asan/ with ASan + UBSan as well)
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  build-essential cmake ninja-build pkg-config clang-format ccache
  libglm-dev libfmt-dev nlohmann-json3-dev libcli11-dev libtbb-dev
  libpng-dev zlib1g-dev libopenimageio-dev openimageio-tools libassimp-dev libtinyobjloader-dev libtinygltf-dev
  libembree-dev libfftw3-dev libastcenc-dev libzstd-dev zstd libdeflate-dev
  libepoxy-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libglfw3-dev libimgui-dev
  glslang-tools xvfb xauth
  libnvtt-bin python3
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libfuzzer-14-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-dask python3-distributed
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [[ $(id -u) -eq 0 ]] || SUDO=sudo
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
# Node.js runs the reference tools; Debian's nodejs/npm only where none is installed.
if ! command -v npm >/dev/null; then
  SUDO=""; [[ $(id -u) -eq 0 ]] || SUDO=sudo
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends nodejs npm
fi
(cd tests/reference && npm ci --no-audit --no-fund --loglevel=error)

# ccache (when installed) keys objects by paths relative to the checkout, so a fresh clone
# reuses what any other checkout of meso on this machine compiled. The sanitized and fuzz
# builds compile with -g, which makes ccache hash the checkout's folder too unless told not
# to; their debug info then names source files relative to the checkout that compiled them,
# which is all a sanitizer's stack trace needs.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-true}
JOBS=${MESO_JOBS:-$(nproc)}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$JOBS"
if [[ "${1:-}" == "--sanitize" ]]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMESO_SANITIZE=ON -DMESO_BUILD_BENCH=OFF
  cmake --build build-asan -j "$JOBS"
fi

echo
./build/bin/meso info data/sample/sphere.obj
./build/bin/meso info data/sample/bricks_height.png
