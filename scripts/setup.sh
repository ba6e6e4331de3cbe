#!/usr/bin/env bash
# Installs every Debian 12 package lfview needs to build, test and run.
# Idempotent and fast when everything is present (no apt-get update then).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  libglfw3-dev libosmesa6-dev libimgui-dev libstb-dev doctest-dev
  libegl-dev libegl-mesa0  # headless EGL (surfaceless), beside OSMesa
  libtbb-dev libcli11-dev nlohmann-json3-dev libspng-dev libhwy-dev
  libdeflate-dev libjpeg62-turbo-dev libtiff-dev
  xvfb xauth gnuplot-nox fonts-dejavu-core
  clang-format-14
  libboost-math-dev libnlopt-dev
  libpugixml-dev  # Raytrix XML calibrations
  libfftw3-dev  # the 2-D spectrum of lfview calibrate
  clang-14 libclang-rt-14-dev llvm-14  # fuzz targets (libFuzzer), scripts/sanitize.sh fuzz
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
