"""§4.2 from Python: the bundled blox photo, a person's clicks on three edges of the long block
and lines drawn along the others, the symmetric pairs and the surfaces, saved as a scene and
turned into a textured, bilaterally symmetric model whose hidden end is mirrored in; exported as
glTF and OBJ.

    python3 symmetric_from_clicks.py [OUTPUT_DIR]
"""
import json
import os
import shutil
import sys

import monocle

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1] if len(sys.argv) > 1 else "symmetric-example"
os.makedirs(out, exist_ok=True)
shutil.copy(os.path.join(here, "..", "Data", "blox.jpg"), out)

# the block's corners (image coordinates, y down): top T1..T4, bottom B1, B3, B4
T1, T2, T3, T4 = (87.0, 82.5), (132.05, 62.13), (149.53, 69.29), (103.6, 90.63)
B1, B3, B4 = (86.8, 104.1), (147.29, 88.96), (101.8, 111.32)


def drawn(a, b):
    return [list(a), [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], list(b)]


scene = {
    "format": "monocle-scene", "version": 1,
    "photo": {"path": "blox.jpg"},
    # the paper's §2.1–2.3 for a box's sharp edges: Sobel tokens at 0.25/0.6 with the voted
    # tangents, and every junction stops a curve (the defaults, the photo settings, let a curve go
    # on through a junction where it continues, which joins a box's edges met in line)
    "saliency": {"scale": 2, "lowThreshold": 0.25, "highThreshold": 0.6, "derivativeScale": 0,
                 "tokenTangentWeight": 0},
    "tracing": {"searchRadius": 3, "bridgeLength": 0},
    "fitting": {"tolerance": 0.3},
    # the estimated direction puts the visible end (surface 2, mirrored) in front: no flip needed
    "symmetry": {"planeAngle": 36.5},
    "curves": [
        {"id": 0, "label": "symmetric", "partner": 1, "points": drawn(T1, T4)},
        {"id": 1, "label": "symmetric", "partner": 0, "seed": [141.1, 65.9]},   # a click
        {"id": 2, "label": "symmetric", "partner": 3, "points": drawn(T4, B4)},
        {"id": 3, "label": "symmetric", "partner": 2, "seed": [148.9, 77.0]},   # a click
        {"id": 4, "label": "surface", "points": drawn(T1, B1)},
        {"id": 5, "label": "surface", "points": drawn(B1, B4)},
        {"id": 6, "label": "surface", "seed": [109.0, 72.1]},                   # a click
        {"id": 7, "label": "surface", "points": drawn(T4, T3)},
        {"id": 8, "label": "surface", "points": drawn(B4, B3)},
    ],
    "surfaces": [
        {"id": 0, "curves": [0, 7, 1, 6]},  # top
        {"id": 1, "curves": [7, 3, 8, 2]},  # front
        {"id": 2, "curves": [0, 2, 5, 4]},  # the visible end, mirrored into the hidden one
    ],
}
scene_path = os.path.join(out, "block.monocle.json")
with open(scene_path, "w") as f:
    json.dump(scene, f, indent=2)

model, texture = monocle.reconstruct(scene_path)
mirrored = monocle.array(model, "Mirrored")
print("block: %d triangles, %d of them the hidden end" % (model.GetNumberOfPolys(), mirrored.sum()))
for name in ("block.gltf", "block.obj"):
    written = monocle.export(model, texture, os.path.join(out, name))
    print("wrote", written)
    if os.path.getsize(written) < 1000:
        sys.exit("%s is too small" % written)
if model.GetNumberOfPolys() < 6 or not 0 < mirrored.sum() < model.GetNumberOfPolys():
    sys.exit("unexpected result")
