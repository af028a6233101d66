"""Helpers of the tests on research photos (ETH-80, BSDS500), which may not be redistributed: they
are read from ../shared/data (MONOCLE_SHARED_DATA_DIR: the environment variable when set, else the
folder CMake passes) and the tests skip (exit 77) without them.
Nothing derived from them is committed: each test's scene is made at test time from the photo
(and its mask) by Make<Name>Scene.py, and the renderings are checked against the photo itself
and against each other, never against committed baselines.
"""
import json
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import monocle

SKIP = 77

# The paper's §2.1–2.3 settings as scene sections (Sobel tokens at 0.25/0.6, the voted tangents,
# every junction stops a curve): the scenes of real photos here were clicked for them; the
# library's defaults are the photo settings (Filters/Saliency/Core/Saliency.h, "Defaults").
PAPER_SALIENCY = {"lowThreshold": 0.25, "highThreshold": 0.6, "derivativeScale": 0.0,
                  "tokenTangentWeight": 0.0}
PAPER_TRACING = {"bridgeLength": 0.0}


def use_paper_saliency(saliency):
    """PAPER_SALIENCY on a vtkMonocleSaliency."""
    saliency.SetLowThreshold(PAPER_SALIENCY["lowThreshold"])
    saliency.SetHighThreshold(PAPER_SALIENCY["highThreshold"])
    saliency.SetDerivativeScale(PAPER_SALIENCY["derivativeScale"])
    saliency.SetTokenTangentWeight(PAPER_SALIENCY["tokenTangentWeight"])


def shared_dir(configured):
    """The shared data folder: the environment variable MONOCLE_SHARED_DATA_DIR when set and not
    empty (so one build runs with and without it), else `configured` (CMake's
    MONOCLE_SHARED_DATA_DIR, default ../shared/data). The same rule as Testing/Core/SharedData.h."""
    return os.environ.get("MONOCLE_SHARED_DATA_DIR") or configured


class Scene:
    """The scene `make(folder, work)` writes from the photo SHARED/<folder>/<photo> (the test is
    skipped when that photo or one of the other files `needs` of that folder is absent), and
    variants of it. The set is named `name` in the skip message (Utilities/run-tests.sh counts the
    skips by its wording, that of Testing/Core/SharedData.h)."""

    def __init__(self, make, shared, folder, photo, work, name, needs=()):
        self.photo = os.path.abspath(os.path.join(shared, folder, photo))
        for path in [self.photo] + [os.path.join(shared, folder, f) for f in needs]:
            if not os.path.isfile(path):
                print("skipped: the research photo set %s is absent (%s; it is read from "
                      "MONOCLE_SHARED_DATA_DIR, default ../shared/data, never committed)"
                      % (name, path))
                sys.exit(SKIP)
        self.work = work
        os.makedirs(work, exist_ok=True)
        self.path = make(os.path.dirname(self.photo), work)
        with open(self.path) as f:
            self.description = json.load(f)

    def variant(self, name, symmetry):
        """The scene with its symmetry group updated by `symmetry`, written as `name`."""
        copy = dict(self.description,
                    symmetry=dict(self.description.get("symmetry", {}), **symmetry))
        path = os.path.join(self.work, name)
        with open(path, "w") as f:
            json.dump(copy, f)
        return path


def render(scene, name, modeler, compare, mask=None):
    """Renderings of the model checked without baselines: the textured model from the photo's view
    shows the photo itself over the model (textured_matches_photo); the clay (untextured) model's
    footprint from the photo's view covers the object's mask, when the data set has one
    (intersection over union ≥ 0.95, the figure docs/FILTERS.md quotes); the turned clay view differs from the original one (the
    comparison can fail)."""
    shots = {}
    for look in ("textured", "clay"):
        for view in ("original", "orbit"):
            shots[look, view] = os.path.join(scene.work, "%s-%s-%s.png" % (name, look, view))
            subprocess.run([modeler, scene.path, "--screenshot", shots[look, view], "--view",
                            view, "--look", look, "--quiet"], check=True)
    compared = os.path.join(scene.work, "compared")  # the comparison writes its images there
    os.makedirs(compared, exist_ok=True)
    subprocess.run([compare, shots["clay", "orbit"], "--expect-mismatch", "-V",
                    shots["clay", "original"], "-T", compared], check=True)
    clay = read_png(shots["clay", "original"])
    footprint = np.abs(clay - clay[0, 0]).sum(2) > 0
    if mask is not None:
        m = read_png(mask)[:, :, 0] >= 128
        iou = (footprint & m).sum() / max((footprint | m).sum(), 1)
        print("%s: the clay model's footprint against the object mask: IoU %.3f" % (name, iou))
        assert iou >= 0.95, iou
    textured_matches_photo(scene, name, read_png(shots["textured", "original"]), footprint)


def crest_sampler(photo, scale):
    """The photo's CurveSaliency at scale `scale`, as a function of an image point (x right, y
    down; bilinear), and the photo's (width, height): for moving drawn curves onto the crest."""
    import vtkmodules.all as vtk

    reader = vtk.vtkImageReader2Factory.CreateImageReader2(photo)
    reader.SetFileName(photo)
    saliency = monocle.vtkMonocleSaliency()
    saliency.SetInputConnection(reader.GetOutputPort())
    saliency.SetScale(scale)
    use_paper_saliency(saliency)  # the scenes' own saliency
    saliency.Update()
    w, h = saliency.GetOutput().GetDimensions()[:2]
    crest = vtk_to_numpy(saliency.GetOutput().GetPointData().GetArray("CurveSaliency"))
    crest = crest.reshape(h, w)[::-1]

    def at(p):
        x0, y0 = int(p[0]), int(p[1])
        fx, fy = p[0] - x0, p[1] - y0
        return (crest[y0, x0] * (1 - fx) * (1 - fy) + crest[y0, x0 + 1] * fx * (1 - fy)
                + crest[y0 + 1, x0] * (1 - fx) * fy + crest[y0 + 1, x0 + 1] * fx * fy)

    return at, (w, h)


def surface_vertices(model):
    """vertices(surface_id, mirrored): the point ids of that (mirrored or visible) surface of a
    vtkMonocleSymmetricSurfaces output; with the points, as numpy arrays."""
    points = vtk_to_numpy(model.GetPoints().GetData())
    surface = vtk_to_numpy(model.GetCellData().GetArray("SurfaceId"))
    mirrored = vtk_to_numpy(model.GetCellData().GetArray("Mirrored"))
    cells = vtk_to_numpy(model.GetPolys().GetConnectivityArray()).reshape(-1, 3)

    def vertices(surface_id, mirror):
        return np.unique(cells[(surface == surface_id) & (mirrored == int(mirror))])

    return points, vertices


def read_png(path):
    import vtkmodules.all as vtk

    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h = image.GetDimensions()[:2]
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(float)


def textured_matches_photo(scene, name, textured, model):
    """The textured model seen from the photo's viewpoint, at the photo's size, must show the photo
    itself where the model is (each vertex textured from where the photo shows it): mean
    |difference| under 8 grey levels over the model's footprint `model` (eroded by 2 px), against
    about 0.6 × the photo's brightness where the dimmed photo shows instead."""
    import vtkmodules.all as vtk

    reader = vtk.vtkImageReader2Factory.CreateImageReader2(scene.photo)
    reader.SetFileName(scene.photo)
    reader.Update()
    image = reader.GetOutput()
    w, h = image.GetDimensions()[:2]
    photo = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(float)
    assert textured.shape == photo.shape, (textured.shape, photo.shape)
    inner = model.copy()
    for axis in (0, 1):
        for shift in (-2, -1, 1, 2):
            inner &= np.roll(model, shift, axis)
    difference = np.abs(textured - photo).mean(2)
    inside, outside = difference[inner].mean(), difference[~model].mean()
    print("%s textured from the photo's view: |rendering - photo| %.2f grey levels over the model "
          "(%d px), %.1f where the dimmed photo shows" % (name, inside, inner.sum(), outside))
    assert inner.sum() > 1000 and inside < 8 and outside > 3 * inside, (inside, outside)


def reprojection(scene_path, model, clicks, height):
    """§4.2's check on a real photo: edges traced from `clicks` (x, y down) of their own, with the
    scene's saliency, against the outlines of the visible (not mirrored) surfaces seen from the
    photo's viewpoint (orthographic: drop z). Traced points beyond the model's image extent are
    left out (an edge running on past the modelled part). Prints and returns the RMS distance
    (pixels), the number of traced points used and the number of traced chains."""
    reader = monocle.vtkMonocleSceneReader()
    reader.SetFileName(scene_path)
    saliency = monocle.vtkMonocleSaliency()
    saliency.SetInputConnection(reader.GetOutputPort(0))
    reader.ConfigureSaliency(saliency)
    tracer = monocle.vtkMonocleEdgeTracer()
    tracer.SetInputConnection(saliency.GetOutputPort())
    reader.ConfigureEdgeTracer(tracer)  # the scene's stops, as its own clicks were traced
    tracer.SetSearchRadius(3)
    for x, y in clicks:
        tracer.AddSeedPoint(x, height - 1 - y)
    tracer.Update()
    traced = tracer.GetOutput()
    cells = vtk_to_numpy(model.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    visible = cells[vtk_to_numpy(model.GetCellData().GetArray("Mirrored")) == 0]
    edges = np.sort(np.concatenate([visible[:, [0, 1]], visible[:, [1, 2]], visible[:, [2, 0]]]), 1)
    unique, count = np.unique(edges, axis=0, return_counts=True)
    outline = unique[count == 1]
    points = vtk_to_numpy(model.GetPoints().GetData())[:, :2]
    a, b = points[outline[:, 0]], points[outline[:, 1]]
    d = b - a
    used = points[np.unique(visible)]
    lo, hi = used.min(0) - 1, used.max(0) + 1
    distances = []
    for i in range(traced.GetNumberOfPoints()):
        p = np.array(traced.GetPoint(i)[:2])
        if np.any(p < lo) or np.any(p > hi):
            continue
        t = np.clip(((p - a) * d).sum(1) / np.maximum((d * d).sum(1), 1e-12), 0, 1)
        distances.append(np.sqrt((((a + t[:, None] * d) - p) ** 2).sum(1)).min())
    distances = np.array(distances)
    rms = float(np.sqrt(np.mean(distances ** 2))) if len(distances) else float("inf")
    print("reprojection: %d traced points on %d edges, RMS %.3f px, max %.3f px"
          % (len(distances), traced.GetNumberOfCells(), rms, distances.max(initial=0)))
    return rms, len(distances), traced.GetNumberOfCells()
