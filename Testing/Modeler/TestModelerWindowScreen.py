# SPDX-License-Identifier: BSD-3-Clause
"""The Modeler window on the X server's screen (issue 21: a hover copies only the photo view's
rectangle to the screen, Examples/Modeler/ModelerWindowFrame.h): real pointer moves (xdotool),
the window unmapped and mapped again (an Expose: the X server lost its pixels) and resized, then
the window's pixels as the X server holds them (ImageMagick's import) against the same session
with every frame copied whole (MONOCLE_MODELER_COPY_WHOLE=1, VTK's frame). A view the partial
copies left stale (the model view black after the Expose, a strip of the old size after the
resize) differs from it by thousands of pixels. Skipped (77) without xdotool, import or a display.

    python3 TestModelerWindowScreen.py MONOCLE_MODELER DATA_DIR WORK
"""
import os
import shutil
import subprocess
import sys
import time

modeler, data, work = sys.argv[1:4]
if not os.environ.get("DISPLAY") or not shutil.which("xdotool") or not shutil.which("import"):
    print("skipped: needs an X display, xdotool and ImageMagick's import")
    sys.exit(77)


def xdotool(*args):
    return subprocess.run(["xdotool", *args], capture_output=True, text=True, timeout=30).stdout


def grab(window, path):
    """The window's pixels as the X server holds them: (width, height, RGB rows). import can
    fail transiently on a busy server ("Resource temporarily unavailable"): a few tries."""
    for attempt in range(4):
        try:
            subprocess.run(["import", "-window", window, "-depth", "8", "ppm:" + path],
                           check=True, timeout=30, capture_output=True)
            break
        except (subprocess.CalledProcessError, subprocess.TimeoutExpired):
            if attempt == 3:
                raise
            time.sleep(1.0)
    with open(path, "rb") as f:
        raw = f.read()
    # binary PPM: "P6", width, height, 255, one whitespace, then RGB rows
    fields, pos = [], 0
    while len(fields) < 4:
        while raw[pos:pos + 1].isspace():
            pos += 1
        end = pos
        while not raw[end:end + 1].isspace():
            end += 1
        fields.append(raw[pos:end])
        pos = end
    return int(fields[1]), int(fields[2]), raw[pos + 1:]


def session(whole):
    """The screen's pixels of the window after the Expose and the moves, then after the resize
    and more moves."""
    folder = os.path.join(work, "screen-whole" if whole else "screen")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    for f in ("coffee.png", "coffee.monocle.json"):
        shutil.copy(os.path.join(data, f), folder)
    env = dict(os.environ, MONOCLE_MODELER_COPY_WHOLE="1" if whole else "0")
    log = open(os.path.join(folder, "modeler.log"), "w")
    p = subprocess.Popen([modeler, "coffee.monocle.json", "--size", "1200x500"], cwd=folder,
                         env=env, stdout=log, stderr=log)
    try:
        window = ""
        # this session's window: the newest one of that name (ctest runs this test alone,
        # RUN_SERIAL, but a window of an earlier test may still be closing)
        before = set(xdotool("search", "--name", "Monocle Modeler").split())
        for _ in range(150):
            found = [w for w in xdotool("search", "--name", "Monocle Modeler").split()
                     if w not in before]
            window = found[-1] if found else ""
            if window:
                break
            time.sleep(0.2)
        if not window:
            return None
        time.sleep(2)

        def moves(points):
            for x, y in points:
                xdotool("mousemove", "--window", window, str(x), str(y))
                time.sleep(0.4)

        moves([(300, 184), (176, 250)])
        xdotool("windowunmap", window)
        time.sleep(0.5)
        xdotool("windowmap", window)
        time.sleep(1.5)
        moves([(420, 170), (150, 200)])
        time.sleep(1.0)
        shots = [grab(window, os.path.join(folder, "exposed.ppm"))]
        xdotool("windowsize", window, "900", "450")
        time.sleep(1.5)
        moves([(220, 140), (150, 100), (230, 60)])
        time.sleep(1.0)
        shots.append(grab(window, os.path.join(folder, "resized.ppm")))
        return shots
    finally:
        p.terminate()
        p.wait(timeout=30)


failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


shown, reference = session(False), session(True)
check(shown is not None and reference is not None, "the window opened on the X server")
for k, (what, size) in enumerate((("the Expose", (1200, 500)), ("the resize", (900, 450)))):
    if not shown or not reference:
        break
    w, h, a = shown[k]
    b = reference[k][2]
    check((w, h) == size and reference[k][:2] == size,
          "after %s the window is %d x %d" % (what, size[0], size[1]))
    differ = 0
    for y in range(h):
        for x in range(w):
            if x >= w // 2 and 0.78 * h <= y <= 0.9 * h:
                continue  # the model's info line says how long the reconstruction took
            i = 3 * (y * w + x)
            differ += a[i:i + 3] != b[i:i + 3]
    print("after %s, pixels unlike the whole-copy session: %d of %d" % (what, differ, w * h))
    check(differ <= w * h // 500,
          "after %s and pointer moves the screen shows what copying every frame whole shows "
          "(both views)" % what)
sys.exit(1 if failures else 0)
