"""§2.1 from Python: the `monocle` package's saliency with the system VTK (run with /usr/bin/python3).
The later stages have their own files: TestTracingPython.py (§2.2–3), TestCylinderPython.py
(§4.1 and the scene file), TestSymmetryPython.py (§4.2), TestPackagePython.py (the Python layer).

usage: TestSaliencyPython.py PHOTO.png
"""
import math
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkImagingCore import vtkImageDataStreamer  # noqa: F401 (next to vtkmodules)
from vtkmodules.vtkIOImage import vtkPNGReader

import monocle

photo = sys.argv[1]
assert monocle.__version__.count(".") == 2, monocle.__version__
s = monocle.vtkMonocleSaliency()
assert s.GetScale() == 2.5 and s.GetVotingMethod() == monocle.vtkMonocleSaliency.AUTOMATIC
s.SetScale(250.0)  # clamped to the documented range
assert s.GetScale() == 200.0, s.GetScale()
s.SetScale(4.0)
s.SetVotingMethodToFourier()

reader = vtkPNGReader()
reader.SetFileName(photo)
s.SetInputConnection(reader.GetOutputPort())
s.Update()
out = s.GetOutput()
w, h, _ = out.GetDimensions()
pd = out.GetPointData()
maps = {name: vtk_to_numpy(pd.GetArray(name)).reshape(h, w)
        for name in ("Lambda1", "Lambda2", "Orientation", "CurveSaliency", "JunctionSaliency")}
for name, m in maps.items():
    assert m.dtype == np.float32 and np.isfinite(m).all(), name
assert (maps["Lambda1"] >= maps["Lambda2"]).all() and (maps["Lambda2"] >= 0).all()
assert np.allclose(maps["CurveSaliency"], maps["Lambda1"] - maps["Lambda2"], atol=1e-5)
l1, l2 = maps["Lambda1"].astype(np.float64), maps["Lambda2"].astype(np.float64)
js = np.where(l1 + l2 > 0, l1 * l2 / np.maximum(l1 + l2, 1e-30) ** 2, 0.0)
assert np.allclose(maps["JunctionSaliency"], js, atol=1e-5)
assert maps["Orientation"].min() >= 0 and maps["Orientation"].max() < math.pi
assert maps["CurveSaliency"].max() > 0.8
print("tokens", s.GetNumberOfTokens(), "curve saliency max", maps["CurveSaliency"].max())

# Direct voting gives the same field.
s.SetVotingMethodToDirect()
s.Update()
direct = vtk_to_numpy(s.GetOutput().GetPointData().GetArray("CurveSaliency")).reshape(h, w)
err = np.abs(direct - maps["CurveSaliency"]).max() / maps["CurveSaliency"].max()
print("max |direct - fourier| / max =", err)
assert err <= 1e-3
# ... and the numpy views of the first run kept its values: a re-run writes into its previous
# arrays only when nothing else holds them (the views do), else the two would be equal here.
assert err > 0, "the Fourier maps were overwritten by the re-run"
assert monocle.vtkMonocleSaliency.GetFourierInstructionSet() in ("AVX2", "baseline")
print("PYTHON OK")
