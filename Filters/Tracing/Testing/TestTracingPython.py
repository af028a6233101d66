"""§2.2–2.3 and §3 from Python: the edge tracer on the saliency of the bundled photo, clicks from
Python, and NURBS curves of the traced edges written as OBJ and JSON and read back.

usage: TestTracingPython.py PHOTO.png
"""
import os
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

import monocle

photo = sys.argv[1]

reader = vtkPNGReader()
reader.SetFileName(photo)
s = monocle.vtkMonocleSaliency()
s.SetScale(4.0)
s.SetInputConnection(reader.GetOutputPort())

# §2.2–2.3: the edge tracer on the same saliency, with clicks from Python.
s.SetVotingMethodToAutomatic()
tracer = monocle.vtkMonocleEdgeTracer()
tracer.SetInputConnection(s.GetOutputPort())
tracer.AddSeedPoint(300.0, 16.0)   # the saucer's rim (y up)
tracer.Update()
first = vtk_to_numpy(tracer.GetOutput(0).GetPoints().GetData()).copy()
assert first.shape[0] > 50, first.shape
middle = first[first.shape[0] // 2]
tracer.AddSeedPoint(middle[0] + 0.7, middle[1] - 0.6)  # another, coarse click on the same edge
tracer.AddSeedPoint(560.0, 390.0)  # nothing there
tracer.Update()
edges = tracer.GetOutput(0)
seed_edges = vtk_to_numpy(edges.GetFieldData().GetArray("SeedEdgeIds"))
print("seed -> edge", seed_edges, "refused", tracer.GetNumberOfRefusedSeeds())
assert seed_edges[0] >= 0 and seed_edges[0] == seed_edges[1], seed_edges
assert seed_edges[2] == -1 and tracer.GetNumberOfRefusedSeeds() == 1
points = vtk_to_numpy(edges.GetPoints().GetData())
assert np.array_equal(points[: first.shape[0]], first), "the same edge, bit for bit"
tangents = vtk_to_numpy(edges.GetPointData().GetArray("Tangent"))
assert np.allclose(np.linalg.norm(tangents, axis=1), 1.0, atol=1e-5)
print("TRACER OK")

# §3: NURBS curves of the traced edges, written as OBJ and JSON and read back.

fit = monocle.vtkMonocleNurbsFit()
fit.SetInputConnection(tracer.GetOutputPort())
fit.SetTolerance(0.5)
fit.Update()
curves = fit.GetOutput(0)
assert curves.GetNumberOfCells() == edges.GetNumberOfCells()
max_error = vtk_to_numpy(curves.GetCellData().GetArray("MaxError"))
assert (max_error <= 0.5).all(), max_error
with tempfile.TemporaryDirectory() as folder:
    for name in ("curves.obj", "curves.json"):
        path = os.path.join(folder, name)
        assert (fit.WriteOBJ if name.endswith(".obj") else fit.WriteJSON)(path)
        reader = monocle.vtkMonocleNurbsReader()
        reader.SetFileName(path)
        reader.Update()
        back = vtk_to_numpy(reader.GetOutput().GetPoints().GetData())
        assert np.array_equal(back, vtk_to_numpy(curves.GetPoints().GetData())), name
print("NURBS OK")
