"""§4.1 from Python: a generalized cylinder from labelled curves, and the scene file through the
reader, the fit and the cylinder to glTF, as monocle-modeler does.

usage: TestCylinderPython.py PHOTO.png   (the scenes are read beside it)
"""
import math
import os
import sys
import tempfile

from vtkmodules.util.numpy_support import vtk_to_numpy

import monocle

photo = sys.argv[1]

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
import json  # noqa: E402,F811
with open(os.path.join(out, "cup.gltf")) as f:
    assert json.load(f)["samplers"][0]["magFilter"] == 9729
bad = monocle.vtkMonocleSceneReader()
bad.SetFileName(os.path.join(out, "missing.monocle.json"))
bad.GetExecutive().SetGlobalWarningDisplay(0)
bad.Update()
assert bad.GetNumberOfCurves() == 0 and bad.GetPhotoOutput().GetNumberOfPoints() == 0
print("scene file: 3 curves, glTF written")
