"""pvbatch test: "NURBS Fit" fits the traced edges of a photo within tolerance, and the
"Monocle NURBS Reader" reads NURBS curves from JSON.

usage: pvbatch --force-offscreen-rendering TestPluginNurbsFit.py PLUGIN.so PHOTO.png OUTDIR
"""
import os
import sys

from paraview import servermanager as sm
from paraview.simple import LoadPlugin, PNGSeriesReader

plugin, photo, outdir = sys.argv[1], sys.argv[2], sys.argv[3]
LoadPlugin(plugin, remote=False, ns=globals())
pxm = sm.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
assert pxm.GetPrototypeProxy("filters", "MonocleNurbsFit").GetXMLLabel() == "NURBS Fit"
assert pxm.GetPrototypeProxy("sources", "MonocleNurbsReader") is not None

reader = PNGSeriesReader(FileNames=[photo])
saliency = Saliency(Input=reader)  # noqa: F821 (defined by LoadPlugin)
tracer = EdgeTracer(Input=saliency)  # noqa: F821
tracer.SeedPoints = [300.0, 16.0, 290.0, 381.0, 290.0, 297.0]
fit = NURBSFit(Input=tracer)  # noqa: F821
fit.Tolerance = 0.5
fit.UpdatePipeline()
curves = sm.Fetch(fit, idx=0)
polygons = sm.Fetch(fit, idx=1)
edges = sm.Fetch(tracer, idx=0)
print("curves", curves.GetNumberOfCells(), "polygons", polygons.GetNumberOfCells())
assert curves.GetNumberOfCells() == edges.GetNumberOfCells() == polygons.GetNumberOfCells()
errors = curves.GetCellData().GetArray("MaxError")
for c in range(curves.GetNumberOfCells()):
    assert errors.GetValue(c) <= 0.5, (c, errors.GetValue(c))
for name in ("Order", "NumberOfControlPoints", "PolygonControlPoints", "RmsError", "Closed",
             "KnotOffset", "ControlPointOffset", "SeedId"):
    assert curves.GetCellData().GetArray(name) is not None, name
for name in ("Knots", "Weights", "ControlPoints"):
    assert curves.GetFieldData().GetArray(name) is not None, name

# the reader reads a JSON file of NURBS curves: a quarter circle (rational, exact) and a line
import json  # noqa: E402

os.makedirs(outdir, exist_ok=True)
path = os.path.join(outdir, "plugin-curves.json")
w = 0.5 ** 0.5
with open(path, "w") as f:
    json.dump({"format": "monocle-nurbs", "version": 1, "curves": [
        {"order": 3, "dimension": 2, "closed": False, "knots": [0, 0, 0, 1, 1, 1],
         "controlPoints": [[1, 0], [1, 1], [0, 1]], "weights": [1, w, 1]},
        {"order": 2, "dimension": 2, "closed": False, "knots": [0, 0, 1, 1],
         "controlPoints": [[0, 0], [5, 5]]}]}, f)
back = MonocleNURBSReader(FileName=path)  # noqa: F821
back.SamplesPerSpan = 8
back.UpdatePipeline()
read = sm.Fetch(back, idx=0)
assert read.GetNumberOfCells() == 2, read.GetNumberOfCells()
quarter = read.GetCell(0)
for k in range(quarter.GetNumberOfPoints()):
    x, y, _ = read.GetPoint(quarter.GetPointId(k))
    assert abs((x * x + y * y) ** 0.5 - 1.0) < 1e-12, (x, y)

# the writer proxy writes the fitted curves; the reader reads them back
written = os.path.join(outdir, "plugin-fit.json")
writer = sm._getPyProxy(pxm.NewProxy("writers", "MonocleNurbsWriter"))
writer.Input = fit
writer.FileName = written
writer.UpdatePipeline()
# and File > Save Data finds it for a .json name
from paraview.simple import CreateWriter  # noqa: E402

assert CreateWriter(os.path.join(outdir, "by-extension.json"), fit).GetXMLName() == "MonocleNurbsWriter"
assert os.path.exists(written), written
again = MonocleNURBSReader(FileName=written)  # noqa: F821
again.UpdatePipeline()
assert sm.Fetch(again, idx=0).GetNumberOfCells() == curves.GetNumberOfCells()
print("PLUGIN NURBS OK")
