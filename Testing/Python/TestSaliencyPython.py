"""Python test of the `monocle` package with the system VTK (run with /usr/bin/python3).

usage: TestSaliencyPython.py PHOTO.png
"""
import math
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkImagingCore import vtkImageDataStreamer  # noqa: F401 (next to vtkmodules)
from vtkmodules.vtkIOImage import vtkPNGReader

import monocle

photo = sys.argv[1]
assert monocle.__version__.count(".") == 2, monocle.__version__
s = monocle.vtkMonocleSaliency()
assert s.GetScale() == 2.5 and s.GetVotingMethod() == monocle.vtkMonocleSaliency.AUTOMATIC
s.SetScale(250.0)  # clamped to the documented range
assert s.GetScale() == 200.0, s.GetScale()
s.SetScale(4.0)
s.SetVotingMethodToFourier()

reader = vtkPNGReader()
reader.SetFileName(photo)
s.SetInputConnection(reader.GetOutputPort())
s.Update()
out = s.GetOutput()
w, h, _ = out.GetDimensions()
pd = out.GetPointData()
maps = {name: vtk_to_numpy(pd.GetArray(name)).reshape(h, w)
        for name in ("Lambda1", "Lambda2", "Orientation", "CurveSaliency", "JunctionSaliency")}
for name, m in maps.items():
    assert m.dtype == np.float32 and np.isfinite(m).all(), name
assert (maps["Lambda1"] >= maps["Lambda2"]).all() and (maps["Lambda2"] >= 0).all()
assert np.allclose(maps["CurveSaliency"], maps["Lambda1"] - maps["Lambda2"], atol=1e-5)
l1, l2 = maps["Lambda1"].astype(np.float64), maps["Lambda2"].astype(np.float64)
js = np.where(l1 + l2 > 0, l1 * l2 / np.maximum(l1 + l2, 1e-30) ** 2, 0.0)
assert np.allclose(maps["JunctionSaliency"], js, atol=1e-5)
assert maps["Orientation"].min() >= 0 and maps["Orientation"].max() < math.pi
assert maps["CurveSaliency"].max() > 0.8
print("tokens", s.GetNumberOfTokens(), "curve saliency max", maps["CurveSaliency"].max())

# Direct voting gives the same field.
s.SetVotingMethodToDirect()
s.Update()
direct = vtk_to_numpy(s.GetOutput().GetPointData().GetArray("CurveSaliency")).reshape(h, w)
err = np.abs(direct - maps["CurveSaliency"]).max() / maps["CurveSaliency"].max()
print("max |direct - fourier| / max =", err)
assert err <= 1e-3
# ... and the numpy views of the first run kept its values: a re-run writes into its previous
# arrays only when nothing else holds them (the views do), else the two would be equal here.
assert err > 0, "the Fourier maps were overwritten by the re-run"
assert monocle.vtkMonocleSaliency.GetFourierInstructionSet() in ("AVX2", "baseline")
print("PYTHON OK")

# §2.2–2.3: the edge tracer on the same saliency, with clicks from Python.
s.SetVotingMethodToAutomatic()
tracer = monocle.vtkMonocleEdgeTracer()
tracer.SetInputConnection(s.GetOutputPort())
tracer.AddSeedPoint(300.0, 16.0)   # the saucer's rim (y up)
tracer.Update()
first = vtk_to_numpy(tracer.GetOutput(0).GetPoints().GetData()).copy()
assert first.shape[0] > 50, first.shape
middle = first[first.shape[0] // 2]
tracer.AddSeedPoint(middle[0] + 0.7, middle[1] - 0.6)  # another, coarse click on the same edge
tracer.AddSeedPoint(560.0, 390.0)  # nothing there
tracer.Update()
edges = tracer.GetOutput(0)
seed_edges = vtk_to_numpy(edges.GetFieldData().GetArray("SeedEdgeIds"))
print("seed -> edge", seed_edges, "refused", tracer.GetNumberOfRefusedSeeds())
assert seed_edges[0] >= 0 and seed_edges[0] == seed_edges[1], seed_edges
assert seed_edges[2] == -1 and tracer.GetNumberOfRefusedSeeds() == 1
points = vtk_to_numpy(edges.GetPoints().GetData())
assert np.array_equal(points[: first.shape[0]], first), "the same edge, bit for bit"
tangents = vtk_to_numpy(edges.GetPointData().GetArray("Tangent"))
assert np.allclose(np.linalg.norm(tangents, axis=1), 1.0, atol=1e-5)
print("TRACER OK")

# §3: NURBS curves of the traced edges, written as OBJ and JSON and read back.
import os  # noqa: E402
import tempfile  # noqa: E402

fit = monocle.vtkMonocleNurbsFit()
fit.SetInputConnection(tracer.GetOutputPort())
fit.SetTolerance(0.5)
fit.Update()
curves = fit.GetOutput(0)
assert curves.GetNumberOfCells() == edges.GetNumberOfCells()
max_error = vtk_to_numpy(curves.GetCellData().GetArray("MaxError"))
assert (max_error <= 0.5).all(), max_error
with tempfile.TemporaryDirectory() as folder:
    for name in ("curves.obj", "curves.json"):
        path = os.path.join(folder, name)
        assert (fit.WriteOBJ if name.endswith(".obj") else fit.WriteJSON)(path)
        reader = monocle.vtkMonocleNurbsReader()
        reader.SetFileName(path)
        reader.Update()
        back = vtk_to_numpy(reader.GetOutput().GetPoints().GetData())
        assert np.array_equal(back, vtk_to_numpy(curves.GetPoints().GetData())), name
print("NURBS OK")

# §4.1 from Python: a cylinder tilted 30 degrees out of the image plane, from its labelled limbs
# and rim (exact orthographic projection), through the NURBS fit
from vtkmodules.vtkCommonCore import vtkIntArray, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402

points, lines, label = vtkPoints(), vtkCellArray(), vtkIntArray()
label.SetName("Label")
e = math.radians(30)
for side in (1, -1):
    lines.InsertNextCell(201)
    for i in range(201):
        lines.InsertCellPoint(points.InsertNextPoint(50 + i / 2 * math.cos(e), 100 + 10 * side, 0))
    label.InsertNextValue(1)
lines.InsertNextCell(181)
for k in range(181):
    phi = 2 * math.pi * (k % 180) / 180
    lines.InsertCellPoint(points.InsertNextPoint(
        50 + 100 * math.cos(e) - 10 * math.sin(phi) * math.sin(e), 100 + 10 * math.cos(phi), 0))
label.InsertNextValue(2)
labelled = vtkPolyData()
labelled.SetPoints(points)
labelled.SetLines(lines)
labelled.GetCellData().AddArray(label)
fit = monocle.vtkMonocleNurbsFit()
fit.SetInputData(labelled)
fit.SetTolerance(0.05)
gc = monocle.vtkMonocleGeneralizedCylinder()
gc.SetInputConnection(fit.GetOutputPort(0))
gc.SetRingResolution(16)
gc.Update()
tilt = gc.GetOutput().GetFieldData().GetArray("Tilt").GetValue(0)
assert abs(tilt - 60.0) < 1.0, tilt
assert gc.GetOutput().GetNumberOfCells() == (gc.GetOutput().GetFieldData().GetArray(
    "Axis").GetNumberOfTuples() - 1) * 16 + 2 * 16
print("generalized cylinder tilt", tilt)

# the scene file from Python: reader → scene curves → fit → cylinder → glTF, as monocle-modeler
scene = monocle.vtkMonocleSceneReader()
scene.SetFileName(os.path.join(os.path.dirname(photo), "coffee.monocle.json"))
assert scene.GetNumberOfCurves() == 3 and scene.GetNumberOfTracedCurves() == 0
scene.Update()
drawn = scene.GetDrawnCurvesOutput()
assert drawn.GetNumberOfCells() == 3, drawn.GetNumberOfCells()
assert list(vtk_to_numpy(drawn.GetCellData().GetArray("Label"))) == [1, 1, 2]
assert scene.GetPhotoOutput().GetDimensions()[:2] == (600, 400)
fit = monocle.vtkMonocleNurbsFit()
assert scene.ConfigureNurbsFit(fit) and abs(fit.GetTolerance() - 0.2) < 1e-12
fit.SetInputConnection(scene.GetOutputPort(2))
gc = monocle.vtkMonocleGeneralizedCylinder()
assert scene.ConfigureGeneralizedCylinder(gc) and gc.GetCapping() and gc.GetMirrorBackTexture()
gc.SetInputConnection(fit.GetOutputPort(0))
gc.SetPhotoConnection(scene.GetOutputPort(0))
out = tempfile.mkdtemp()
gltf = monocle.vtkMonocleGLTFWriter()
gltf.SetInputConnection(gc.GetOutputPort())
gltf.SetTextureConnection(scene.GetOutputPort(0))
gltf.SetFileName(os.path.join(out, "cup.gltf"))
assert gltf.Write() == 1
import json  # noqa: E402
with open(os.path.join(out, "cup.gltf")) as f:
    assert json.load(f)["samplers"][0]["magFilter"] == 9729
bad = monocle.vtkMonocleSceneReader()
bad.SetFileName(os.path.join(out, "missing.monocle.json"))
bad.GetExecutive().SetGlobalWarningDisplay(0)
bad.Update()
assert bad.GetNumberOfCurves() == 0 and bad.GetPhotoOutput().GetNumberOfPoints() == 0
print("scene file: 3 curves, glTF written")

# §4.2 from Python: the bundled blox scene through the whole pipeline to symmetric surfaces
blox = monocle.vtkMonocleSceneReader()
blox.SetFileName(os.path.join(os.path.dirname(photo), "blox.monocle.json"))
assert blox.GetNumberOfSurfaces() == 3 and blox.GetNumberOfTracedCurves() == 3
saliency = monocle.vtkMonocleSaliency()
saliency.SetInputConnection(blox.GetOutputPort(0))
blox.ConfigureSaliency(saliency)
tracer = monocle.vtkMonocleEdgeTracer()
tracer.SetInputConnection(saliency.GetOutputPort())
tracer.SetSeedConnection(blox.GetOutputPort(1))
blox.ConfigureEdgeTracer(tracer)
joined = monocle.vtkMonocleSceneCurves()
joined.SetInputConnection(0, tracer.GetOutputPort(0))
joined.SetSeedConnection(blox.GetOutputPort(1))
joined.SetDrawnCurvesConnection(blox.GetOutputPort(2))
fit = monocle.vtkMonocleNurbsFit()
fit.SetInputConnection(joined.GetOutputPort())
symmetric = monocle.vtkMonocleSymmetricSurfaces()
symmetric.SetInputConnection(fit.GetOutputPort(0))
symmetric.SetPhotoConnection(blox.GetOutputPort(0))
assert blox.ConfigureSymmetricSurfaces(symmetric)
assert abs(symmetric.GetPlaneAngle() - 36.5) < 1e-12 and not symmetric.GetFlipDepth()
symmetric.Update()
model = symmetric.GetOutput()
mirrored = vtk_to_numpy(model.GetCellData().GetArray("Mirrored"))
assert model.GetNumberOfPolys() > 4 and mirrored.max() == 1 and mirrored.min() == 0
tc = vtk_to_numpy(model.GetPointData().GetTCoords())
assert tc.min() >= 0 and tc.max() <= 1
print("symmetric surfaces from the blox scene: %d triangles" % model.GetNumberOfPolys())

# The blox model seen from the photo's viewpoint (orthographic: drop z) must lie on the photo's
# edges: edges traced from five clicks of their own (not the scene's) against the outlines of the
# visible surfaces, RMS ≤ 1.5 px (§4.2's reprojection check on a real photo; realphotos.py).
import realphotos  # noqa: E402

rms, used, chains = realphotos.reprojection(
    os.path.join(os.path.dirname(photo), "blox.monocle.json"), symmetric.GetOutput(),
    ((108, 73), (125, 80), (125, 99), (141, 65), (148.5, 78)), 256)
assert used > 100 and rms <= 1.5, rms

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
