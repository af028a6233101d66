"""The `monocle` Python layer: reconstruct() and its error, export(), numpy views.

usage: TestPackagePython.py PHOTO.png   (the scenes are read beside it)
"""
import os
import sys
import tempfile


import monocle

photo = sys.argv[1]

out = tempfile.mkdtemp()
# the Python layer: reconstruct() and its error, export(), numpy views
import re  # noqa: E402

assert re.match(r"^\d+\.\d+\.\d+$", monocle.__version__), monocle.__version__
model, texture = monocle.reconstruct(os.path.join(os.path.dirname(photo), "coffee.monocle.json"))
assert model.GetNumberOfPolys() > 1000 and texture.GetDimensions()[:2] == (600, 400)
assert abs(monocle.array(model, "Tilt")[0] - 38.8) < 1  # the §4.1 field data survive the pipeline
assert monocle.points(model).shape == (model.GetNumberOfPoints(), 3)
assert monocle.array(model, "TextureCoordinates").shape == (model.GetNumberOfPoints(), 2)
for name in ("cup.vtp", "cup.ply", "cup.obj", "cup.gltf"):
    assert os.path.getsize(monocle.export(model, texture, os.path.join(out, name))) > 1000
try:
    monocle.reconstruct(os.path.join(out, "missing.monocle.json"))
    raise AssertionError("a missing scene was accepted")
except monocle.MonocleError as e:
    assert "missing.monocle.json" in str(e) and "scene failed" in str(e), str(e)
try:
    monocle.export(model, texture, os.path.join(out, "cup.stl"))
    raise AssertionError("an unknown format was accepted")
except monocle.MonocleError as e:
    assert ".gltf, .obj, .ply and .vtp" in str(e)
print("python layer: reconstruct, export, numpy views, errors")
