#!/usr/bin/env bash
# One-step set-up on a fresh Debian 12 machine: installs the Debian packages wap needs (only
# those missing; apt-get update first), then configures and builds into build/.
# Usage: bash scripts/setup.sh [extra cmake -D options]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config python3 libeigen3-dev libsuitesparse-dev libcli11-dev
  libtomlplusplus-dev nlohmann-json3-dev libfftw3-dev libgtest-dev libvtk9-dev libosmesa6-dev ffmpeg
  librsvg2-bin poppler-utils fonts-dejavu-core)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "installing: ${missing[*]}"
  $sudo apt-get update -qq
  # Debian's python3-paraview conflicts with python3-vtk9, which libvtk9-dev pulls in, and apt
  # will not swap them by itself. A machine left with ParaView installed (a CI run stopped in
  # its ParaView stage, say) would otherwise fail here: remove ParaView first, and say so.
  if [[ " ${missing[*]} " == *" libvtk9-dev "* ]] &&
    dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q "install ok installed"; then
    echo "removing python3-paraview: it conflicts with libvtk9-dev (reinstall it after building)"
    DEBIAN_FRONTEND=noninteractive $sudo apt-get remove -y -qq python3-paraview paraview > /dev/null
  fi
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
echo "built build/wap"
