"""The scene of ETH-80's toy car for Python.Eth80Car and Rendering.Eth80Car, made at test time
from ../shared/data (ETH-80 may not be redistributed, and the curves below come from its object
mask, so neither the scene nor anything rendered from it is committed):

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
        Testing/Python/MakeEth80CarScene.py ../shared/data/eth80 OUTPUT_DIR

ETH-80's toy car car2 (a Porsche Boxster) seen from θ = 35° off the vertical. A person would draw
these curves with the widget's `w` (the 256-pixel photo's edges are too broken for one click per
curve); here they are drawn from the outline of ETH-80's own object mask, resampled every 4 px and
moved onto the CurveSaliency crest (within 2 px across the outline, offsets median-smoothed), and
from five points picked by eye along the near side's shoulder line. The model: the top (a quadric),
the front, and the near (left) side, mirrored into the far one. Pairs: the far side's top edge and
the near shoulder; the two front corners, whose image ends form a parallelogram. The plane angle
comes from the known camera tilt (vtkMonocleSymmetricSurfaces.PlaneAngleFromCameraPolarAngle).
The outline's indices below are those of VTK 9.1's contour of this mask.
"""
import hashlib
import json
import os
import sys

import numpy as np
import vtkmodules.all as vtk

import monocle
import realphotos


def make(data, out):
    """Writes OUT/eth80-car2-035-045.monocle.json from DATA (the eth80 folder); its path."""
    name = "car2-035-045"
    photo = os.path.join(data, name + ".png")

    # the mask's outline, y down, every 4 px of arc length
    reader = vtk.vtkPNGReader()
    reader.SetFileName(os.path.join(data, name + "-map.png"))
    red = vtk.vtkImageExtractComponents()
    red.SetInputConnection(reader.GetOutputPort())
    red.SetComponents(0)
    contour = vtk.vtkContourFilter()
    contour.SetInputConnection(red.GetOutputPort())
    contour.SetValue(0, 128)
    strips = vtk.vtkStripper()
    strips.SetInputConnection(contour.GetOutputPort())
    strips.Update()
    lines = strips.GetOutput()
    longest = max(range(lines.GetNumberOfCells()), key=lambda i: lines.GetCell(i).GetNumberOfPoints())
    cell = lines.GetCell(longest)
    xy = np.array([lines.GetPoint(cell.GetPointId(i))[:2] for i in range(cell.GetNumberOfPoints())])
    xy[:, 1] = 255 - xy[:, 1]
    arc = np.r_[0, np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))]
    t = np.arange(0, arc[-1], 4.0)
    outline = np.stack([np.interp(t, arc, xy[:, 0]), np.interp(t, arc, xy[:, 1])], 1)

    # onto the crest
    at, _ = realphotos.crest_sampler(photo, 2)

    n = len(outline)
    offsets, normals = [], []
    for i in range(n):
        d = outline[(i + 1) % n] - outline[i - 1]
        d /= np.linalg.norm(d)
        normal = np.array([-d[1], d[0]])
        steps = np.arange(-2.0, 2.0 + 1e-9, 0.25)
        offsets.append(steps[int(np.argmax([at(outline[i] + k * normal) for k in steps]))])
        normals.append(normal)
    offsets = np.array(offsets)
    smooth = [np.median(offsets[np.arange(i - 4, i + 5) % n]) for i in range(n)]
    snapped = [[round(float(c), 2) for c in outline[i] + smooth[i] * normals[i]] for i in range(n)]


    def piece(i, j, every=3):
        idx = list(range(i, j + 1)) if j >= i else list(range(i, n)) + list(range(0, j + 1))
        keep = idx[::every]
        if keep[-1] != idx[-1]:
            keep.append(idx[-1])
        return [snapped[k] for k in keep]


    def drawn(*points):
        return [[round(float(c), 2) for c in p] for p in points]


    far_rear, far_front, far_bottom, near_bottom, near_rear, rear_top = 56, 101, 108, 2, 43, 50
    FR, FRb, FLb, RT = (snapped[k] for k in (far_front, far_bottom, near_bottom, rear_top))
    FL = [round(FLb[0] - (FRb[0] - FR[0]), 2), round(FLb[1] - (FRb[1] - FR[1]), 2)]
    S = (69.4, 111.9)  # where the near shoulder line straightens
    s = np.subtract(FR, FL) / np.linalg.norm(np.subtract(FR, FL))
    across = np.array([-s[1], s[0]])
    split = min(range(far_rear, far_front), key=lambda k: abs((np.array(snapped[k]) - S) @ across))
    alpha = monocle.vtkMonocleSymmetricSurfaces.PlaneAngleFromCameraPolarAngle(s[0], s[1], 35.0)

    with open(photo, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    scene = {
        "format": "monocle-scene", "version": 1,
        "photo": {"path": os.path.abspath(photo), "width": 256, "height": 256,
                  "sha256": digest},
        "saliency": {"scale": 2, **realphotos.PAPER_SALIENCY}, "tracing": {"searchRadius": 3, **realphotos.PAPER_TRACING}, "fitting": {"tolerance": 0.3},
        "symmetry": {"planeAngle": round(alpha, 2), "flipDepth": False},
        "curves": [
            {"id": 0, "label": "symmetric", "partner": 1, "points": piece(split, far_front)},
            {"id": 1, "label": "symmetric", "partner": 0,
             "points": drawn(S, (100.0, 136.9), (128.8, 160.4), FL)},
            {"id": 2, "label": "symmetric", "partner": 3, "points": piece(far_front, far_bottom, 2)},
            {"id": 3, "label": "symmetric", "partner": 2,
             "points": drawn(FL, np.add(FL, FLb) / 2, FLb)},
            {"id": 4, "label": "surface", "points": drawn(FL, np.add(FL, FR) / 2, FR)},
            {"id": 5, "label": "surface", "points": piece(far_bottom, near_bottom)},
            {"id": 6, "label": "surface", "points": piece(near_bottom, near_rear)},
            {"id": 7, "label": "surface", "points": piece(near_rear, rear_top, 2)},
            {"id": 8, "label": "surface", "points": piece(rear_top, far_rear, 2)},
            {"id": 9, "label": "surface", "points": piece(far_rear, split, 2)},
            {"id": 10, "label": "surface",
             "points": drawn(RT, (49.0, 90.0), (55.0, 100.0), (62.0, 107.0), S)},
        ],
        "surfaces": [
            {"id": 0, "curves": [8, 9, 0, 4, 1, 10], "mirror": False, "model": "quadric"},  # top
            {"id": 1, "curves": [4, 2, 5, 3], "mirror": False},  # front
            {"id": 2, "curves": [1, 3, 6, 7, 10]},  # the near side, mirrored into the far one
        ],
    }
    path = os.path.join(out, "eth80-" + name + ".monocle.json")
    with open(path, "w") as f:
        json.dump(scene, f, indent=1)
        f.write("\n")
    print("wrote", path, "plane angle %.2f°" % alpha)
    return path


if __name__ == "__main__":
    make(sys.argv[1], sys.argv[2])
