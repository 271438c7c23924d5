#!/usr/bin/env bash
# Install the Debian 12 packages the project needs (compilers, MPI, FFTW, Eigen, GoogleTest, Python helpers).
# Idempotent: does nothing when every package is already installed. Needs root (or sudo).
# libfftw3-dev carries FFTW's OpenMP library (fftw3_omp) as well; g++ brings OpenMP (libgomp).
set -euo pipefail
pkgs=(cmake g++ make ccache git xz-utils pkg-config
      libopenmpi-dev openmpi-bin libfftw3-dev libfftw3-mpi-dev libeigen3-dev libgtest-dev
      python3 python3-numpy python3-matplotlib python3-mdanalysis)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
((${#missing[@]})) || { echo "all build dependencies present"; exit 0; }
echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
