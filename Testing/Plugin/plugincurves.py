"""The curves of the plug-in tests, as scripts of ParaView's Programmable Source (they run inside
it, with `self` the source), shared by the tests that build the same pipelines.

CYLINDER_SCRIPT: two generalized cylinders in exact orthographic projection, labelled (Label: 1
limb, 2 cross-section; PartId), part 1 continuing part 0 in the image (§4.1).
HOUSE_SCRIPT: a house's outline seen turned 35° and tilted 40°, every curve labelled a surface
curve (Label 4), its hidden corner where the photo would show it (§4.2).
"""

CYLINDER_SCRIPT = """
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

HOUSE_SCRIPT = """
import math
from vtkmodules.vtkCommonCore import vtkPoints, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkCellArray
out = self.GetPolyDataOutput()
yaw, pitch = math.radians(35), math.radians(40)
def camera(X, Y, Z):
    x = math.cos(yaw) * X + math.sin(yaw) * Z
    z1 = -math.sin(yaw) * X + math.cos(yaw) * Z
    y = math.cos(pitch) * Y - math.sin(pitch) * z1
    return (x + 150, y + 100)
profile = [(0, 0), (40, 0), (60, 40), (40, 80), (0, 80)]
R = [camera(30, *p) for p in profile]
L = [camera(-30, *p) for p in profile]
hidden = (L[0][0] + 0.6 * (L[1][0] - L[0][0]), L[0][1] + 0.6 * (L[1][1] - L[0][1]))
segments = [(R[k], R[(k + 1) % 5]) for k in range(5)] + [
    (hidden, L[1]), (L[1], L[2]), (L[2], L[3]), (R[1], L[1]), (R[2], L[2])]
points, lines, label = vtkPoints(), vtkCellArray(), vtkIntArray()
label.SetName("Label")
for a, b in segments:
    lines.InsertNextCell(21)
    for i in range(21):
        lines.InsertCellPoint(points.InsertNextPoint(
            a[0] + (b[0] - a[0]) * i / 20, a[1] + (b[1] - a[1]) * i / 20, 0))
    label.InsertNextValue(4)
out.SetPoints(points)
out.SetLines(lines)
out.GetCellData().AddArray(label)
"""
