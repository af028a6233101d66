#!/usr/bin/env bash
# ParaView's GUI with a working Python Shell on Debian 12 (a copy of /usr/bin/paraview in the
# Monocle plug-in's SDK prefix finds ParaView's Python module there): see Utilities/pvpython.sh.
#   bash Utilities/paraview.sh [PARAVIEW-ARGS...]
MONOCLE_PARAVIEW_TOOL=paraview exec bash "$(dirname "${BASH_SOURCE[0]}")/pvpython.sh" "$@"
