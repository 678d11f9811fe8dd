#!/usr/bin/env bash
# Installs every Debian package pdamp's build, tests and plots need. Safe to run again: packages that are
# already present are skipped, and nothing is installed when all are there. With --fuzz it also installs
# what the fuzz targets and the sanitizer build need (clang, libFuzzer and the sanitizer runtimes;
# docs/reliability.md); the default build needs none of them.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbullet-dev       # broadphase (float64 build via pkg-config bullet-float64)
  libeigen3-dev       # small vectors
  libfftw3-dev        # complex power
  libassimp-dev       # mesh import (STL, OBJ, PLY)
  libhdf5-dev         # results files
  libyaml-cpp-dev     # scenario files
  libcli11-dev        # the pdamp command line
  pybind11-dev python3-dev # the Python module (python/, docs/python.md)
  libgtest-dev        # tests
  libbenchmark-dev    # bench/
  libopenmpi-dev openmpi-bin # mpirun -np K pdamp run (optional at build time; tests use 2 ranks)
  python3-matplotlib python3-h5py python3-numpy # pdamp snapshot (tools/pdamp_plots)
  liggghts            # bench/peers/liggghts and its long test (LIGGGHTS 3.8, never linked)
)
if [[ "${1:-}" == "--fuzz" ]]; then
  packages+=(clang libclang-rt-dev) # fuzz/ (PDAMP_FUZZ=ON): clang 14, libFuzzer, ASan and UBSan runtimes
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
