"""§4.1 from Python: the bundled coffee photo, a person's curves along the cup (two limb edges
and the rim, drawn as polylines in image coordinates, y down), saved as a scene and turned into
a textured generalized cylinder, exported as glTF.

    python3 cylinder_from_clicks.py [OUTPUT_DIR]
"""
import hashlib
import json
import math
import os
import shutil
import sys

import monocle

here = os.path.dirname(os.path.abspath(__file__))
photo = os.path.join(here, "..", "Data", "coffee.png")
out = sys.argv[1] if len(sys.argv) > 1 else "cylinder-example"
os.makedirs(out, exist_ok=True)
shutil.copy(photo, out)


def line(a, b, n=11):
    return [[a[0] + (b[0] - a[0]) * i / (n - 1), a[1] + (b[1] - a[1]) * i / (n - 1)] for i in range(n)]


rim = [[291.5 + 115.5 * math.cos(2 * math.pi * k / 72), 104 + 90 * math.sin(2 * math.pi * k / 72)]
       for k in range(72)]
with open(photo, "rb") as f:
    digest = hashlib.sha256(f.read()).hexdigest()
scene = {
    "format": "monocle-scene", "version": 1,
    "photo": {"path": "coffee.png", "width": 600, "height": 400, "sha256": digest},
    "cylinders": {"ringResolution": 48, "capping": True, "mirrorBackTexture": True},
    "curves": [
        {"id": 0, "label": "limb", "points": line((176, 109), (201, 259))},
        {"id": 1, "label": "limb", "points": line((407, 109), (383, 254))},
        {"id": 2, "label": "cross-section", "closed": True, "points": rim},
    ],
}
scene_path = os.path.join(out, "cup.monocle.json")
with open(scene_path, "w") as f:
    json.dump(scene, f, indent=2)

model, texture = monocle.reconstruct(scene_path)
tilt = monocle.array(model, "Tilt")[0]
print("cup: %d polygons, tilt %.1f degrees" % (model.GetNumberOfPolys(), tilt))
written = monocle.export(model, texture, os.path.join(out, "cup.gltf"))
print("wrote", written)
# the checks that make this example a test: a model, the rim's tilt (acos(90/115.5) = 38.8°)
if model.GetNumberOfPolys() < 1000 or abs(tilt - 38.8) > 1 or os.path.getsize(written) < 10000:
    sys.exit("unexpected result")
