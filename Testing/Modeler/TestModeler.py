# SPDX-License-Identifier: BSD-3-Clause
"""The main job, headless (monocle-modeler): every export opens in an independent reader, the
glTF's JSON holds what a viewer needs, two runs give identical bytes, and bad scenes or command
lines exit non-zero with a message naming the problem.

    python3 TestModeler.py MONOCLE_MODELER SCENE.json WORKDIR
"""
import base64
import hashlib
import json
import os
import shutil
import subprocess
import sys

from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkGLTFReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkFiltersGeometry import vtkCompositeDataGeometryFilter

modeler, scene, work = sys.argv[1:4]
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def run(*args):
    p = subprocess.run([modeler, *args], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stderr


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
models = {ext: os.path.join(work, "a", "model." + ext) for ext in ("gltf", "obj", "ply", "vtp")}
os.makedirs(os.path.join(work, "a"))
code, err = run(scene, *sum((["--export", m] for m in models.values()), []), "--verbose")
check(code == 0, "the bundled scene builds a model (exit %d: %s)" % (code, err.strip()[-300:]))
for stage in ("scene", "NURBS fit", "cylinders", "export .gltf"):
    check(stage in err, "--verbose reports the timing of stage '%s'" % stage)

# the reference: the VTP holds the model exactly
vtp = vtkXMLPolyDataReader()
vtp.SetFileName(models["vtp"])
vtp.Update()
model = vtp.GetOutput()
points, polys = model.GetNumberOfPoints(), model.GetNumberOfPolys()
check(polys > 1000, "the model has polygons (%d)" % polys)
check(model.GetPointData().GetTCoords() is not None, "the VTP has texture coordinates")
check(model.GetFieldData().GetAbstractArray("TextureFileName").GetValue(0) == "model-texture.png",
      "the VTP names its texture")
triangles = 0
for c in range(polys):
    triangles += model.GetCell(c).GetNumberOfPoints() - 2

obj = vtkOBJReader()
obj.SetFileName(models["obj"])
obj.Update()
check(obj.GetOutput().GetNumberOfPolys() == polys, "OBJ: %d polygons" % obj.GetOutput().GetNumberOfPolys())
check(obj.GetOutput().GetPointData().GetTCoords() is not None, "OBJ: texture coordinates")
with open(os.path.join(work, "a", "model.mtl")) as f:
    check("map_Kd model-texture.png" in f.read(), "the MTL names the texture")
check(os.path.getsize(os.path.join(work, "a", "model-texture.png")) > 10000, "the texture PNG is written")

ply = vtkPLYReader()
ply.SetFileName(models["ply"])
ply.Update()
check(ply.GetOutput().GetNumberOfPoints() == points and ply.GetOutput().GetNumberOfPolys() == polys,
      "PLY: %d points, %d polygons" % (ply.GetOutput().GetNumberOfPoints(), ply.GetOutput().GetNumberOfPolys()))
check(ply.GetOutput().GetPointData().GetTCoords() is not None, "PLY: texture coordinates")
with open(models["ply"], "rb") as f:
    header = f.read(2000).split(b"end_header")[0].decode()
check("comment TextureFile model-texture.png" in header, "the PLY header names the texture")

gltf = vtkGLTFReader()
gltf.SetFileName(models["gltf"])
gltf.Update()
geometry = vtkCompositeDataGeometryFilter()
geometry.SetInputData(gltf.GetOutput())
geometry.Update()
check(geometry.GetOutput().GetNumberOfPolys() == triangles,
      "glTF (VTK's reader): %d triangles" % geometry.GetOutput().GetNumberOfPolys())
with open(models["gltf"]) as f:
    doc = json.load(f)
check(doc["asset"]["version"] == "2.0", "glTF asset version 2.0")
primitive = doc["meshes"][0]["primitives"][0]
accessors = doc["accessors"]
check(accessors[primitive["attributes"]["POSITION"]]["count"] == points, "glTF POSITION count")
check(accessors[primitive["attributes"]["TEXCOORD_0"]]["count"] == points, "glTF TEXCOORD_0 count")
check(accessors[primitive["attributes"]["NORMAL"]]["count"] == points, "glTF NORMAL count")
check(accessors[primitive["indices"]]["count"] == 3 * triangles, "glTF index count")
check(len(doc["textures"]) == 1 and len(doc["images"]) == 1, "glTF: one texture, one image")
sampler = doc["samplers"][doc["textures"][0]["sampler"]]
check(sampler["magFilter"] == 9729 and sampler["minFilter"] in (9729, 9985, 9987),
      "glTF sampler filters linearly (%s)" % sampler)
uri = doc["images"][0]["uri"]
check(uri.startswith("data:image/png;base64,") and
      base64.b64decode(uri.split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n", "glTF embeds a PNG")
buffer = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])
check(len(buffer) == doc["buffers"][0]["byteLength"], "glTF buffer length")
check(all(v["byteOffset"] + v["byteLength"] <= len(buffer) for v in doc["bufferViews"]),
      "glTF buffer views inside the buffer")

# byte-identical reruns
os.makedirs(os.path.join(work, "b"))
again = {ext: os.path.join(work, "b", "model." + ext) for ext in models}
code, err = run(scene, *sum((["--export", m] for m in again.values()), []), "--quiet")
check(code == 0 and err == "", "--quiet prints nothing on success")
for ext in models:
    check(digest(models[ext]) == digest(again[ext]), "rerun: identical %s bytes" % ext)

# errors: a clear message and a non-zero exit
bad = os.path.join(work, "bad.monocle.json")
with open(scene) as f:
    good = json.load(f)
shutil.copy(os.path.join(os.path.dirname(scene), good["photo"]["path"]), work)
cases = [
    ("unknown label", lambda s: s["curves"][0].update(label="handle"), "curves[0].label"),
    ("a part with one limb", lambda s: s["curves"].pop(0), "limb edges"),
    ("changed photo hash", lambda s: s["photo"].update(sha256="0" * 64), "photo.sha256"),
    ("missing photo", lambda s: s["photo"].update(path="nowhere.png"), "photo.path"),
    ("a click far from any edge", lambda s: s["curves"][0].pop("points") and
     s["curves"][0].update(seed=[5, 5]), "traced no edge"),
]
for name, edit, expected in cases:
    s = json.loads(json.dumps(good))
    edit(s)
    with open(bad, "w") as f:
        json.dump(s, f)
    code, err = run(bad, "--export", os.path.join(work, "bad.vtp"))
    check(code == 1 and expected in err, "%s: exit %d, message names '%s' (%s)" %
          (name, code, expected, err.strip().splitlines()[-1] if err.strip() else ""))
    check(not os.path.exists(os.path.join(work, "bad.vtp")), "%s: no model written" % name)
code, err = run(scene, "--export", os.path.join(work, "model.stl"))
check(code == 2 and ".gltf, .obj, .ply and .vtp" in err, "unknown export format: usage error")
code, err = run(scene, "--screenshot", os.path.join(work, "x.png"), "--look", "shiny")
check(code == 2 and "--look is textured or clay" in err, "unknown --look: usage error")
# without --export/--screenshot it is the Modeler window (TestModelerWindow.py): without a display
# that is a clear error, not a hang
headless = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
p = subprocess.run([modeler, scene], capture_output=True, text=True, timeout=60, env=headless)
check(p.returncode == 1 and "needs an X display" in p.stderr, "the window without a display: exit 1")
code, err = run(scene, "--export", os.path.join(work, "x.vtp"), "--play", "x.log")
check(code == 2 and "Modeler window" in err, "window options with --export: usage error")
code, err = run(os.path.join(work, "none.json"), "--export", os.path.join(work, "x.vtp"))
check(code == 1 and "none.json" in err, "a missing scene file is named")


# the symmetric example (§4.2): a model, glTF with its texture, identical bytes on a rerun
blox = os.path.join(os.path.dirname(scene), "blox.monocle.json")
outputs = []
for folder in ("c", "d"):
    os.makedirs(os.path.join(work, folder))
    outputs.append(os.path.join(work, folder, "blox.gltf"))
    code, err = run(blox, "--export", outputs[-1], "--export",
                                 os.path.join(work, folder, "blox.vtp"), "--verbose")
    check(code == 0 and "symmetry" in err, "the blox scene builds (exit %d: %s)" %
          (code, err.strip()[-200:]))
check(digest(outputs[0]) == digest(outputs[1]), "blox rerun: identical glTF bytes")
check(digest(os.path.join(work, "c", "blox.vtp")) == digest(os.path.join(work, "d", "blox.vtp")),
      "blox rerun: identical VTP bytes")
vtp.SetFileName(os.path.join(work, "c", "blox.vtp"))
vtp.Update()
symmetric = vtp.GetOutput()
check(symmetric.GetNumberOfPolys() >= 6, "blox: %d triangles" % symmetric.GetNumberOfPolys())
with open(outputs[0]) as f:
    doc = json.load(f)
check(doc["images"][0]["uri"].startswith("data:image/jpeg;base64,"),
      "blox glTF embeds the JPEG photo as it is")

print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
