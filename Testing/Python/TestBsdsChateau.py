"""§4.2 on a real photo of a building: BSDS500's 102061 (the château of Azay-le-Rideau), modelled
by the scene MakeBsdsChateauScene.py makes in WORK_DIR (from the person's lines drawn by eye and
the photo; BSDS500 may not be redistributed, so nothing derived from it is committed) as the box
of its main block: the short (west)
façade between its two corner towers, across the symmetry plane, and the long (south) façade, a
side parallel to the symmetry plane ("model": "parallel") mirrored into the hidden north façade.
The curves are drawn: the tower axes by eye (the box's corners; the towers are not modelled), the
cornices and the waterline by eye and moved onto the CurveSaliency crest within 2 px. The pair is
the two tower axes; the symmetry direction is given (the short façade's mid-height, between the
perspective-sloped cornice and waterline); α = 56° from the windows, which are of one design on
both façades (PlaneAngleFromLengthRatio with ratio 1 gives 51–60° within a pixel of measurement).
The camera is about level and the view is perspective: the model is a box seen orthographically.

    TestBsdsChateau.py numbers SHARED_DATA_DIR WORK_DIR
    TestBsdsChateau.py render SHARED_DATA_DIR WORK_DIR MODELER COMPARE

numbers: the model reprojects onto edges traced from clicks of their own on the cornices and the
waterline (RMS ≤ 1.5 px, the issue's bound), its depth order is the photo's (the corner tower in
front, the hidden façade behind), the two façades meet at the corner, and the walls stand upright
for a level camera. render (realphotos.render): the textured model from the photo's view shows
the photo itself over the model, and the turned clay view differs from the original.
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import monocle
import realphotos

import MakeBsdsChateauScene  # noqa: E402

mode, shared, work = sys.argv[1:4]
shared = realphotos.shared_dir(shared)
scene = realphotos.Scene(MakeBsdsChateauScene.make, shared, "bsds500",
                         "bsds500_102061_chateau.jpg", work, "BSDS500")
if mode == "render":
    realphotos.render(scene, "BsdsChateau", *sys.argv[4:6])
    sys.exit(0)

model, texture = monocle.reconstruct(scene.path)
points, vertices = realphotos.surface_vertices(model)
normals = vtk_to_numpy(model.GetPointData().GetNormals())
short, near, far = vertices(0, False), vertices(1, False), vertices(1, True)
assert min(len(short), len(near), len(far)) > 3
assert len(vertices(0, True)) == 0, "the short façade is its own mirror image"


def depth_at(ids, x, y=480 - 220):
    """the depth of the (planar) surface through these vertices at image point (x, y), y up"""
    a = np.c_[points[ids, :2], np.ones(len(ids))]
    plane, residual = np.linalg.lstsq(a, points[ids, 2], rcond=None)[:2]
    # a plane up to its shared corners, each one vertex of the model where the surfaces meeting
    # there meet (issue 17: no seam), so a hair off each surface's own plane
    off = np.abs(a @ plane - points[ids, 2]).max()
    print("surface vertices off their plane: %.3f px" % off)
    assert off < 0.05, off
    return plane @ [x, y, 1]


corner, right, left = 171, 262, 48
z = {"corner": depth_at(short, corner), "right": depth_at(short, right),
     "left": depth_at(near, left), "corner (long façade)": depth_at(near, corner)}
overlap = range(140, 171, 5)  # where the hidden façade projects behind the near one
behind = min(depth_at(near, x) - depth_at(far, x) for x in overlap)
print("depths: " + ", ".join("%s %.1f" % kv for kv in z.items())
      + "; the hidden façade at least %.1f px behind the near one" % behind)
assert z["corner"] > z["right"] + 20 and z["corner"] > z["left"] + 20  # the corner tower in front
assert behind > 20
assert abs(z["corner"] - z["corner (long façade)"]) < 2.0  # the façades meet at the corner

# upright walls: a level camera sees vertical walls' normals perpendicular to the image's y
for name, ids in (("short façade", short), ("long façade", near)):
    tilt = np.degrees(np.arcsin(min(1.0, abs(normals[ids, 1].mean()))))
    print("%s: normal %.1f° from level" % (name, tilt))
    assert tilt < 6, (name, tilt)  # quoted: within 6° of upright

rms, used, chains = realphotos.reprojection(
    scene.path, model, ((145, 169), (200, 166), (80, 270), (110, 273), (140, 276), (200, 277),
                        (230, 277), (250, 277)), 481)
assert chains >= 3 and used > 100 and rms <= 0.70, rms  # quoted: 0.70 px
