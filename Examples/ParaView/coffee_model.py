"""Rebuilds the bundled coffee example in ParaView and saves a screenshot of the textured cup.

    pvpython coffee_model.py PLUGIN.so [SCENE.monocle.json] [SCREENSHOT.png]

In the GUI the same steps are: Tools → Manage Plugins → Load New… (libMonocle / Monocle.so),
then Sources → Monocle Scene Model on Examples/Data/coffee.monocle.json, and the photo as the
display's Texture (Properties → Miscellaneous → Texture). Also runs in Python Shell.
"""
import os
import sys

from paraview.simple import (CreateTexture, GetActiveViewOrCreate, LoadPlugin, Render,
                             SaveScreenshot, Show)

here = os.path.dirname(os.path.abspath(__file__))
plugin = sys.argv[1]
scene = sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "..", "Data", "coffee.monocle.json")
screenshot = sys.argv[3] if len(sys.argv) > 3 else "coffee-paraview.png"

LoadPlugin(plugin, remote=False, ns=globals())
model = MonocleSceneModel(FileName=scene)  # noqa: F821 (defined by LoadPlugin)
view = GetActiveViewOrCreate("RenderView")
view.OrientationAxesVisibility = 0
view.Background = [0.12, 0.12, 0.15]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
display = Show(model, view)
display.Texture = CreateTexture(os.path.join(os.path.dirname(scene), "coffee.png"))
display.Ambient = 0.35
display.Diffuse = 0.75
view.CameraParallelProjection = 1
view.ResetCamera()
camera = view.GetActiveCamera()
camera.Azimuth(35)
camera.Elevation(20)
camera.OrthogonalizeViewUp()
view.ResetCamera()
Render(view)
SaveScreenshot(screenshot, view, ImageResolution=[600, 400])
print("wrote", screenshot)
