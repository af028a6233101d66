"""pvpython check after Plugin.ClicksGui: the scene file the GUI saved (File > Save Data on
Monocle Clicks, TestPluginClicksGui.xml) reloads with the Monocle Scene Reader with the curves,
labels and pair given in the panel and the clicks where the recorded events put them.

usage: pvpython TestPluginClicksGuiScene.py PLUGIN.so SCENE.monocle.json
"""
import math
import sys

from paraview import servermanager as sm
from paraview.simple import LoadPlugin

plugin, scene = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
reader = MonocleSceneReader(FileName=scene)  # noqa: F821 (defined by LoadPlugin)
reader.UpdatePipeline()
seeds = sm.Fetch(reader, idx=1)
assert seeds.GetNumberOfPoints() == 2, seeds.GetNumberOfPoints()
arrays = {name: [int(seeds.GetPointData().GetArray(name).GetValue(i)) for i in range(2)]
          for name in ("CurveId", "Label", "PartId", "Partner")}
print("reloaded", arrays)
# typed into the panel: CurveIds 4 and 7, both SymmetricPair (3: "SymmetricPair" and "symmetric" in
# Curve Labels) of part 0, partners
assert arrays == {"CurveId": [4, 7], "Label": [3, 3], "PartId": [0, 0], "Partner": [7, 4]}, arrays
# the Alt+Click on the cup's rim (first in the widget's order) and the click dragged onto the
# saucer's rim, in the photo's frame (y up), to the events' rounding
for i, (x, y) in enumerate([(300.0, 205.0), (300.0, 16.0)]):
    q = seeds.GetPoint(i)
    print("click", i, q[:2])
    assert math.hypot(q[0] - x, q[1] - y) < 3.0, (i, q, (x, y))
print("CLICKS GUI SCENE OK")
