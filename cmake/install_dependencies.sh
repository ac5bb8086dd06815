#!/usr/bin/env bash
# Installs the Debian packages this project builds, tests and documents with.
# Safe to run again: apt-get skips what is already there. Needs root (or sudo).
# libopenblas0-serial: CHOLMOD's dense kernels. Without it Debian links the reference BLAS
# (an 832k-face factorization 3.9-5.2 s instead of 3.0-3.3 s); the threaded OpenBLAS is
# faster still (2.5 s) but its last bits depend on the thread count, and the maps must not.
set -euo pipefail
packages=(build-essential cmake libcgal-dev libeigen3-dev libboost-dev
          libboost-program-options-dev nlohmann-json3-dev
          libsuitesparse-dev libopenblas0-serial libtbb-dev libgtest-dev libbenchmark-dev libpng-dev
          libopenimageio-dev libvtk9-dev pkg-config
          doxygen graphviz clang libclang-rt-14-dev libcgal-demo
          pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  echo "Installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
