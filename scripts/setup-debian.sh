#!/usr/bin/env bash
# Installs every Debian (bookworm) package tessera needs to build, test and benchmark.
# Idempotent; run as root. Packages already present are left alone.
set -euo pipefail

packages=(
  # toolchain
  cmake ninja-build g++ ccache pkg-config git python3 python3-numpy python3-matplotlib
  python3-venv python3-dev
  fonts-dejavu-core
  # command line, tests, benchmarks
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  # sharded tile-set builds and msecurve sweeps in tests (GNU parallel)
  parallel
  # images
  libopenimageio-dev openimageio-tools libopenexr-dev libimath-dev
  # rendering
  libembree-dev libtbb-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libglm-dev
  # toroidal Delaunay / Voronoi (point sets only)
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  # SAT solver for packings
  libcadical-dev cadical
  # the texture viewer's test: headless Chromium with software WebGL2 (SwiftShader);
  # 16 packages, ~123 MB download, ~392 MiB installed (docs/textures.md, "CI")
  chromium
  # fuzzing (libFuzzer ships with clang)
  clang libclang-rt-14-dev
)

if [ "$(id -u)" -ne 0 ]; then
  echo "setup-debian.sh: must run as root (it calls apt-get)" >&2
  exit 1
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-debian.sh: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup-debian.sh: installing ${missing[*]}"
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
