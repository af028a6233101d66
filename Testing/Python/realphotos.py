"""Helpers of the tests on research photos (ETH-80, BSDS500), which may not be redistributed: they
are read from ../shared/data (MONOCLE_SHARED_DATA_DIR), the tests skip (exit 77) without them, and
their rendered baselines show the bare shape (monocle-modeler --look clay), never the pixels; the
texture is checked against the photo itself instead (textured_matches_photo).
"""
import json
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import monocle

SKIP = 77


class Scene:
    """A committed scene whose photo lives in SHARED/<folder>: copied into `work` with the photo's
    absolute path (skips the test when the photo is absent)."""

    def __init__(self, scene, shared, folder, work):
        with open(scene) as f:
            self.description = json.load(f)
        name = os.path.basename(self.description["photo"]["path"])
        self.photo = os.path.abspath(os.path.join(shared, folder, name))
        if not os.path.exists(self.photo):
            print("skipped: %s is absent (research data are read from ../shared/data, never "
                  "committed)" % self.photo)
            sys.exit(SKIP)
        self.work = work
        os.makedirs(work, exist_ok=True)
        self.path = self.variant(os.path.basename(scene), {})

    def variant(self, name, symmetry):
        """The scene with its symmetry group updated by `symmetry`, written as `name`."""
        copy = dict(self.description, photo=dict(self.description["photo"], path=self.photo),
                    symmetry=dict(self.description.get("symmetry", {}), **symmetry))
        path = os.path.join(self.work, name)
        with open(path, "w") as f:
            json.dump(copy, f)
        return path


def render(scene, name, modeler, compare, baselines, size):
    """Clay screenshots from the photo's view and turned, against Baseline/NAME-VIEW.png; the
    turned one must not match the original's baseline (the comparison can fail)."""
    shots = {}
    for view in ("original", "orbit"):
        shots[view] = os.path.join(scene.work, "%s-%s.png" % (name, view))
        subprocess.run([modeler, scene.path, "--screenshot", shots[view], "--view", view,
                        "--look", "clay", "--size", size, "--quiet"], check=True)
        subprocess.run([compare, shots[view], "-V",
                        os.path.join(baselines, "%s-%s.png" % (name, view)), "-T", scene.work],
                       check=True)
    subprocess.run([compare, shots["orbit"], "--expect-mismatch", "-V",
                    os.path.join(baselines, "%s-original.png" % name), "-T", scene.work],
                   check=True)
    print("clay renderings match their baselines")
    textured_matches_photo(scene, name, modeler)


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


def textured_matches_photo(scene, name, modeler):
    """The textured model seen from the photo's viewpoint, at the photo's size, must show the photo
    itself where the model is (each vertex textured from where the photo shows it; no baseline of
    the photo's pixels needed): mean |difference| under 8 grey levels over the model's footprint
    (the clay rendering's, eroded by 2 px), against about 0.6 × the photo's brightness where the
    dimmed photo shows instead."""
    import vtkmodules.all as vtk

    shots = {}
    for look in ("textured", "clay"):
        shots[look] = os.path.join(scene.work, "%s-original-%s-photo-size.png" % (name, look))
        subprocess.run([modeler, scene.path, "--screenshot", shots[look], "--view", "original",
                        "--look", look, "--quiet"], check=True)
    textured, clay = read_png(shots["textured"]), read_png(shots["clay"])
    reader = vtk.vtkImageReader2Factory.CreateImageReader2(scene.photo)
    reader.SetFileName(scene.photo)
    reader.Update()
    image = reader.GetOutput()
    w, h = image.GetDimensions()[:2]
    photo = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(float)
    assert textured.shape == photo.shape, (textured.shape, photo.shape)
    model = np.abs(clay - clay[0, 0]).sum(2) > 0  # the clay model's footprint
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
