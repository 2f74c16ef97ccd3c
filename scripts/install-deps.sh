#!/usr/bin/env bash
# Installs everything Voxflow needs to build, test and render on Debian 12.
# Needs root (or sudo). Installs only what is missing, so it is quick to rerun.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config
  nlohmann-json3-dev libglm-dev libpng-dev zlib1g-dev libnifti2-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libglfw3-dev libimgui-dev libstb-dev fonts-dejavu-core libtinygltf-dev
  libgdcm-dev libgdcm-tools dcm2niix
  clang libclang-rt-14-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth xdotool time strace  # xdotool: the editor test with real X input
  dpkg-dev binutils  # the SDK check: cpack -G DEB (dpkg-shlibdeps), readelf
  pybind11-dev python3-dev python3-numpy python3-pytest
  python3-nbconvert python3-nbclient python3-ipykernel
  ffmpeg  # voxflow animate --format mp4|webm|gif (and ffprobe for its tests)
  python3-nibabel python3-pydicom  # peers: tests/python/test_peers.py reads their test data with both
  python3-pil  # pydicom decodes JPEG (baseline) through Pillow: the colour DICOM peer check
  python3-mypy  # tests/python/test_stubs.py type-checks the generated voxflow .pyi stubs
  libopenmpi-dev openmpi-bin  # mpirun voxflow render --distributed (optional: found at configure time, then built)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root or install sudo" >&2; exit 1; }
  sudo=sudo
fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
