#!/usr/bin/env bash
# Installs every build and test dependency of eigenhand from Debian packages.
# Idempotent: re-running it only checks that the packages are present.
set -euo pipefail
PKGS=(cmake g++ make pkg-config libeigen3-dev coinor-libipopt-dev libsuitesparse-dev
  libnlopt-cxx-dev liburdfdom-dev libtinyxml-dev libcgal-dev libassimp-dev libyaml-cpp-dev libqhull-dev
  libfcl-dev libtbb-dev libopenmpi-dev openmpi-bin libmujoco-dev libgl-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  clang-14 libclang-rt-14-dev lld  # libFuzzer targets (tests/fuzz); lld links the clang builds
  python3-matplotlib python3-scipy python3-yaml  # the sweep plots (tools/plot-sweep); the pool generator scripts in tools/pools
  pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-pandas  # the Python module and its tests
  libfreetype-dev zlib1g-dev fonts-dejavu-core libpng-dev  # the built-in SVG rasterizer (glyph outlines, PNG compression, its font; libpng decodes PNG in its tests)
  librsvg2-bin imagemagick libjs-three chromium)  # PNG of contact sheets and the reference the rasterizer is tested against, animated traces, the HTML viewer and its browser test
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PKGS[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
