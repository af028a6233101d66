"""pvbatch test: "Symmetric Surfaces" (§4.2) rebuilds a house-like prism — its right gable, its
hidden left gable (mirrored) and its front roof panel — from the exactly projected edges
(a Programmable Source), the symmetric pairs and surfaces given as filter properties as a
ParaView user would; and "Monocle Scene Reader" opens the bundled blox scene.

usage: pvbatch --force-offscreen-rendering TestPluginSymmetricSurfaces.py PLUGIN.so SCENE.json
"""
import os
import sys

from paraview import servermanager as sm
from paraview.simple import LoadPlugin, ProgrammableSource

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plugincurves  # noqa: E402 (the shared curves, beside this script)

plugin, scene = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
pxm = sm.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
assert pxm.GetPrototypeProxy("filters", "MonocleSymmetricSurfaces").GetXMLLabel() == \
    "Symmetric Surfaces"

curves = ProgrammableSource()
curves.OutputDataSetType = "vtkPolyData"
curves.Script = plugincurves.HOUSE_SCRIPT
fit = NURBSFit(Input=curves)  # noqa: F821 (defined by LoadPlugin)
fit.Tolerance = 0.01
symmetric = SymmetricSurfaces(Input=fit)  # noqa: F821
symmetric.SymmetricPairs = [0, 5, 1, 6, 2, 7]  # curve ids = cell indices here
symmetric.SurfaceCurves = [0, 0, 0, 1, 0, 2, 0, 3, 0, 4, 1, 1, 1, 8, 1, 6, 1, 9]
symmetric.PlaneAngle = 45
symmetric.UpdatePipeline()
surfaces = sm.Fetch(symmetric)
edges = sm.Fetch(symmetric, idx=1)
assert surfaces.GetNumberOfPolys() == 8, surfaces.GetNumberOfPolys()  # gable ×2 (3 each), roof 2
mirrored = surfaces.GetCellData().GetArray("Mirrored")
assert sorted(set(mirrored.GetValue(c) for c in range(surfaces.GetNumberOfCells()))) == [0, 1]
assert surfaces.GetPointData().GetArray("Normals") is not None
assert edges.GetNumberOfCells() >= 10
residual = surfaces.GetFieldData().GetArray("DirectionResidual").GetValue(0)
assert residual < 0.05, residual
print("symmetric surfaces: %d triangles, %d edges, direction residual %.4f degrees" %
      (surfaces.GetNumberOfPolys(), edges.GetNumberOfCells(), residual))

reader = MonocleSceneReader(FileName=scene)  # noqa: F821
reader.UpdatePipeline()
photo = sm.Fetch(reader, idx=0)
drawn = sm.Fetch(reader, idx=2)
seeds = sm.Fetch(reader, idx=1)
assert photo.GetDimensions()[:2] == (256, 256), photo.GetDimensions()
assert drawn.GetNumberOfCells() + seeds.GetNumberOfPoints() == 9
assert drawn.GetFieldData().GetArray("Surfaces").GetNumberOfTuples() == 12
print("scene reader: %d drawn curves, %d seeds" % (drawn.GetNumberOfCells(), seeds.GetNumberOfPoints()))
