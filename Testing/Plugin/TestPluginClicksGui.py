"""GUI test of the paper's interaction (§2.2 coarse clicks, §4 labels), with
TestPluginClicksGui.xml: this script (paraview --script) builds photo → Saliency → Edge Tracer
with a "Monocle Clicks" source as its Seeds and frames the photo; the recorded events then show
the clicks' poly-line widget (the panel's "Show Spline"), drag the one click from (300, 116)
onto the saucer's rim, Alt+Click a second click on the cup's rim, group the clicks and label
them by name in the panel's tables, press Apply and save the scene with File > Save Data, as a user does. When
Apply sets the clicks' Points, this script traces them and writes what it found to OUT; the test
command checks it, then TestPluginClicksGuiScene.py reloads the saved scene.
The event coordinates are relative to the view (0..1, y down): the camera set here puts the
photo point (300, 116) at the view's centre and shows 300 px of the photo's height, so points
straight above or below the centre do not depend on the window's size.

usage: paraview --dr --script=TestPluginClicksGui.py --test-script=TestPluginClicksGui.xml
       --test-directory=OUTDIR --data-directory=DATADIR --exit, with MONOCLE_GUI_PLUGIN=PLUGIN.so,
       MONOCLE_GUI_PHOTO=DATADIR/coffee.png and MONOCLE_GUI_OUT=OUT
"""
import math
import os

from paraview import servermanager as sm
from paraview.simple import GetActiveViewOrCreate, LoadPlugin, Render, SetActiveSource, Show

plugin, photo = os.environ["MONOCLE_GUI_PLUGIN"], os.environ["MONOCLE_GUI_PHOTO"]
out = os.environ["MONOCLE_GUI_OUT"]
LoadPlugin(plugin, remote=False, ns=globals())
reader = MonoclePhotoPNG(FileName=photo)  # noqa: F821 (defined by LoadPlugin)
view = GetActiveViewOrCreate("RenderView")
Show(reader, view)
view.InteractionMode = "2D"
view.OrientationAxesVisibility = 0
clicks = MonocleClicks(Points=[300.0, 116.0, 0.0])  # noqa: F821 (the panel's "+")
saliency = Saliency(Input=reader)  # noqa: F821
tracer = EdgeTracer(Input=saliency, Seeds=clicks)  # noqa: F821
SetActiveSource(clicks)
Render(view)  # the first render resets the camera: frame the photo after it
view.CameraPosition = [300.0, 116.0, 1000.0]
view.CameraFocalPoint = [300.0, 116.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 150.0
Render(view)
with open(out, "w") as f:
    f.write("set up\n")

# where the events put the clicks: dragged onto the saucer's rim, Alt+Clicked on the cup's rim
# (placed before the selected first click: the widget's order)
expected = [(300.0, 205.0), (300.0, 16.0)]


def applied(caller, event):
    clicks.SMProxy.UpdateVTKObjects()  # Apply pushes the proxy right after setting it
    points = list(clicks.Points)
    tracer.UpdatePipeline()
    edges = sm.Fetch(tracer, idx=0)
    lines = ["points %s: %d edges, %d points" % (points, edges.GetNumberOfCells(),
                                                  edges.GetNumberOfPoints())]
    ok = len(points) == 3 * len(expected)
    seed_edges = edges.GetFieldData().GetArray("SeedEdgeIds")
    for k, (x, y) in enumerate(expected):
        if not ok:
            break
        px, py = points[3 * k], points[3 * k + 1]
        known = seed_edges is not None and k < seed_edges.GetNumberOfTuples()
        edge = int(seed_edges.GetValue(k)) if known else -1
        near = float("inf")
        if edge >= 0:
            ids = edges.GetCell(edge).GetPointIds()
            for i in range(ids.GetNumberOfIds()):
                q = edges.GetPoint(ids.GetId(i))
                near = min(near, math.hypot(q[0] - px, q[1] - py))
        lines.append("click %d at (%.2f, %.2f), expected (%g, %g): edge %d, %.2f px from it"
                     % (k, px, py, x, y, edge, near))
        # the click landed where the events put it (to a pixel or two of event rounding) and
        # traced an edge through it (within the tracer's search radius)
        ok = ok and math.hypot(px - x, py - y) < 3.0 and edge >= 0 and near <= 8.0
    if ok:
        lines.append("CLICKS GUI OK")
    with open(out, "a") as f:
        f.write("\n".join(lines) + "\n")


clicks.SMProxy.GetProperty("Points").AddObserver("ModifiedEvent", applied)
