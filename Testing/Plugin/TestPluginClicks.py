"""pvpython test of the paper's interaction inside ParaView (§2.2 coarse clicks, §4 labels):
seeds placed and moved on the photo by mouse events in a render view, through ParaView's own
poly-line widget exactly as the GUI sets it up for "Monocle Clicks" (panel_widget
"InteractivePolyLine"), trace edges through the clicks; the clicks grouped, labelled and paired
are saved as a scene file, which reloads with the same curves and labels; labelled by name on
a base scene, the saved scene keeps the base scene's drawn curves.

usage: pvpython --force-offscreen-rendering TestPluginClicks.py PLUGIN.so PHOTO.png OUTDIR
"""
import math
import os
import sys

from paraview import servermanager as sm
from paraview.simple import (CreateRenderView, LoadPlugin, OutputPort, Render, ResetCamera,
                             SaveData, Show)

plugin, photo, outdir = sys.argv[1], sys.argv[2], sys.argv[3]
LoadPlugin(plugin, remote=False, ns=globals())
pxm = sm.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()

# the public names, documented
prototype = pxm.GetPrototypeProxy("sources", "MonocleSceneClicks")
assert prototype is not None and prototype.GetXMLLabel() == "Monocle Clicks"
for name in ("Points", "ClickCurveIds", "Curves", "Attachments", "BaseScene"):
    prop = prototype.GetProperty(name)
    assert prop is not None, name
    assert len(prop.GetDocumentation().GetDescription().strip()) > 20, "undocumented: " + name
group = [prototype.GetPropertyGroup(i) for i in range(prototype.GetNumberOfPropertyGroups())]
widget_groups = [g for g in group if g.GetPanelWidget() == "InteractivePolyLine"]
assert len(widget_groups) == 1, "no InteractivePolyLine widget on the clicks"
assert widget_groups[0].GetProperty("HandlePositions") is prototype.GetProperty("Points")
writer_prototype = pxm.GetPrototypeProxy("writers", "MonocleSceneWriter")
assert writer_prototype is not None
assert writer_prototype.GetProperty("PhotoFileName") is not None

reader = MonoclePhotoPNG(FileName=photo)  # noqa: F821 (defined by LoadPlugin)
clicks = MonocleClicks()  # noqa: F821
saliency = Saliency(Input=reader)  # noqa: F821
tracer = EdgeTracer(Input=saliency, Seeds=clicks)  # noqa: F821

# the photo in a 2-D render view, as a user sees it
view = CreateRenderView()
view.ViewSize = [900, 600]
view.OrientationAxesVisibility = 0
view.InteractionMode = "2D"
Show(reader, view)
ResetCamera(view)
Render(view)

# ParaView's widget for the property group, set up as pqSplinePropertyWidget does (POLYLINE
# mode): a PolyLineWidgetRepresentation proxy whose HandlePositions mirror "Points", added to
# the view's hidden representations, enabled and visible.
start = [150.0, 100.0, 0.0]  # a click put down somewhere on the photo (the panel's "+")
widget = pxm.NewProxy("representations", "PolyLineWidgetRepresentation")
sm.vtkSMPropertyHelper(widget, "HandlePositions").Set(start, 3)
widget.UpdateVTKObjects()
sm.vtkSMPropertyHelper(view.SMProxy, "HiddenRepresentations").Add(widget)
view.SMProxy.UpdateVTKObjects()
sm.vtkSMPropertyHelper(widget, "Enabled").Set(1)
sm.vtkSMPropertyHelper(widget, "Visibility").Set(1)
widget.UpdateVTKObjects()
Render(view)

rv = view.GetClientSideObject()
renderer = rv.GetRenderer()
iren = rv.GetInteractor()
assert iren is not None, "the render view has no interactor"


def display(x, y):
    renderer.SetWorldPoint(x, y, 0.0, 1.0)
    renderer.WorldToDisplay()
    d = renderer.GetDisplayPoint()
    return int(round(d[0])), int(round(d[1]))


def event(name, x, y, alt=0):
    px, py = display(x, y)
    iren.SetEventInformation(px, py, 0, 0)
    iren.SetAltKey(alt)
    iren.InvokeEvent(name)


def handles():
    widget.UpdatePropertyInformation()
    info = sm.vtkSMPropertyHelper(widget, "HandlePositionsInfo")
    return [info.GetAsDouble(i) for i in range(info.GetNumberOfElements())]


# move: press on the click's handle, drag it onto the saucer's outer rim, release
rim = (300.0, 16.0)
event("MouseMoveEvent", *start[:2])
event("LeftButtonPressEvent", *start[:2])
for t in (0.25, 0.5, 0.75, 1.0):
    event("MouseMoveEvent", start[0] + t * (rim[0] - start[0]), start[1] + t * (rim[1] - start[1]))
event("LeftButtonReleaseEvent", *rim)
Render(view)
moved = handles()
print("after the drag:", moved)
assert len(moved) == 3, moved
assert math.hypot(moved[0] - rim[0], moved[1] - rim[1]) < 2.0, "the drag did not move the click"

# place: Alt+Click adds a click beyond the selected end click (the new one is then selected,
# and being first it is extended before itself: the widget's order is the reverse of the
# clicking) — the cup's left side, twice (one curve of two clicks), then its right side
placed = [(191.0, 200.0), (183.0, 246.0), (395.0, 218.0)]
for p in placed:
    event("MouseMoveEvent", *p, alt=1)
    event("LeftButtonPressEvent", *p, alt=1)
    event("LeftButtonReleaseEvent", *p, alt=1)
    Render(view)
positions = handles()
print("after the Alt+Clicks:", positions)
assert len(positions) == 3 * 4, positions
clicked = [positions[3 * k:3 * k + 2] for k in range(4)]
expected = list(reversed(placed)) + [rim]
for k, p in enumerate(expected):
    assert math.hypot(clicked[k][0] - p[0], clicked[k][1] - p[1]) < 2.0, (k, p, clicked[k])

# Apply: the widget's handles become the source's Points (what the panel's Apply does)
clicks.Points = positions
# grouping and labels from the panel: clicks 1 and 2 (the left side) are one curve; the cup's
# two sides are a symmetric pair (§4.2), the saucer's rim a cross-section of part 0 attached to
# part 1
curve_of_click = [2, 1, 1, 0]
clicks.ClickCurveIds = curve_of_click
clicks.Curves = [0, 2, 0, -1,  1, 3, 1, 2,  2, 3, 1, 1]
clicks.Attachments = [0, 1]
tracer.EndsAtClicks = 0
tracer.UpdatePipeline()
edges = sm.Fetch(tracer, idx=0)
print("edges", edges.GetNumberOfCells(), "points", edges.GetNumberOfPoints())
curve_ids = edges.GetCellData().GetArray("CurveId")


def distance_to_curve(curve, x, y):
    best = float("inf")
    for c in range(edges.GetNumberOfCells()):
        if int(curve_ids.GetValue(c)) != curve:
            continue
        ids = edges.GetCell(c).GetPointIds()
        for k in range(ids.GetNumberOfIds()):
            q = edges.GetPoint(ids.GetId(k))
            best = min(best, math.hypot(q[0] - x, q[1] - y))
    return best


for k, curve in enumerate(curve_of_click):
    d = distance_to_curve(curve, *clicked[k])
    print("click", k, clicked[k], "curve", curve, "distance to its edge", d)
    assert d <= 8.0, "click %d gives no edge of curve %d through it" % (k, curve)
# the moved click traced the saucer's rim (the README's seed), not the start position's edge
ys = [edges.GetPoint(edges.GetCell(c).GetPointIds().GetId(k))[1]
      for c in range(edges.GetNumberOfCells()) if int(curve_ids.GetValue(c)) == 0
      for k in range(edges.GetCell(c).GetNumberOfPoints())]
assert ys and abs(min(ys) - 16.0) <= 8.0, ys[:5]
assert distance_to_curve(0, *start[:2]) > 20.0

# the scene file: File > Save Data with the Monocle scene writer
scene = os.path.join(outdir, "clicks.monocle.json")
if os.path.exists(scene):
    os.remove(scene)
factory = sm.vtkSMProxyManager.GetProxyManager().GetWriterFactory()
print("writers offered for the clicks:", factory.GetSupportedFileTypes(clicks.SMProxy, 0))
chosen = factory.CreateWriter(scene, clicks.SMProxy, 0)
print("Save Data picks", chosen.GetXMLName() if chosen else None)
assert chosen is not None and chosen.GetXMLName() == "MonocleSceneWriter"
chosen.UnRegister(None)
SaveData(scene, clicks, PhotoFileName=os.path.relpath(photo))  # relative to the working dir
assert os.path.exists(scene), "no scene file written"
back = MonocleSceneReader(FileName=scene)  # noqa: F821
back.UpdatePipeline()
seeds = sm.Fetch(back, idx=1)
assert seeds.GetNumberOfPoints() == 4, seeds.GetNumberOfPoints()
arrays = {name: [int(seeds.GetPointData().GetArray(name).GetValue(i)) for i in range(4)]
          for name in ("CurveId", "Label", "PartId", "Partner")}
print("reloaded", arrays)
# the reader gives the curves in CurveId order, each curve's clicks in click order
assert arrays == {"CurveId": [0, 1, 1, 2], "Label": [2, 3, 3, 3], "PartId": [0, 1, 1, 1],
                  "Partner": [-1, 2, 2, 1]}, arrays
order = sorted(range(4), key=lambda k: (curve_of_click[k], k))
for i, k in enumerate(order):
    q = seeds.GetPoint(i)
    assert math.hypot(q[0] - clicked[k][0], q[1] - clicked[k][1]) < 1e-9, (i, q, clicked[k])
attachments = seeds.GetFieldData().GetArray("Attachments")
assert attachments is not None and attachments.GetNumberOfTuples() == 1
assert tuple(int(v) for v in attachments.GetTuple(0)) == (0, 1)

# labels by name in the panel's Curve Labels, on a base scene with drawn curves (coffee: curves
# 0 and 1 limbs, 2 a closed cross-section, all drawn): the saved scene keeps the drawn curves,
# relabelled where a row names them
base_file = os.path.join(os.path.dirname(photo), "coffee.monocle.json")
base = MonocleSceneReader(FileName=base_file)  # noqa: F821
edited = MonocleClicks(BaseScene=OutputPort(base, 1), Points=[300.0, 16.0, 0.0],  # noqa: F821
                       ClickCurveIds=[5])
edited.CurveLabels = ["5", "CrossSection", "1", "-1", "0", "symmetric", "0", "1",
                      "1", "SymmetricPair", "0", "0"]
kept = os.path.join(outdir, "clicks-drawn.monocle.json")
if os.path.exists(kept):
    os.remove(kept)
SaveData(kept, edited, PhotoFileName=photo)
assert os.path.exists(kept), "no scene file written from the base scene"
again = MonocleSceneReader(FileName=kept)  # noqa: F821
again.UpdatePipeline()
drawn = sm.Fetch(again, idx=2)
original = sm.Fetch(base, idx=2)
cells = {name: [int(drawn.GetCellData().GetArray(name).GetValue(i))
                for i in range(drawn.GetNumberOfCells())]
         for name in ("CurveId", "Label", "Partner")}
print("drawn curves kept", cells)
assert cells == {"CurveId": [0, 1, 2], "Label": [3, 3, 2], "Partner": [1, 0, -1]}, cells
assert drawn.GetNumberOfPoints() == original.GetNumberOfPoints() > 0
for i in range(drawn.GetNumberOfPoints()):
    a, b = drawn.GetPoint(i), original.GetPoint(i)
    assert math.hypot(a[0] - b[0], a[1] - b[1]) < 1e-9, (i, a, b)
seeds = sm.Fetch(again, idx=1)
assert seeds.GetNumberOfPoints() == 1
assert int(seeds.GetPointData().GetArray("Label").GetValue(0)) == 2  # CrossSection
# an unknown label name is refused with an error naming it: no output
edited.CurveLabels = ["5", "Crosssection", "1", "-1"]
edited.UpdatePipeline()
assert sm.Fetch(edited).GetNumberOfPoints() == 0, "an unknown label name was accepted"
print("PLUGIN CLICKS OK")
