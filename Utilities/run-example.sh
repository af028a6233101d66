#!/usr/bin/env bash
# The main job on the bundled example, from a fresh Debian 12 machine: installs what is missing
# (as root), builds Monocle against the system VTK, and runs monocle-modeler on the bundled scene
# Examples/Data/coffee-clicks.monocle.json (the coffee cup, a generalized cylinder, §4.1, from ten
# clicks: every curve traced, none drawn). It writes the textured model to OUTPUT_DIR (default
# build/example/) as coffee-clicks.gltf, .obj (+ .mtl, coffee-clicks-texture.png), .ply and .vtp,
# and two screenshots, coffee-clicks-original.png (the photo's viewpoint) and
# coffee-clicks-orbit.png (turned), rendered under xvfb-run when there is no X display.
#
#   bash Utilities/run-example.sh [SCENE.json] [OUTPUT_DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$root/build
scene=${1:-$root/Examples/Data/coffee-clicks.monocle.json}
out=${2:-$build/example}
bash "$root/Utilities/setup-debian.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build "$build" -j "${MONOCLE_JOBS:-2}" --target monocle-modeler
mkdir -p "$out"
name=$(basename "$scene" .json)
name=${name%.monocle}
display=()
if [ -z "${DISPLAY:-}" ]; then
  display=(xvfb-run -a -s "-screen 0 1024x768x24 -noreset") # -noreset: see run-tests.sh
fi
modeler=$build/bin/monocle-modeler
"$modeler" "$scene" --verbose --export "$out/$name.gltf" --export "$out/$name.obj" \
  --export "$out/$name.ply" --export "$out/$name.vtp"
"${display[@]}" "$modeler" "$scene" --quiet --screenshot "$out/$name-original.png" --view original
"${display[@]}" "$modeler" "$scene" --quiet --screenshot "$out/$name-orbit.png" --view orbit
echo "run-example: wrote $out/$name.{gltf,obj,mtl,ply,vtp}, $name-texture.png and $out/$name-{original,orbit}.png"
