"""pvbatch test: with the plug-in loaded, Save Data as .obj still uses ParaView's OBJ writer (the
Scene Model written and read back: the same triangles and bounds), and the NURBS curves of NURBS
Fit are saved as .nurbs (free-form OBJ) by the Monocle NURBS writer and read back by File > Open.

usage: pvbatch --force-offscreen-rendering TestPluginObjWriter.py PLUGIN.so SCENE PHOTO OUTDIR
"""
import os
import sys

from paraview import servermanager as sm
from paraview.simple import CreateWriter, LoadPlugin, OpenDataFile, PNGSeriesReader

plugin, scene, photo, outdir = sys.argv[1:5]
os.makedirs(outdir, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())

model = MonocleSceneModel(FileName=scene)  # noqa: F821 (defined by LoadPlugin)
model.UpdatePipeline()
data = sm.Fetch(model)
assert data.GetNumberOfPolys() > 100, data.GetNumberOfPolys()
path = os.path.join(outdir, "scene-model.obj")
if os.path.exists(path):
    os.remove(path)
writer = CreateWriter(path, model)
print(".obj writer for the Scene Model:", writer.GetXMLName())
assert writer.GetXMLName() != "MonocleNurbsWriter", writer.GetXMLName()
writer.UpdatePipeline()
assert os.path.getsize(path) > 1000, path
back = OpenDataFile(path)
print(".obj reader:", back.GetXMLName())
back.UpdatePipeline()
read = sm.Fetch(back)
print("written %d triangles, read back %d; bounds %s / %s" % (
    data.GetNumberOfPolys(), read.GetNumberOfPolys(), data.GetBounds(), read.GetBounds()))
assert read.GetNumberOfPolys() == data.GetNumberOfPolys()
for a, b in zip(data.GetBounds(), read.GetBounds()):
    assert abs(a - b) <= 1e-4 * max(1.0, abs(a)), (data.GetBounds(), read.GetBounds())

saliency = Saliency(Input=PNGSeriesReader(FileNames=[photo]))  # noqa: F821
saliency.PhotoArray = ["POINTS", "PNGImage"]
tracer = EdgeTracer(Input=saliency)  # noqa: F821
tracer.SeedPoints = [300, 16, 290, 381]
fit = NURBSFit(Input=tracer)  # noqa: F821
fit.UpdatePipeline()
curves = sm.Fetch(fit).GetNumberOfCells()
assert curves == 2, curves
assert CreateWriter(os.path.join(outdir, "fit.obj"), fit).GetXMLName() != "MonocleNurbsWriter"
nurbs = os.path.join(outdir, "fit.nurbs")
writer = CreateWriter(nurbs, fit)
assert writer.GetXMLName() == "MonocleNurbsWriter", writer.GetXMLName()
writer.UpdatePipeline()
assert open(nurbs).read().count("curv ") == 2, "not free-form OBJ curves"
back = OpenDataFile(nurbs)
assert back.GetXMLName() == "MonocleNurbsReader", back.GetXMLName()
back.UpdatePipeline()
assert sm.Fetch(back).GetNumberOfCells() == 2
print("OBJ WRITER OK")
