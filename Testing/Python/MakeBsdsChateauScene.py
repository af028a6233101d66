"""The scene of BSDS500's château (102061, Azay-le-Rideau) for Python.BsdsChateau and
Rendering.BsdsChateau, made at test time from ../shared/data (BSDS500 may not be redistributed:
only the person's input below is committed — the ends of lines drawn by eye — and the lines are
moved onto the photo's CurveSaliency crest here, within 2 px, offsets median-smoothed):

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
        Testing/Python/MakeBsdsChateauScene.py ../shared/data/bsds500 OUTPUT_DIR

The box of the main block: the two corner-tower axes (the box's corners, drawn) as the symmetric
pair; the short (west) façade across the plane; the long (south) façade a side parallel to the
plane, mirrored into the hidden north façade. The symmetry direction is given (the short façade's
mid-height, between the perspective-sloped cornice and waterline); α = 56° from windows of one
design on both façades (PlaneAngleFromLengthRatio with ratio 1: 51–60° within a pixel).
"""
import json
import os
import sys

import numpy as np

import realphotos

# the person's lines (x right, y down, pixels): corners, then the cornices and the waterline
CORNER, RIGHT, LEFT = 171.0, 262.0, 48.0
CORNER_TOP, RIGHT_TOP, LEFT_TOP, BOTTOM = 161.5, 168.0, 197.0, 277.0
SHORT_TOP = [(CORNER, CORNER_TOP), (191, 165), (250, 167.5), (RIGHT, RIGHT_TOP)]
LONG_TOP = [(LEFT, LEFT_TOP), (100, 183), (150, 167), (CORNER, CORNER_TOP)]
SHORT_BASE = [(CORNER, BOTTOM), (RIGHT, BOTTOM)]
LONG_BASE = [(LEFT, 267), (CORNER, BOTTOM)]


def make(data, out):
    """Writes OUT/bsds500-chateau-102061.monocle.json from DATA (the bsds500 folder); its path."""
    photo = os.path.abspath(os.path.join(data, "bsds500_102061_chateau.jpg"))
    at, (w, h) = realphotos.crest_sampler(photo, 2)

    def snapped(corners, per_segment):
        out_points = []
        for a, b in zip(corners[:-1], corners[1:]):
            a, b = np.array(a, float), np.array(b, float)
            d = (b - a) / np.linalg.norm(b - a)
            normal = np.array([-d[1], d[0]])
            points = [a + u * (b - a) for u in np.linspace(0, 1, per_segment)]
            steps = np.arange(-2.0, 2.0 + 1e-9, 0.25)
            offset = [max(steps, key=lambda k: at(p + k * normal)) for p in points]
            offset = [float(np.median(offset[max(i - 2, 0):i + 3])) for i in range(len(offset))]
            segment = [list(np.round(p + o * normal, 2)) for p, o in zip(points, offset)]
            segment[0], segment[-1] = list(a), list(b)  # the corners stay where they were drawn
            out_points += segment if not out_points else segment[1:]
        return [[float(x) for x in p] for p in out_points]

    def vertical(x, top, bottom):
        return [[x, top], [x, (top + bottom) / 2], [x, bottom]]

    scene = {
        "format": "monocle-scene", "version": 1,
        "photo": {"path": photo, "width": w, "height": h},
        "saliency": {"scale": 2, **realphotos.PAPER_SALIENCY}, "tracing": {"searchRadius": 3, **realphotos.PAPER_TRACING}, "fitting": {"tolerance": 0.3},
        "symmetry": {"direction": [0.9968, 0.0794], "planeAngle": 56, "flipDepth": True},
        "curves": [
            {"id": 0, "label": "symmetric", "partner": 1,
             "points": vertical(CORNER, CORNER_TOP, BOTTOM)},
            {"id": 1, "label": "symmetric", "partner": 0,
             "points": vertical(RIGHT, RIGHT_TOP, BOTTOM)},
            {"id": 2, "label": "surface", "points": snapped(SHORT_TOP, 6)},
            {"id": 3, "label": "surface", "points": snapped(SHORT_BASE, 12)},
            {"id": 4, "label": "surface", "points": snapped(LONG_TOP, 6)},
            {"id": 5, "label": "surface", "points": snapped(LONG_BASE, 14)},
            {"id": 6, "label": "surface", "points": vertical(LEFT, LEFT_TOP, 267.0)},
        ],
        "surfaces": [{"id": 0, "curves": [0, 2, 1, 3], "mirror": False},
                     {"id": 1, "curves": [4, 0, 5, 6], "model": "parallel"}],
    }
    path = os.path.join(out, "bsds500-chateau-102061.monocle.json")
    with open(path, "w") as f:
        json.dump(scene, f, indent=1)
        f.write("\n")
    return path


if __name__ == "__main__":
    print("wrote", make(sys.argv[1], sys.argv[2]))
