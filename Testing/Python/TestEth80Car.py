"""§4.2 on a real photo of a toy car: ETH-80's car2 (a Porsche Boxster) seen from a known viewpoint,
θ = 35° off the vertical, modelled by the scene MakeEth80CarScene.py makes in WORK_DIR from the
photo and its mask. ETH-80 may not be redistributed: the photo is read from ../shared/data, the
test is skipped (exit 77) without it, and nothing derived from it is committed (realphotos.py).

    TestEth80Car.py numbers SHARED_DATA_DIR WORK_DIR
    TestEth80Car.py render SHARED_DATA_DIR WORK_DIR MODELER COMPARE

numbers: the model from the original view reprojects onto edges traced from eight clicks of their
own (RMS ≤ 1.5 px, the issue's bound); and against what is known of the scene: the plane angle
is the one the camera's tilt gives, the symmetry plane comes out vertical, the top level, the
sides vertical, and the width over the length that of the real car (a Boxster 986 is 4315 mm
long and 1780 mm wide: 0.4125) — while the other (Necker-reversed) depth interpretation is none
of these. render (realphotos.render): the textured model from the photo's view shows the photo
itself over the model, the clay model's footprint covers ETH-80's object mask, and the turned view
differs from the original.
"""
import os
import sys

import numpy as np

import monocle
import realphotos

import MakeEth80CarScene  # noqa: E402

mode, shared, work = sys.argv[1:4]
shared = realphotos.shared_dir(shared)
scene = realphotos.Scene(MakeEth80CarScene.make, shared, "eth80", "car2-035-045.png", work,
                         "ETH-80", needs=["car2-035-045-map.png"])
description = scene.description
if mode == "render":
    realphotos.render(scene, "Eth80Car", *sys.argv[4:6],
                      mask=os.path.join(shared, "eth80", "car2-035-045-map.png"))
    sys.exit(0)

THETA = np.radians(35.0)  # ETH-80's polar angle of this view
UP = np.array([0, np.sin(THETA), np.cos(THETA)])  # the vertical, in the image frame (z to the viewer)
BOXSTER_WIDTH_OVER_LENGTH = 1780.0 / 4315.0


def measure(model):
    field = model.GetFieldData()
    s = np.array([field.GetArray("SymmetryDirection").GetValue(i) for i in range(2)])
    alpha = np.radians(field.GetArray("PlaneAngle").GetValue(0))
    normal = np.r_[np.sin(alpha) * s, np.cos(alpha)]  # the symmetry plane's (SymmetricSurfaces.h)
    points, vertices = realphotos.surface_vertices(model)

    def plane(surface_id, mirror):
        ids = vertices(surface_id, mirror)
        x = points[ids] - points[ids].mean(0)
        return np.linalg.svd(x)[2][2], points[ids].mean(0)

    def degrees_from_up(n):
        return np.degrees(np.arccos(min(1.0, abs(n @ UP))))

    across = normal - (normal @ UP) * UP
    across /= np.linalg.norm(across)
    along = np.cross(UP, across)
    top, _ = plane(0, 0)
    side, side_centre = plane(2, 0)
    far_side, far_centre = plane(2, 1)
    return {
        "s": s,
        "plane from vertical": 90 - degrees_from_up(normal),
        "top from level": degrees_from_up(top),
        "side from vertical": 90 - degrees_from_up(side),
        "far side from vertical": 90 - degrees_from_up(far_side),
        "sides apart": abs((far_centre - side_centre) @ across),
        "width": np.ptp(points @ across),
        "length": np.ptp(points @ along),
    }


model, texture = monocle.reconstruct(scene.path)
m = measure(model)
alpha = description["symmetry"]["planeAngle"]
from_view = monocle.vtkMonocleSymmetricSurfaces.PlaneAngleFromCameraPolarAngle(m["s"][0], m["s"][1], 35)
ratio = m["width"] / m["length"]
print("plane angle %.2f° (from the camera's tilt %.2f°); symmetry plane %.2f° from vertical; top "
      "%.1f° from level; sides %.2f° and %.2f° from vertical, %.1f px apart; width / length %.3f "
      "(Boxster %.4f)" % (alpha, from_view, m["plane from vertical"], m["top from level"],
                          m["side from vertical"], m["far side from vertical"], m["sides apart"],
                          ratio, BOXSTER_WIDTH_OVER_LENGTH))
# (the scene took s from the front corners' join; the filter estimates it from every agreeing join)
assert abs(from_view - alpha) < 0.1, (from_view, alpha)
assert m["plane from vertical"] < 0.06  # quoted: 0.05°
assert m["top from level"] < 4.2  # quoted: 4.1°
assert m["side from vertical"] < 1.25 and m["far side from vertical"] < 1.25  # quoted: within 1.25°
assert m["sides apart"] > 0.6 * m["width"]
assert abs(ratio / BOXSTER_WIDTH_OVER_LENGTH - 1) < 0.0135, ratio  # quoted: 0.407, 1.3 % short

# the Necker-reversed interpretation fits none of it
flipped = scene.variant("eth80-car-flipped.monocle.json", {"flipDepth": True})
other = measure(monocle.reconstruct(flipped)[0])
print("flipped: symmetry plane %.1f° from vertical, top %.1f° from level, width / length %.3f"
      % (other["plane from vertical"], other["top from level"], other["width"] / other["length"]))
assert other["plane from vertical"] > 39 and other["top from level"] > 45  # quoted: 39° off

# reprojection onto edges traced from eight clicks of their own
rms, used, chains = realphotos.reprojection(
    scene.path, model, ((122, 67), (181, 116), (92, 149), (44, 95), (200, 188), (213, 165),
                        (60, 131), (150, 198)), 256)
assert chains == 8 and used > 150 and rms <= 0.85, rms  # quoted: 0.85 px
