"""pvbatch test: Examples/ParaView/coffee_model.py rebuilds the coffee example in ParaView
("Monocle Scene Model", textured by the photo) and its screenshot must match the baseline (strict
vtkImageDifference). --generate-baseline writes it instead (look at it before committing).
Failures raise: sys.exit inside pvbatch would end it before its OpenGL context is released.

usage: pvbatch TestPluginSceneModel.py PLUGIN.so SCENE BASELINE OUT.png [--generate-baseline]
"""
import os
import runpy
import sys

from vtkmodules.vtkImagingCore import vtkImageDifference  # ParaView's VTK
from vtkmodules.vtkIOImage import vtkPNGReader


def strict_error(image, baseline):
    readers = []
    for name in (image, baseline):
        r = vtkPNGReader()
        r.SetFileName(name)
        r.Update()
        readers.append(r)
    assert readers[0].GetOutput().GetDimensions() == readers[1].GetOutput().GetDimensions()
    difference = vtkImageDifference()
    difference.SetInputConnection(readers[0].GetOutputPort())
    difference.SetImageConnection(readers[1].GetOutputPort())
    difference.SetThreshold(0)
    difference.AllowShiftOff()
    difference.AveragingOff()
    difference.Update()
    return difference.GetThresholdedError()


plugin, scene, baseline, out = sys.argv[1:5]
generate = "--generate-baseline" in sys.argv
if not generate and not os.path.exists(baseline):
    raise AssertionError("baseline missing: " + baseline)
example = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Examples",
                       "ParaView", "coffee_model.py")
sys.argv = [example, plugin, scene, baseline if generate else out]
runpy.run_path(example, run_name="__main__")
if generate:
    print("baseline written to", baseline)
else:
    error = strict_error(out, baseline)
    print("ParaView screenshot vs baseline: strict error %.1f (max 10)" % error)
    assert error <= 10, error
