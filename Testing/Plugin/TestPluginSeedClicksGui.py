"""GUI test of the Edge Tracer's own Seed Clicks (§2.2 coarse clicks placed on the photo), with
TestPluginSeedClicksGui.xml: this script (paraview --script) builds photo → Saliency → Edge Tracer
with no seeds at all, as a user makes it, and frames the photo; the recorded events press + under
the Seed Clicks table, type the click's position, show the poly-line widget, drag the click onto
the saucer's rim, Alt+Click a second click on the cup's rim, give the clicks CurveIds in the Seed
Click Curve Ids table and press Apply. When Apply sets the Seed Click Curve Ids, this script traces the clicks
and writes what it found to OUT, ending with SEED CLICKS GUI OK when every click landed where its
events put it (within 3 px: the events' rounding) and traced an edge within MAX_DISTANCE px of
it, with the CurveId given.
The event coordinates are relative to the view (0..1, y down): the camera set here puts the
photo point (300, 116) at the view's centre and shows 300 px of the photo's height, so points
straight above or below the centre do not depend on the window's size.

usage: paraview --dr --script=TestPluginSeedClicksGui.py --test-script=TestPluginSeedClicksGui.xml
       --exit, with MONOCLE_GUI_PLUGIN=PLUGIN.so, MONOCLE_GUI_PHOTO=coffee.png, MONOCLE_GUI_OUT=OUT
"""
import math
import os

from paraview import servermanager as sm
from paraview.simple import GetActiveViewOrCreate, LoadPlugin, Render, SetActiveSource, Show

MAX_DISTANCE = 3.0  # px between a click and the edge it traced
plugin, photo = os.environ["MONOCLE_GUI_PLUGIN"], os.environ["MONOCLE_GUI_PHOTO"]
out = os.environ["MONOCLE_GUI_OUT"]
LoadPlugin(plugin, remote=False, ns=globals())
reader = MonoclePhotoPNG(FileName=photo)  # noqa: F821 (defined by LoadPlugin)
view = GetActiveViewOrCreate("RenderView")
Show(reader, view)
view.InteractionMode = "2D"
view.OrientationAxesVisibility = 0
saliency = Saliency(Input=reader)  # noqa: F821
tracer = EdgeTracer(Input=saliency)  # noqa: F821 (no seeds: the events place them)
assert len(tracer.SeedClicks) == 0 and len(tracer.SeedPoints) == 0
SetActiveSource(tracer)
Render(view)  # the first render resets the camera: frame the photo after it
view.CameraPosition = [300.0, 116.0, 1000.0]
view.CameraFocalPoint = [300.0, 116.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 150.0
Render(view)
with open(out, "w") as f:
    f.write("set up\n")

# where the events put the clicks (the Alt+Click goes before the selected first click: the
# widget's order) and the CurveIds typed for them
expected = [(300.0, 205.0, 4), (300.0, 16.0, 7)]


def applied(caller, event):
    tracer.SMProxy.UpdateVTKObjects()  # Apply pushes the proxy right after setting it
    points = list(tracer.SeedClicks)
    curve_ids = list(tracer.SeedClickCurveIds)
    tracer.UpdatePipeline()
    edges = sm.Fetch(tracer, idx=0)
    lines = ["seed clicks %s, curve ids %s: %d edges, %d points" % (
        points, curve_ids, edges.GetNumberOfCells(), edges.GetNumberOfPoints())]
    ok = len(points) == 3 * len(expected) and curve_ids == [c for _, _, c in expected]
    seed_edges = edges.GetFieldData().GetArray("SeedEdgeIds")
    cell_curves = edges.GetCellData().GetArray("CurveId")
    for k, (x, y, curve) in enumerate(expected):
        if not ok:
            break
        px, py = points[3 * k], points[3 * k + 1]
        known = seed_edges is not None and k < seed_edges.GetNumberOfTuples()
        edge = int(seed_edges.GetValue(k)) if known else -1
        near = float("inf")
        got = None
        if edge >= 0:
            got = int(cell_curves.GetValue(edge))
            ids = edges.GetCell(edge).GetPointIds()
            for i in range(ids.GetNumberOfIds()):
                q = edges.GetPoint(ids.GetId(i))
                near = min(near, math.hypot(q[0] - px, q[1] - py))
        lines.append("seed click %d at (%.2f, %.2f), expected (%g, %g): edge %d of curve %s, "
                     "%.2f px from it" % (k, px, py, x, y, edge, got, near))
        ok = (ok and math.hypot(px - x, py - y) < 3.0 and edge >= 0 and near <= MAX_DISTANCE
              and got == curve)
    if ok:
        lines.append("SEED CLICKS GUI OK")
    with open(out, "a") as f:
        f.write("\n".join(lines) + "\n")


# Apply sets the panel's properties in its order: the curve ids come after the clicks
tracer.SMProxy.GetProperty("SeedClickCurveIds").AddObserver("ModifiedEvent", applied)
