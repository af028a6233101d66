"""§4.2 from Python: the bundled blox scene through the whole pipeline to symmetric surfaces, and
the model reprojected onto edges traced from clicks of its own.

usage: TestSymmetryPython.py PHOTO.png   (the scenes are read beside it)
"""
import os
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy

import monocle

photo = sys.argv[1]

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
# visible surfaces, RMS ≤ 0.58 px (§4.2's reprojection check on a real photo; realphotos.py).
import realphotos  # noqa: E402

rms, used, chains = realphotos.reprojection(
    os.path.join(os.path.dirname(photo), "blox.monocle.json"), symmetric.GetOutput(),
    ((108, 73), (125, 80), (125, 99), (141, 65), (148.5, 78)), 256)
print("blox reprojection: %d traced points, RMS %.3f px" % (used, rms))
assert used > 100 and rms <= 0.58, rms  # quoted in docs/FILTERS.md and the README: 0.58 px
