"""pvbatch test: the Monocle plug-in loads, shows "Saliency" with its documented properties, and
computes the five maps of a photo.

usage: pvbatch --force-offscreen-rendering TestPluginSaliency.py PLUGIN.so PHOTO.png
"""
import math
import sys

from paraview import servermanager as sm
from paraview.simple import LoadPlugin, OpenDataFile

plugin, photo = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

# The proxy is registered under the label "Saliency" in the "filters" group.
pxm = sm.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
prototype = pxm.GetPrototypeProxy("filters", "MonocleSaliency")
assert prototype is not None, "MonocleSaliency is not registered"
assert prototype.GetXMLLabel() == "Saliency", prototype.GetXMLLabel()
hints = prototype.GetHints()
menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
assert menu is not None and menu.GetAttribute("category") == "Monocle", "not in the Monocle menu"
for name in ("Scale", "LowThreshold", "HighThreshold", "AngularExponent", "VotingMethod",
             "NumberOfThreads", "MaximumNumberOfPixels", "SelectInputScalars"):
    prop = prototype.GetProperty(name)
    assert prop is not None, name
    doc = prop.GetDocumentation()
    assert doc is not None and len(doc.GetDescription().strip()) > 20, "undocumented: " + name


def check(reader, cells, array=None):
    """Runs Saliency on `reader`'s photo and checks the five maps; returns CurveSaliency."""
    saliency = Saliency(Input=reader)  # noqa: F821 (defined by LoadPlugin)
    if array:
        saliency.PhotoArray = array
    saliency.Scale = 4.0
    saliency.VotingMethod = "Fourier"
    saliency.UpdatePipeline()
    data = sm.Fetch(saliency)
    reader.UpdatePipeline()
    source = sm.Fetch(reader)
    print(reader.GetXMLName(), "->", data.GetClassName(), data.GetExtent())
    assert data.GetExtent() == source.GetExtent(), (data.GetExtent(), source.GetExtent())
    attributes = data.GetCellData() if cells else data.GetPointData()
    count = data.GetNumberOfCells() if cells else data.GetNumberOfPoints()
    arrays = {}
    for name in ("Lambda1", "Lambda2", "Orientation", "CurveSaliency", "JunctionSaliency"):
        a = attributes.GetArray(name)
        assert a is not None, "missing array " + name
        assert a.GetNumberOfTuples() == count, name
        arrays[name] = a
        print(" ", name, "range", a.GetRange())
    assert attributes.GetScalars().GetName() == "CurveSaliency"
    lo, hi = arrays["Orientation"].GetRange()
    assert 0.0 <= lo and hi < math.pi, (lo, hi)
    assert arrays["JunctionSaliency"].GetRange()[1] <= 0.25 + 1e-6
    assert arrays["CurveSaliency"].GetRange()[1] > 0.5, "no salient curve found in the photo"
    for i in range(0, count, 997):
        l1, l2 = arrays["Lambda1"].GetValue(i), arrays["Lambda2"].GetValue(i)
        assert l1 >= l2 >= 0.0, (i, l1, l2)
        assert abs(arrays["CurveSaliency"].GetValue(i) - (l1 - l2)) <= 1e-5 * max(1.0, l1)

    # Direct voting gives the same field.
    fourier = [arrays["CurveSaliency"].GetValue(i) for i in range(0, count, 7)]
    saliency.VotingMethod = "Direct"
    saliency.UpdatePipeline()
    direct = sm.Fetch(saliency)
    direct = (direct.GetCellData() if cells else direct.GetPointData()).GetArray("CurveSaliency")
    top = arrays["CurveSaliency"].GetRange()[1]
    worst = max(abs(direct.GetValue(i * 7) - v) for i, v in enumerate(fourier))
    print("  max |direct - fourier| / max =", worst / top)
    assert worst <= 1e-3 * top
    return fourier


# VTK's PNG reader: one point per pixel.
points = check(PNGSeriesReader(FileNames=[photo]), cells=False,  # noqa: F821
               array=["POINTS", "PNGImage"])
# File > Open in ParaView uses the GDAL raster reader: one cell per pixel. No PhotoArray set:
# the filter takes the active scalars.
gdal = OpenDataFile(photo)
assert gdal.GetXMLName() == "GDALRasterReader", gdal.GetXMLName()
cells = check(gdal, cells=True)
assert len(points) == len(cells)
print("PLUGIN OK")
