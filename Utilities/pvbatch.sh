#!/usr/bin/env bash
# pvbatch of the Monocle plug-in's ParaView SDK on Debian 12: see Utilities/pvpython.sh.
#   bash Utilities/pvbatch.sh --force-offscreen-rendering script.py
MONOCLE_PARAVIEW_TOOL=pvbatch exec bash "$(dirname "${BASH_SOURCE[0]}")/pvpython.sh" "$@"
