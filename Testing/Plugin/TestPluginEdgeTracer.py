"""pvbatch test: the Monocle plug-in's "Edge Tracer" traces clicks on a photo's saliency.

usage: pvbatch --force-offscreen-rendering TestPluginEdgeTracer.py PLUGIN.so PHOTO.png
"""
import math
import sys

from paraview import servermanager as sm
from paraview.simple import LoadPlugin, PNGSeriesReader

plugin, photo = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

pxm = sm.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
prototype = pxm.GetPrototypeProxy("filters", "MonocleEdgeTracer")
assert prototype is not None and prototype.GetXMLLabel() == "Edge Tracer"
for name in ("SeedPoints", "SearchRadius", "MinimumSaliency", "JunctionThreshold",
             "JunctionMinimumLambda2", "JunctionRadius", "MaximumLength", "Seeds",
             "BridgeLength", "BridgeAngle", "MinimumEdgeLength", "FollowCorners", "EndsAtClicks",
             "SeedClicks", "SeedClickCurveIds"):
    prop = prototype.GetProperty(name)
    assert prop is not None, name
    assert len(prop.GetDocumentation().GetDescription().strip()) > 20, "undocumented: " + name
# the seed clicks are the handles of ParaView's poly-line widget (three components a click)
groups = [prototype.GetPropertyGroup(i) for i in range(prototype.GetNumberOfPropertyGroups())]
widgets = [g for g in groups if g.GetPanelWidget() == "InteractivePolyLine"]
assert len(widgets) == 1, "no InteractivePolyLine widget on the Seed Clicks"
assert widgets[0].GetProperty("HandlePositions") is prototype.GetProperty("SeedClicks")
assert prototype.GetProperty("SeedClicks").GetNumberOfElementsPerCommand() == 3

reader = PNGSeriesReader(FileNames=[photo])
saliency = Saliency(Input=reader)  # noqa: F821 (defined by LoadPlugin)
tracer = EdgeTracer(Input=saliency)  # noqa: F821
# the saucer's outer rim near the bottom of the coffee photo (y up), a click far from anything,
# and one outside the image
tracer.SeedPoints = [300.0, 16.0, 560.0, 390.0, -50.0, 10.0]
tracer.UpdatePipeline()
edges = sm.Fetch(tracer, idx=0)
junctions = sm.Fetch(tracer, idx=1)
print("edges", edges.GetNumberOfCells(), "points", edges.GetNumberOfPoints(),
      "junctions", junctions.GetNumberOfPoints())
assert edges.GetNumberOfCells() >= 1
assert edges.GetNumberOfPoints() > 50, edges.GetNumberOfPoints()
for name in ("Tangent", "Saliency", "PixelIndex"):
    assert edges.GetPointData().GetArray(name) is not None, name
for name in ("SeedId", "CurveId", "Closed", "MeanSaliency", "StartJunction", "EndJunction"):
    assert edges.GetCellData().GetArray(name) is not None, name
seed_edges = edges.GetFieldData().GetArray("SeedEdgeIds")
assert seed_edges.GetValue(0) >= 0
refused = edges.GetFieldData().GetArray("RefusedSeedIds")
reasons = edges.GetFieldData().GetAbstractArray("RefusedSeedReasons")
assert refused.GetNumberOfTuples() >= 1, "the click outside the image was not refused"
assert "outside the image" in reasons.GetValue(refused.GetNumberOfTuples() - 1)
# the traced points lie near the clicked rim: within the saliency's search radius of y = 18
ys = [edges.GetPoint(i)[1] for i in range(edges.GetNumberOfPoints())]
print("y range of the traced points", min(ys), max(ys))
assert abs(min(ys) - 16.0) <= 8.0, "the edge is not the clicked one"
# crossing junctions where the rim goes on smoothly: the same click traces at least as much
points = edges.GetNumberOfPoints()
tracer.BridgeLength = 8.0
tracer.UpdatePipeline()
crossing = sm.Fetch(tracer, idx=0)
print("points with BridgeLength 8:", crossing.GetNumberOfPoints(), "(0:", points, ")")
assert crossing.GetNumberOfPoints() >= points
# the same rim as a seed click (x y z, as the widget sets it) of curve 9, after the Seed Points
# (here only the far one: a click on an edge already traced would share its edge and CurveId)
tracer.SeedPoints = [560.0, 390.0]
tracer.SeedClicks = [300.0, 16.0, 0.0]
tracer.SeedClickCurveIds = [9]
tracer.UpdatePipeline()
clicked = sm.Fetch(tracer, idx=0)
seed_edges = clicked.GetFieldData().GetArray("SeedEdgeIds")
assert seed_edges.GetNumberOfTuples() == 2, seed_edges.GetNumberOfTuples()
edge = int(seed_edges.GetValue(1))
assert edge >= 0, "the seed click traced nothing"
assert int(clicked.GetCellData().GetArray("CurveId").GetValue(edge)) == 9
ids = clicked.GetCell(edge).GetPointIds()
near = min(math.hypot(clicked.GetPoint(ids.GetId(k))[0] - 300.0,
                      clicked.GetPoint(ids.GetId(k))[1] - 16.0) for k in range(ids.GetNumberOfIds()))
print("seed click's edge: cell", edge, "distance to the click", near)
assert near <= 8.0
print("PLUGIN EDGE TRACER OK")
