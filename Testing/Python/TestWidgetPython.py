# SPDX-License-Identifier: BSD-3-Clause
"""vtkMonocleTraceRepresentation from Python: the widget's model of a session (preview, accept,
select, label, pair, undo, redo, save, curves) as a script would drive it; with --interactor
(needs X: ctest's Python.WidgetInteractor, under xvfb-run), the same first steps through a real
vtkRenderWindowInteractor and vtkMonocleTraceWidget: pointer moves, clicks and keys as events
(SetEventInformation + InvokeEvent), each checked on the scene the widget edits.

    python3 TestWidgetPython.py COFFEE.png WORKDIR [--interactor]
"""
import json
import os
import sys

import monocle
import realphotos  # the paper's settings (PAPER_SALIENCY, use_paper_saliency)
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOImage import vtkPNGReader

photo, work = sys.argv[1:3]
interactor = "--interactor" in sys.argv[3:]
os.makedirs(work, exist_ok=True)
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def paper_saliency(reader):
    """The photo's saliency with the paper's §2.1 settings (Sobel tokens at 0.25/0.6, the voted
    tangents), for which the clicks here were chosen (with the defaults, the photo settings, the
    cup's rim outline is one curve, and the clicks on its sides and top trace it three times)."""
    saliency = monocle.vtkMonocleSaliency()
    saliency.SetInputConnection(reader.GetOutputPort())
    realphotos.use_paper_saliency(saliency)
    saliency.Update()
    return saliency


def use_paper_settings(rep):
    """The new scene records the paper's saliency and stops (so that it rebuilds what the widget
    shows), and the widget traces with the paper's stops."""
    settings = json.loads(rep.GetSceneJSON())
    settings["saliency"] = dict(settings.get("saliency", {}), **realphotos.PAPER_SALIENCY)
    settings["tracing"] = dict(settings.get("tracing", {}), **realphotos.PAPER_TRACING)
    check(rep.SetSceneJSON(json.dumps(settings)) == 1, "the paper's settings in the scene")


def run_interactor():
    """The widget in an offscreen window, driven by interactor events only."""
    from vtkmodules.vtkCommonCore import vtkCommand
    from vtkmodules.vtkRenderingCore import (vtkImageActor, vtkRenderer, vtkRenderWindow,
                                             vtkRenderWindowInteractor)
    import vtkmodules.vtkInteractionStyle  # noqa: F401 (the interactor's default style)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the render window's factory)

    reader = vtkPNGReader()
    reader.SetFileName(photo)
    saliency = paper_saliency(reader)
    width, height = 600, 400
    renderer = vtkRenderer()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    image = vtkImageActor()
    image.GetMapper().SetInputConnection(reader.GetOutputPort())
    renderer.AddActor(image)
    camera = renderer.GetActiveCamera()  # one display pixel per photo pixel
    camera.ParallelProjectionOn()
    camera.SetFocalPoint(0.5 * (width - 1), 0.5 * (height - 1), 0)
    camera.SetPosition(0.5 * (width - 1), 0.5 * (height - 1), 1000)
    camera.SetParallelScale(0.5 * height)
    renderer.ResetCameraClippingRange()
    iren = vtkRenderWindowInteractor()
    iren.SetRenderWindow(window)
    iren.Initialize()
    rep = monocle.vtkMonocleTraceRepresentation()
    rep.SetSaliency(saliency.GetOutput())
    scene = os.path.join(work, "interactor.monocle.json")
    check(rep.NewScene(photo, scene) == 1, "a new scene for the photo")
    use_paper_settings(rep)
    widget = monocle.vtkMonocleTraceWidget()
    widget.SetInteractor(iren)
    widget.SetDefaultRenderer(renderer)
    widget.SetRepresentation(rep)
    widget.On()
    edits = []
    widget.AddObserver(vtkCommand.EndInteractionEvent, lambda *_: edits.append(1))
    window.Render()

    def display(x, y_down):  # photo pixel (y down) -> display position
        renderer.SetWorldPoint(x, (height - 1) - y_down, 0, 1)
        renderer.WorldToDisplay()
        d = renderer.GetDisplayPoint()
        return int(round(d[0])), int(round(d[1]))

    def move(x, y, shift=0):
        iren.SetEventInformation(x, y, 0, shift)
        iren.InvokeEvent(vtkCommand.MouseMoveEvent)

    def click(x, y, shift=0):
        move(x, y, shift)
        iren.InvokeEvent(vtkCommand.LeftButtonPressEvent)
        iren.InvokeEvent(vtkCommand.LeftButtonReleaseEvent)

    def key(sym):
        x, y = iren.GetEventPosition()
        iren.SetEventInformation(x, y, 0, 0, sym[0] if len(sym) == 1 else "\0", 1, sym)
        iren.InvokeEvent(vtkCommand.KeyPressEvent)
        iren.InvokeEvent(vtkCommand.CharEvent)
        iren.InvokeEvent(vtkCommand.KeyReleaseEvent)

    # a pointer move previews the edge (nothing added yet); a click adds it
    move(*display(183, 150))
    check(rep.GetPreviewPolyData().GetNumberOfPoints() >= 20 and rep.GetNumberOfCurves() == 0,
          f"a pointer move previews the cup's left side: {rep.GetStatusText()}")
    for x, y in ((183, 150), (400, 150), (291, 14)):
        click(*display(x, y))
    check(rep.GetNumberOfCurves() == 3 and len(edits) == 3,
          f"three clicks, three curves, three edits ({rep.GetNumberOfCurves()}, {len(edits)})")
    # click the first curve, shift-click the second, key l: two limbs
    curves = vtkPolyData()
    rep.GetCurves(curves)

    def on_curve(index):
        ids = curves.GetCell(index).GetPointIds()
        p = curves.GetPoint(ids.GetId(ids.GetNumberOfIds() // 2))
        return display(p[0], (height - 1) - p[1])

    click(*on_curve(0))
    click(*on_curve(1), shift=1)
    check(rep.GetNumberOfSelectedCurves() == 2, "a click and a shift-click select two curves")
    key("l")
    labels = [c.get("label", "unlabelled") for c in json.loads(rep.GetSceneJSON())["curves"]]
    check(labels == ["limb", "limb", "unlabelled"], f"key l labels them limb: {labels}")
    key("z")
    labels = [c.get("label", "unlabelled") for c in json.loads(rep.GetSceneJSON())["curves"]]
    check("limb" not in labels, f"key z undoes the labels: {labels}")
    key("y")
    labels = [c.get("label", "unlabelled") for c in json.loads(rep.GetSceneJSON())["curves"]]
    check(labels == ["limb", "limb", "unlabelled"], f"key y redoes them: {labels}")
    click(*on_curve(2))
    key("c")
    check(json.loads(rep.GetSceneJSON())["curves"][2].get("label") == "cross-section",
          "a click on the rim and key c: a cross-section")
    check(len(edits) == 7, f"3 adds, 2 labels, an undo and a redo: {len(edits)} edits")
    # a pointer move far from any edge previews nothing, and a click there adds nothing
    click(*display(5, 5))
    check(rep.GetNumberOfCurves() == 3 and "No edge" in rep.GetStatusText(),
          f"a click on plain wood adds nothing: {rep.GetStatusText()}")
    check(rep.SaveScene(scene) == 1, "the interactor's scene saves")
    try:
        model, _ = monocle.reconstruct(scene)
        check(model.GetNumberOfPolys() > 0,
              f"… and reconstructs ({model.GetNumberOfPolys()} polygons)")
    except monocle.MonocleError as e:
        check(False, f"the interactor's scene reconstructs: {e}")
    widget.Off()


if interactor:
    run_interactor()
    print(f"{len(failures)} failure(s)")
    sys.exit(1 if failures else 0)


check(hasattr(monocle, "vtkMonocleTraceWidget"), "monocle exports the widget")
reader = vtkPNGReader()
reader.SetFileName(photo)
saliency = paper_saliency(reader)
rep = monocle.vtkMonocleTraceRepresentation()
rep.SetSaliency(saliency.GetOutput())
scene = os.path.join(work, "session.monocle.json")
check(rep.NewScene(photo, scene) == 1, "a new scene for the photo")
use_paper_settings(rep)

# the cup's two sides and its rim (image frame, y up: 399 - y of the photo)
ids = []
for x, y in ((183, 150), (400, 150), (291, 14)):
    check(rep.Preview(x, 399 - y) == 1, f"an edge under ({x}, {y}): {rep.GetStatusText()}")
    check(rep.AcceptPreview() == 1, "accepted")
    ids.append(rep.GetSelectedCurveId(0))
check(ids == [0, 1, 2], "curve ids 0, 1, 2")
check(rep.Preview(183, 249) == 1 and rep.AcceptPreview() == 0, "the same edge twice is refused")
check("already" in rep.GetStatusText(), "… and the status says it is a curve already")
rep.SelectCurve(0)
rep.SelectCurve(1, True)
check(rep.LabelSelection(1) == 1, "two limb edges")
check(rep.PairSelection() == 1, "then a symmetric pair (the pair replaces the limb label)")
check(rep.Undo() == 1, "undo the pair")
rep.SelectCurve(2)
check(rep.LabelSelection(2) == 1, "the rim is a cross-section")
check(rep.LabelSelection(9) == 0 and "not a curve label" in rep.GetStatusText(),
      "label 9 is refused with a reason")
check(rep.SaveScene(scene) == 1, "saved")
with open(scene) as f:
    saved = json.load(f)
check([c["label"] for c in saved["curves"]] == ["limb", "limb", "cross-section"],
      "the saved labels")
check(all("seed" in c for c in saved["curves"]), "the curves are saved as the person's clicks")
curves = vtkPolyData()
rep.GetCurves(curves)
labels = curves.GetCellData().GetArray("Label")
check(curves.GetNumberOfCells() == 3 and [int(labels.GetValue(i)) for i in range(3)] == [1, 1, 2],
      "GetCurves: three labelled polylines")
check(curves.GetFieldData().GetAbstractArray("SceneJSON") is not None, "… with the scene")
# drawing a curve point by point (the fallback where an edge is too weak to trace)
check(rep.BeginDrawing() == 1 and rep.GetDrawing() == 1, "drawing begins")
check(rep.EndDrawing(False) == 0 and rep.GetDrawing() == 1,
      "a curve of no point is refused and the drawing goes on")
for x, y in ((40, 40), (60, 45), (80, 41), (95, 60)):
    rep.AddDrawnPoint(x, y)
check(rep.RemoveLastDrawnPoint() == 1 and rep.GetNumberOfDrawnPoints() == 3, "the last point removed")
check(rep.EndDrawing(True) == 1 and rep.GetDrawing() == 0, "a closed drawn curve added")
check(rep.GetNumberOfCurves() == 4 and rep.GetSelectedCurveId(0) == 3, "it is curve 3, selected")
drawn = json.loads(rep.GetSceneJSON())["curves"][3]
check(drawn.get("closed") is True and drawn["points"][0] == [40.0, 359.0],
      "saved as a closed drawn curve, y down in the scene frame")
check(rep.Undo() == 1 and rep.GetNumberOfCurves() == 3, "one undo removes the drawn curve")
# a further click of the selected traced curve (Ctrl+click): one curve of two clicks, "seeds"
rep.SelectCurve(2)
rep.SelectCurve(1, True)
check(rep.AddClickToSelection(293, 399 - 14) == 0, "a further click needs one curve selected")
rep.SelectCurve(2)
# Ctrl held: the preview is the selected curve with one more click at the pointer
rep.SetExtendingPreview(True)
check(rep.Preview(293, 399 - 14) == 1 and rep.GetStatusText().startswith("Ctrl+click: curve 2 with 2 clicks"),
      f"the Ctrl preview: {rep.GetStatusText()}")
rep.SetExtendingPreview(False)
check(rep.Preview(293, 399 - 14) == 1 and "click to add it" in rep.GetStatusText(),
      f"without Ctrl, the one-click preview again: {rep.GetStatusText()}")
check(rep.AddClickToSelection(293, 399 - 14) == 1, f"a second click of the rim: {rep.GetStatusText()}")
rim = json.loads(rep.GetSceneJSON())["curves"][2]
check("seed" not in rim and rim.get("seeds") == [[291.0, 14.0], [293.0, 14.0]],
      "saved as the curve's two clicks, in order")
curves = vtkPolyData()
rep.GetCurves(curves)
check(curves.GetNumberOfCells() == 3, "still three curves (the rim once)")
check(rep.Undo() == 1 and "seed" in json.loads(rep.GetSceneJSON())["curves"][2],
      "undo takes the click off")
# a side surface (§4.2, parallel to the symmetry plane: key b) — saved as "model": "parallel"
rep.SelectCurve(2)
check(rep.SideSurfaceFromSelection() == 1 and rep.GetStatusText().startswith("Side "),
      f"a side surface: {rep.GetStatusText()}")
check(json.loads(rep.GetSceneJSON())["surfaces"][0].get("model") == "parallel",
      "saved as a parallel surface")
check(rep.Undo() == 1 and "surfaces" not in json.loads(rep.GetSceneJSON()), "undone")
# the saved scene reconstructs: monocle.reconstruct runs the same pipeline on it
try:
    model, texture = monocle.reconstruct(scene)
    check(model.GetNumberOfPolys() > 0, f"the session's scene reconstructs ({model.GetNumberOfPolys()} polygons)")
except monocle.MonocleError as e:
    check(False, f"the session's scene reconstructs: {e}")
print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
