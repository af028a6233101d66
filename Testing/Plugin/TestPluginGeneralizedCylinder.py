"""pvbatch test: "Generalized Cylinder" reconstructs a cylinder tilted 30 degrees out of the image
plane and a second part attached to it, from their labelled limb edges and rims (exact
orthographic projections built by a Programmable Source), through "NURBS Fit", with the photo
as the optional second input.

usage: pvbatch --force-offscreen-rendering TestPluginGeneralizedCylinder.py PLUGIN.so PHOTO.png
"""
import os
import sys

from paraview import servermanager as sm
from paraview.simple import LoadPlugin, PNGSeriesReader, ProgrammableSource

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plugincurves  # noqa: E402 (the shared curves, beside this script)

plugin, photo = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
pxm = sm.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
assert pxm.GetPrototypeProxy("filters", "MonocleGeneralizedCylinder").GetXMLLabel() == \
    "Generalized Cylinder"

curves = ProgrammableSource()
curves.OutputDataSetType = "vtkPolyData"
curves.Script = plugincurves.CYLINDER_SCRIPT
fit = NURBSFit(Input=curves)  # noqa: F821 (defined by LoadPlugin)
fit.Tolerance = 0.05
reader = PNGSeriesReader(FileNames=[photo])
cylinder = GeneralizedCylinder(Input=fit, Photo=reader)  # noqa: F821
cylinder.RingResolution = 24
cylinder.Attachments = [1, 0]  # part 1 attached to part 0
cylinder.UpdatePipeline()
surface = sm.Fetch(cylinder)
print("points", surface.GetNumberOfPoints(), "cells", surface.GetNumberOfCells())
assert surface.GetNumberOfCells() > 100
tilt = surface.GetFieldData().GetArray("Tilt").GetValue(0)
print("tilt", tilt)
assert abs(tilt - 60.0) < 1.0, tilt
assert surface.GetPointData().GetNormals() is not None
tcoords = surface.GetPointData().GetTCoords()
assert tcoords is not None
for p in range(surface.GetNumberOfPoints()):
    u, v = tcoords.GetTuple2(p)
    assert 0.0 <= u <= 1.0 and 0.0 <= v <= 1.0, (p, u, v)
assert surface.GetCellData().GetArray("PartId") is not None
# the attachment: part 1's first axis point at the depth of part 0's last
axis = surface.GetFieldData().GetArray("Axis")
owner = surface.GetFieldData().GetArray("AxisPartId")
ends = {}
for i in range(axis.GetNumberOfTuples()):
    ends.setdefault(owner.GetValue(i), [axis.GetComponent(i, 2), 0.0])[1] = axis.GetComponent(i, 2)
print("axis end depths", ends)
assert abs(ends[0][1]) > 20, ends
assert abs(ends[1][0] - ends[0][1]) < 0.5, ends
