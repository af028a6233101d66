#!/usr/bin/env bash
# Prepares a ParaView 5.11 SDK prefix for building the Monocle plug-in on Debian 12, without
# installing or removing any system package.
#
# Why: paraview-dev's CMake package refers to files that only python3-paraview ships (ParaView's
# vtkmodules, the wrapping hierarchy files, pvpython), and python3-paraview conflicts with
# python3-vtk9, which the system-VTK build needs. So the .deb is downloaded and unpacked into a
# private folder and an overlay prefix is built: symlinks to /usr, the unpacked files, and a real
# copy of the ParaView CMake package (its target files resolve their own real path).
#
# usage: paraview-sdk.sh DIR     -> prints the ParaView_DIR to use; idempotent
set -euo pipefail
dir=${1:?usage: paraview-sdk.sh DIR}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
prefix=$dir/prefix
stamp=$prefix/.monocle-sdk-complete
pvdir=$prefix/lib/x86_64-linux-gnu/cmake/paraview-5.11
if [ -f "$stamp" ]; then
  echo "$pvdir"
  exit 0
fi
[ -d /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11 ] || {
  echo "paraview-sdk.sh: paraview-dev is not installed (run Utilities/setup-debian.sh)" >&2
  exit 1
}
debs=$dir/debs
unpacked=$dir/python3-paraview
mkdir -p "$debs"
if ! ls "$debs"/python3-paraview_*.deb >/dev/null 2>&1; then
  # apt's sandbox user cannot write into a root-owned work tree: download in a temporary folder
  tmp=$(mktemp -d)
  chmod 777 "$tmp"
  (cd "$tmp" && apt-get download python3-paraview >&2)
  mv "$tmp"/python3-paraview_*.deb "$debs"/
  rm -rf "$tmp"
fi
if [ ! -d "$unpacked/usr/lib/python3/dist-packages/paraview" ]; then
  rm -rf "$unpacked"
  dpkg-deb -x "$debs"/python3-paraview_*.deb "$unpacked"
fi
rm -rf "$prefix"
mkdir -p "$prefix/lib/x86_64-linux-gnu/cmake" "$prefix/lib/x86_64-linux-gnu/vtk/hierarchy" "$prefix/bin"
# libraries: a symlink farm, except the folders replaced below
rmdir "$prefix/lib/x86_64-linux-gnu/cmake" "$prefix/lib/x86_64-linux-gnu/vtk/hierarchy" "$prefix/lib/x86_64-linux-gnu/vtk"
ln -s /usr/lib/x86_64-linux-gnu/* "$prefix/lib/x86_64-linux-gnu/"
rm "$prefix/lib/x86_64-linux-gnu/cmake" "$prefix/lib/x86_64-linux-gnu/vtk"
mkdir -p "$prefix/lib/x86_64-linux-gnu/cmake" "$prefix/lib/x86_64-linux-gnu/vtk/hierarchy"
ln -s /usr/lib/x86_64-linux-gnu/cmake/* "$prefix/lib/x86_64-linux-gnu/cmake/"
rm "$prefix/lib/x86_64-linux-gnu/cmake/paraview-5.11"
cp -a /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11 "$prefix/lib/x86_64-linux-gnu/cmake/"
# wrapping hierarchy: the system VTK's and ParaView's (from python3-paraview)
ln -s /usr/lib/x86_64-linux-gnu/vtk/hierarchy/* "$unpacked"/usr/lib/x86_64-linux-gnu/vtk/hierarchy/* \
  "$prefix/lib/x86_64-linux-gnu/vtk/hierarchy/"
ln -s "$unpacked/usr/lib/python3" "$prefix/lib/python3"
ln -s /usr/include "$prefix/include"
ln -s /usr/share "$prefix/share"
ln -s /usr/bin/* "$prefix/bin/"
# pvpython/pvbatch as real copies: they locate ParaView's Python relative to themselves; a
# symlink would make them load the system VTK's vtkmodules (two VTKs in one process crash).
rm -f "$prefix/bin/pvpython" "$prefix/bin/pvbatch" "$prefix/bin/pvbatch3.11" "$prefix/bin/pvpython3.11"
cp "$unpacked/usr/bin/pvpython3.11" "$prefix/bin/pvpython"
cp /usr/bin/pvbatch3.11 "$prefix/bin/pvbatch"
[ -x /usr/bin/pvserver ] && { rm -f "$prefix/bin/pvserver"; cp -L /usr/bin/pvserver "$prefix/bin/pvserver"; }
touch "$stamp"
echo "$pvdir"
