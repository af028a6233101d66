#!/usr/bin/env bash
# ParaView's Python on Debian 12, with the Monocle plug-in's SDK: runs the pvpython (or, from
# pvbatch.sh, pvbatch) copies in build-paraview-sdk/prefix/bin, preparing that prefix first if
# needed (Utilities/paraview-sdk.sh; it downloads python3-paraview's .deb once).
#
# Why not /usr/bin/pvbatch: Debian's `paraview` package has no `paraview` Python module (it is in
# python3-paraview, which conflicts with python3-vtk9, so it is not installed): /usr/bin/pvbatch
# fails with "No module named 'paraview'" and there is no pvpython at all. The SDK's copies find
# ParaView's Python relative to their own path (a symlink would not: see paraview-sdk.sh).
#
#   bash Utilities/pvpython.sh [PVPYTHON-ARGS...]   e.g. Utilities/pvpython.sh script.py
#   bash Utilities/pvbatch.sh --force-offscreen-rendering script.py
#   bash Utilities/paraview.sh            the GUI, with a working Python Shell
#   MONOCLE_PARAVIEW_SDK=DIR to use another SDK folder (default: build-paraview-sdk here)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
tool=${MONOCLE_PARAVIEW_TOOL:-pvpython}
case $tool in
  pvpython | pvbatch | pvserver | paraview) ;;
  *)
    echo "pvpython.sh: MONOCLE_PARAVIEW_TOOL must be pvpython, pvbatch, pvserver or paraview," \
      "not '$tool'" >&2
    exit 2
    ;;
esac
sdk=${MONOCLE_PARAVIEW_SDK:-$root/build-paraview-sdk}
bash "$root/Utilities/paraview-sdk.sh" "$sdk" >/dev/null
exe=$(cd "$sdk" && pwd)/prefix/bin/$tool
if [ "$tool" = paraview ] && [ -L "$exe" ]; then
  # the GUI too, for its Python Shell: a real copy finds the SDK's Python, as pvpython does
  cp -L /usr/bin/paraview "$exe.tmp.$$" && mv "$exe.tmp.$$" "$exe"
fi
if [ ! -x "$exe" ] || [ -L "$exe" ]; then
  echo "pvpython.sh: $exe is missing or a symlink (rebuild the SDK: rm -rf $sdk/prefix)" >&2
  exit 1
fi
exec "$exe" "$@"
