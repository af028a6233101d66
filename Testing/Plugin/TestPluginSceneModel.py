"""pvbatch test: Examples/ParaView/coffee_model.py rebuilds the coffee example in ParaView
("Monocle Scene Model", textured by the photo) and its screenshot must match the baseline (strict
vtkImageDifference). --generate-baseline writes it instead (look at it before committing).
Failures raise: sys.exit inside pvbatch would end it before its OpenGL context is released.

usage: pvbatch TestPluginSceneModel.py PLUGIN.so SCENE BASELINE OUT.png
                [--generate-baseline | --changed-scene]

--changed-scene is the test's twin: the same scene with 6-sided rings (written beside OUT.png,
the photo by its absolute path) must NOT match the baseline, so that the comparison can fail.
"""
import json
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
changed = "--changed-scene" in sys.argv
if changed:
    with open(scene) as f:
        description = json.load(f)
    description["photo"]["path"] = os.path.join(os.path.dirname(os.path.abspath(scene)),
                                                description["photo"]["path"])
    description.setdefault("cylinders", {})["ringResolution"] = 6
    scene = os.path.splitext(out)[0] + ".monocle.json"
    with open(scene, "w") as f:
        json.dump(description, f)
if not generate and not os.path.exists(baseline):
    raise AssertionError("baseline missing: " + baseline)
example = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Examples",
                       "ParaView", "coffee_model.py")
sys.argv = [example, plugin, scene, baseline if generate else out]
runpy.run_path(example, run_name="__main__")
if generate:
    print("baseline written to", baseline)
elif changed:
    error = strict_error(out, baseline)
    print("changed scene's screenshot vs baseline: strict error %.1f (must exceed 10)" % error)
    assert error > 10, "a scene with 6-sided rings matched the baseline: the test cannot fail"
else:
    error = strict_error(out, baseline)
    print("ParaView screenshot vs baseline: strict error %.1f (max 10)" % error)
    assert error <= 10, error
