#!/usr/bin/env bash
# The main job on the bundled example, from a fresh Debian 12 machine: installs what is missing
# (as root), builds Monocle against the system VTK, and computes the §2.1 saliency maps of
# Examples/Data/coffee.png into build/example/ (CurveSaliency.png, JunctionSaliency.png).
#
#   bash Utilities/run-example.sh [PHOTO] [OUTPUT_DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$root/build
photo=${1:-$root/Examples/Data/coffee.png}
out=${2:-$build/example}
bash "$root/Utilities/setup-debian.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build "$build" -j "${MONOCLE_JOBS:-2}" --target monocle-saliency
"$build/bin/monocle-saliency" "$photo" --out "$out"
