"""pvbatch test: "Generalized Cylinder" reconstructs a cylinder tilted 30 degrees out of the image
plane and a second part attached to it, from their labelled limb edges and rims (exact
orthographic projections built by a Programmable Source), through "NURBS Fit", with the photo
as the optional second input.

usage: pvbatch --force-offscreen-rendering TestPluginGeneralizedCylinder.py PLUGIN.so PHOTO.png
"""
import sys

from paraview import servermanager as sm
from paraview.simple import LoadPlugin, PNGSeriesReader, ProgrammableSource

plugin, photo = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
pxm = sm.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
assert pxm.GetPrototypeProxy("filters", "MonocleGeneralizedCylinder").GetXMLLabel() == \
    "Generalized Cylinder"

curves = ProgrammableSource()
curves.OutputDataSetType = "vtkPolyData"
curves.Script = """
import math
from vtkmodules.vtkCommonCore import vtkPoints, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkCellArray
out = self.GetPolyDataOutput()
points, lines = vtkPoints(), vtkCellArray()
label, part = vtkIntArray(), vtkIntArray()
label.SetName("Label")
part.SetName("PartId")
def cylinder(pid, x0, y0, e, L, r):
    for side in (1, -1):
        lines.InsertNextCell(201)
        for i in range(201):
            lines.InsertCellPoint(points.InsertNextPoint(
                x0 + i / 200 * L * math.cos(e), y0 + side * r, 0))
        label.InsertNextValue(1)
        part.InsertNextValue(pid)
    lines.InsertNextCell(181)
    for k in range(181):
        phi = 2 * math.pi * (k % 180) / 180
        lines.InsertCellPoint(points.InsertNextPoint(
            x0 + L * math.cos(e) - r * math.sin(phi) * math.sin(e), y0 + r * math.cos(phi), 0))
    label.InsertNextValue(2)
    part.InsertNextValue(pid)
cylinder(0, 50.0, 100.0, math.radians(30), 100.0, 10.0)
# part 1 continues part 0 in the image from where it ends
cylinder(1, 52.0 + 100 * math.cos(math.radians(30)), 100.0, math.radians(45), 60.0, 5.0)
out.SetPoints(points)
out.SetLines(lines)
out.GetCellData().AddArray(label)
out.GetCellData().AddArray(part)
"""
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
