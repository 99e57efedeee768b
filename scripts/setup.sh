#!/usr/bin/env bash
# Installs the Debian packages snakesim needs, only those missing (Debian 12; run as root or with sudo).
#   bash scripts/setup.sh --run   what scripts/run.sh needs: the compiler and the libraries the `snakesim`
#                                 executable links (the window, `run` and every other command)
#   bash scripts/setup.sh         all of that and what the tests, the Python module, the docs site and the
#                                 package need (scripts/test.sh, .ci/run)
# Each optional feature that needs a package of the second list says which, with the command, when it is
# missing (video: ffmpeg; the Python module; the cluster test: slurm-wlm, munge; ...).
set -euo pipefail
# The executable: compiler, CMake and the libraries it links (HDF5 for trace.h5, cairo for figure files,
# OSMesa for headless rendering, GLFW and Dear ImGui for the window).
run_packages=(build-essential cmake pkg-config
  libeigen3-dev libbox2d-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libimgui-dev libglfw3-dev libosmesa6-dev libstb-dev libhdf5-dev libcairo2-dev)
# Everything else: the tests (GoogleTest; the window tests under Xvfb with xdotool and ImageMagick; video:
# ffmpeg; the cluster test: slurm-wlm, munge), the Python module and its tests, the docs site (mkdocs), the
# package (help2man), `snakesim tune` (NLopt, scipy for its Python check), and ccache for quick rebuilds.
test_packages=(git ccache
  libgtest-dev libgmock-dev
  xvfb xauth xdotool imagemagick ffmpeg
  python3-dev python3-pybind11 pybind11-dev python3-numpy python3-pytest
  python3-matplotlib python3-pandas python3-h5py python3-scipy libnlopt-cxx-dev
  mkdocs help2man slurm-wlm munge)
case "${1:-}" in
  --run) packages=("${run_packages[@]}") ;;
  "") packages=("${run_packages[@]}" "${test_packages[@]}") ;;
  *) echo "setup: usage: bash scripts/setup.sh [--run]" >&2; exit 2 ;;
esac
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
