"""pvbatch test (run through Utilities/pvbatch.sh): a photo lines up with the scene frame
whichever reader opened it. The README's seed (300, 16) traces the saucer's rim, the same edge
within a pixel, on the photo of ParaView's GDAL raster reader (y down: Saliency flips it), of its
PNG Series Reader and of the plug-in's "Monocle Photo (PNG)" reader; and the launcher's Python is
the SDK's.

usage: pvbatch --force-offscreen-rendering TestPluginPhotoFrame.py PLUGIN.so PHOTO.png SDK_DIR
"""
import os
import sys

import paraview
from paraview import servermanager as sm
from paraview.simple import GDALRasterReader, LoadPlugin, OpenDataFile, PNGSeriesReader

plugin, photo, sdk = sys.argv[1:4]
here = os.path.realpath(paraview.__file__)
assert here.startswith(os.path.realpath(sdk) + os.sep), (here, sdk)
print("paraview module:", here)
LoadPlugin(plugin, remote=False, ns=globals())
pxm = sm.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
for name, label in (("MonoclePNGPhotoReader", "Monocle Photo (PNG)"),
                    ("MonocleJPEGPhotoReader", "Monocle Photo (JPEG)")):
    prototype = pxm.GetPrototypeProxy("sources", name)
    assert prototype is not None and prototype.GetXMLLabel() == label, name
    factory = prototype.GetHints().FindNestedElementByName("ReaderFactory")
    assert factory is not None and "right way up" in factory.GetAttribute("file_description")
monocle_reader = sm._getPyProxy(pxm.NewProxy("sources", "MonoclePNGPhotoReader"))
monocle_reader.FileName = photo
print("File > Open would use:", OpenDataFile(photo).GetXMLName())

bounds = {}
for name, reader in (("GDAL", GDALRasterReader(FileName=photo)),
                     ("PNG Series", PNGSeriesReader(FileNames=[photo])),
                     ("Monocle Photo", monocle_reader)):
    saliency = Saliency(Input=reader)  # noqa: F821 (defined by LoadPlugin)
    if name != "GDAL":
        saliency.PhotoArray = ["POINTS", "PNGImage"]
    tracer = EdgeTracer(Input=saliency)  # noqa: F821
    tracer.SeedPoints = [300, 16]
    tracer.UpdatePipeline()
    edge = sm.Fetch(tracer)
    assert edge.GetNumberOfPoints() > 100, (name, edge.GetNumberOfPoints())
    bounds[name] = edge.GetBounds()
    print("%-13s seed (300, 16): %d points, x %.1f..%.1f, y %.1f..%.1f" % (
        (name, edge.GetNumberOfPoints()) + edge.GetBounds()[:4]))
for name, b in bounds.items():
    for k in range(4):
        assert abs(b[k] - bounds["PNG Series"][k]) <= 1.0, (name, k, b, bounds["PNG Series"])
    assert b[3] < 200, (name, "the cup's rim (near the top), not the saucer's", b)
print("the same edge from all three readers")
