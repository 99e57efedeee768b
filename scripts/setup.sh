#!/usr/bin/env bash
# Installs the Debian packages snakesim needs, only those missing (Debian 12; run as root or with sudo).
set -euo pipefail
packages=(build-essential cmake pkg-config git
  libeigen3-dev libbox2d-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libimgui-dev libglfw3-dev libosmesa6-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev libhdf5-dev libnlopt-cxx-dev
  xvfb xauth xdotool imagemagick
  python3-dev python3-pybind11 pybind11-dev python3-numpy python3-pytest
  python3-matplotlib python3-pandas python3-h5py python3-scipy
  ffmpeg libcairo2-dev slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
