#!/usr/bin/env bash
# Installs what Monocle needs on Debian 12 (as root; only the package registry is needed).
# Idempotent: does nothing when everything is there already.
set -euo pipefail
packages=(
  build-essential cmake git ca-certificates
  libvtk9-dev python3-vtk9 python3-numpy
  paraview paraview-dev openmpi-bin
  libopencv-dev libeigen3-dev libcgal-dev nlohmann-json3-dev python3-pythran
  libgtest-dev libbenchmark-dev
  libocct-modeling-algorithms-dev libocct-foundation-dev libocct-modeling-data-dev
  xvfb xauth xdotool imagemagick
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "setup-debian.sh: these packages are missing and installing them needs root: ${missing[*]}" >&2
  exit 1
fi
echo "setup-debian.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
