# SPDX-License-Identifier: BSD-3-Clause
"""The Modeler window (monocle-modeler without --export), driven by recorded event logs under
Xvfb: a model half built (the bundled coffee scene plus one traced curve) rendered and compared
with its baseline, and the same events on a changed scene (6-sided rings) that must not match it; the autosave restores the last edit after the process is killed (SIGKILL);
Ctrl+S saves and removes the autosave, Ctrl+E exports glTF, OBJ and PLY; a bare photo starts a
new scene; a missing input is a clear error. Issue 21 (the window as a person meets it): a new
scene's first model is in view; one failing surface leaves the others, marked and said in plain
words; VTK's keys (3, j, t, e) change nothing and say "h shows the keys"; the help lists every key
of the window's key table and leaves the photo uncovered; points in messages are y down; undo
says what it undid; q with unsaved edits says where they are; file errors are one line saying
what to do.

    python3 TestModelerWindow.py MONOCLE_MODELER COMPARE_IMAGE DATA_DIR TESTING_DATA BASELINE WORK
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import zlib

modeler, compare, data, testing, baseline, work = sys.argv[1:7]
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def fresh(name):
    folder = os.path.join(work, name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    for f in ("coffee.png", "coffee.monocle.json"):
        shutil.copy(os.path.join(data, f), folder)
    return folder


def curves(path):
    with open(path) as f:
        return len(json.load(f)["curves"])


def run(*args, cwd=None):
    p = subprocess.run([modeler, *args], capture_output=True, text=True, timeout=300, cwd=cwd)
    return p.returncode, p.stderr


def png_rows(path):
    """The rows of an 8-bit RGB or RGBA PNG (what the window's screenshots are), as bytes."""
    with open(path, "rb") as f:
        data = f.read()
    pos, idat, width, height, channels = 8, b"", 0, 0, 3
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big")
            channels = {2: 3, 6: 4}[body[9]]
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, previous = zlib.decompress(idat), width * channels, [], bytearray(width * channels)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = previous[i], previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    return rows, channels


def same_region(a, b, x0, x1, y0, y1):
    """Screenshots a and b have equal pixels in columns [x0, x1), rows [y0, y1) (top down)."""
    ra, ca = png_rows(a)
    rb, cb = png_rows(b)
    return all(ra[y][x0 * ca:x1 * ca] == rb[y][x0 * cb:x1 * cb] for y in range(y0, y1))


size = ["--size", "1200x500"]
add = os.path.join(testing, "Modeler-add-saucer.log")

# 1. a model half built: the window after one more click, against the baseline
folder = fresh("half-built")
scene = os.path.join(folder, "coffee.monocle.json")
autosave = os.path.join(folder, "coffee.autosave.monocle.json")
shot = os.path.join(folder, "window.png")
code, err = run(scene, "--play", add, "--window-screenshot", shot, *size)
print(err.strip())
check(code == 0, "the window opens the bundled scene and replays the log")
check("4 curves, model 11568 polygons" in err, "3 curves of the scene + the traced saucer rim")
check(os.path.exists(autosave) and curves(autosave) == 4, "the edit is autosaved")
check(curves(scene) == 3, "the scene itself is untouched until Ctrl+S")
p = subprocess.run([compare, shot, "-V", os.path.join(baseline, "Modeler-window.png"),
                    "-T", folder], capture_output=True, text=True)
print(p.stdout.strip(), p.stderr.strip())
check(p.returncode == 0, "the window matches Baseline/Modeler-window.png")

# 1b. its changed-scene twin: the same events on the scene with 6-sided rings instead of 48 — the
# comparison above must fail on it (or it would pass whatever the window shows)
folder = fresh("half-built-changed")
scene = os.path.join(folder, "coffee.monocle.json")
with open(scene) as f:
    changed = json.load(f)
changed["cylinders"]["ringResolution"] = 6
with open(scene, "w") as f:
    json.dump(changed, f, indent=2)
shot = os.path.join(folder, "window.png")
code, err = run(scene, "--play", add, "--window-screenshot", shot, *size)
print(err.strip())
check(code == 0 and "4 curves, model " in err and "4 curves, model 11568 polygons" not in err,
      "the changed scene: the same 4 curves, a model of other polygons")
p = subprocess.run([compare, shot, "--expect-mismatch", "-V",
                    os.path.join(baseline, "Modeler-window.png"), "-T", folder],
                   capture_output=True, text=True)
print(p.stdout.strip(), p.stderr.strip())
check(p.returncode == 0, "the changed scene's window does not match Baseline/Modeler-window.png")

# 2. killed after an edit: the next start restores it
folder = fresh("killed")
scene = os.path.join(folder, "coffee.monocle.json")
autosave = os.path.join(folder, "coffee.autosave.monocle.json")
live = subprocess.Popen([modeler, scene, "--play", add, *size],
                        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
deadline = time.time() + 120
while time.time() < deadline and not (os.path.exists(autosave) and curves(autosave) == 4):
    time.sleep(0.1)
time.sleep(0.5)  # the window is open and waiting for the person
still_running = live.poll() is None
live.send_signal(signal.SIGKILL)
live.wait(timeout=60)
check(still_running and live.returncode == -signal.SIGKILL, "the Modeler was running and is killed")
check(curves(scene) == 3 and curves(autosave) == 4, "after the kill: scene 3 curves, autosave 4")
code, err = run(scene, "--window-screenshot", os.path.join(folder, "restored.png"), *size)
print(err.strip())
check(code == 0 and "Restored the unsaved edits" in err and "4 curves" in err,
      "the next start restores the last edit from the autosave")

# 3. Ctrl+S saves (the autosave goes), Ctrl+E exports beside the scene
folder = fresh("save-export")
scene = os.path.join(folder, "coffee.monocle.json")
code, err = run(scene, "--play", os.path.join(testing, "Modeler-save-export.log"),
                "--window-screenshot", os.path.join(folder, "saved.png"), *size)
print(err.strip())
check(code == 0 and curves(scene) == 4, "Ctrl+S wrote the scene with the new curve")
check(not os.path.exists(os.path.join(folder, "coffee.autosave.monocle.json")),
      "a saved scene has no autosave left")
for ext in (".gltf", ".obj", ".ply"):
    path = os.path.join(folder, "coffee" + ext)
    check(os.path.exists(path) and os.path.getsize(path) > 10000, "Ctrl+E exported coffee" + ext)

# 4. a bare photo: a new scene beside it, no model yet
folder = os.path.join(work, "photo")
shutil.rmtree(folder, ignore_errors=True)
os.makedirs(folder)
shutil.copy(os.path.join(data, "coffee.png"), os.path.join(folder, "cup.png"))
code, err = run(os.path.join(folder, "cup.png"), "--play", add,
                "--window-screenshot", os.path.join(folder, "new.png"), *size)
print(err.strip())
check(code == 0 and "1 curves, model 0 polygons" in err, "a photo opens as a new scene")
check(os.path.exists(os.path.join(folder, "cup.autosave.monocle.json")),
      "its first edit is autosaved beside the photo")

# 5. bad input
code, err = run(os.path.join(work, "missing.monocle.json"), "--window-screenshot",
                os.path.join(work, "x.png"))
print(err.strip())
check(code == 1 and "missing.monocle.json" in err, "a missing scene: exit 1 naming it")
code, err = run(os.path.join(data, "coffee.monocle.json"), "--play", os.path.join(work, "no.log"),
                "--window-screenshot", os.path.join(work, "x.png"))
check(code == 1 and "no event log" in err, "a missing event log: exit 1")

# 6. issue 21: a new scene on the bundled photo, curves drawn and labelled: the first model is
# in view (every corner of its box inside the model view)
folder = os.path.join(work, "new-cup")
shutil.rmtree(folder, ignore_errors=True)
os.makedirs(folder)
shutil.copy(os.path.join(data, "coffee.png"), os.path.join(folder, "cup.png"))
code, err = run(os.path.join(folder, "cup.png"), "--play", os.path.join(testing, "Modeler-new-cup.log"),
                "--window-screenshot", os.path.join(folder, "cup.png.shot.png"), *size)
print(err.strip())
check(code == 0 and "3 curves, model " in err and " model 0 polygons" not in err,
      "two limbs and a cross-section drawn and labelled on a new scene build a model")
check("model in view" in err, "the first model of a new scene is in view")

# later edits keep it in view: the plane angle of the blocks from 36.5 to 61.5 degrees
folder = os.path.join(work, "plane-angle")
shutil.rmtree(folder, ignore_errors=True)
os.makedirs(folder)
for f in ("blox.jpg", "blox.monocle.json"):
    shutil.copy(os.path.join(data, f), folder)
code, err = run(os.path.join(folder, "blox.monocle.json"), "--play",
                os.path.join(testing, "Modeler-plane-angle.log"), "--window-screenshot",
                os.path.join(folder, "angle.png"), *size)
print(err.strip())
check(code == 0 and "Plane angle 61.5 degrees." in err and "model in view" in err,
      "25 presses of ] (plane angle 61.5) keep the blocks in view")

# ... without fighting the person: a model view zoomed with the wheel stays zoomed after an edit
distances = []
for log in ("Modeler-zoom.log", "Modeler-zoom-edit.log", None):
    args = ["--play", os.path.join(testing, log)] if log else []
    code, err = run(os.path.join(folder, "blox.monocle.json"), *args, "--window-screenshot",
                    os.path.join(folder, "zoom.png"), *size)
    distances.append(float(err.split("camera distance ")[1].split()[0]))
print("camera distances: zoomed", distances[0], "zoomed + edit", distances[1], "as framed", distances[2])
check(distances[0] < 0.8 * distances[2] and distances[1] == distances[0],
      "the wheel zooms the model view, and an edit keeps the person's zoom")

# 7. VTK's default keys act no more: the window looks the same, stereo and style unchanged,
# and the last one says where the keys are
folder = fresh("vtk-keys")
scene = os.path.join(folder, "coffee.monocle.json")
code, err = run(scene, "--window-screenshot", os.path.join(folder, "plain.png"), *size)
code2, err2 = run(scene, "--play", os.path.join(testing, "Modeler-vtk-keys.log"),
                  "--window-screenshot", os.path.join(folder, "keys.png"), *size)
print(err2.strip())
check(code == 0 and code2 == 0, "the window opens for the key test")
check("The key e does nothing here: h shows the keys." in err2, "an unknown key says h shows the keys")
check("stereo off" in err2 and "style MonocleStyle" in err2, "3 leaves stereo off, j and t the style")
check(same_region(os.path.join(folder, "plain.png"), os.path.join(folder, "keys.png"),
                  0, 1200, 0, 440), "3, j, t, e change nothing in the window (but the status)")
check(not os.path.exists(os.path.join(folder, "coffee.autosave.monocle.json")),
      "3, j, t, e edit nothing")

# 8. the help: every key of the window's key table is in it, and it leaves the photo uncovered
p = subprocess.run([modeler, "--keys"], capture_output=True, text=True)
table = [line.split("\t") for line in p.stdout.splitlines() if line]
p = subprocess.run([modeler, "--keys-help"], capture_output=True, text=True)
help_text = p.stdout
check(len(table) >= 25, f"the key table has the widget's and the window's keys ({len(table)} rows)")
for syms, ctrl, name in table:
    check(name in help_text, f"the help names {name} ({syms}{', Ctrl' if ctrl == 'ctrl' else ''})")
for required in ("Ctrl+S", "Ctrl+E", "q ", "r ", "wheel", "Ctrl+click", "Ctrl+Z"):
    check(required in help_text, f"the help lists {required.strip()}")
code, err = run(scene, "--play", os.path.join(testing, "Modeler-help.log"),
                "--window-screenshot", os.path.join(folder, "help.png"), *size)
check(code == 0 and "help shown" in err, "h shows the help")
check(same_region(os.path.join(folder, "plain.png"), os.path.join(folder, "help.png"),
                  0, 600, 0, 440), "the help leaves the photo uncovered (drawn over the model view)")

# 9. a failing surface: the other surfaces stay, its curves marked, the reason in plain words
folder = os.path.join(work, "failing-surface")
shutil.rmtree(folder, ignore_errors=True)
os.makedirs(folder)
shutil.copy(os.path.join(data, "blox.jpg"), folder)
with open(os.path.join(data, "blox.monocle.json")) as f:
    blox = json.load(f)
good_surfaces = len(blox["surfaces"])
# a surface of one scribble that shares no curve or corner with the others: no depth known
blox["curves"].append({"id": 9, "label": "surface",
                       "points": [[12, 12], [40, 14], [38, 40], [14, 36]]})
blox["surfaces"].append({"id": 3, "curves": [9]})
with open(os.path.join(folder, "blox.monocle.json"), "w") as f:
    json.dump(blox, f)
code, err = run(os.path.join(folder, "blox.monocle.json"), "--window-screenshot",
                os.path.join(folder, "blox.png"), *size)
print(err.strip())
full = run(os.path.join(data, "blox.monocle.json"), "--window-screenshot",
           os.path.join(folder, "full.png"), *size)[1]
polys = [int(e.split(" model ")[1].split(" polygons")[0]) for e in (err, full)]
check(code == 0 and polys[0] > 0 and polys[0] == polys[1],
      f"the {good_surfaces} surfaces that build stay in the model ({polys[0]} of {polys[1]} polygons)")
check("1 curves marked failed" in err, "the failing surface's curve is marked on the photo")
check("Surface 3 needs a symmetric pair" in err, "the message names surface 3 in plain words")
info = err.split("model info:")[1]
check("vtk" not in info and "CurveId" not in info, "no class names or CurveId lists in it")

# 10. points in messages: y down, one decimal (the pointer above the photo's top row)
folder = fresh("coordinates")
code, err = run(os.path.join(folder, "coffee.monocle.json"), "--play",
                os.path.join(testing, "Modeler-off-photo.log"), "--window-screenshot",
                os.path.join(folder, "off.png"), *size)
check("the click (299.5, -20.5) is outside the image" in err,
      "a point above the photo is y < 0 (the scene's frame, y down), one decimal")
frames = err.split(" frames, the model view drawn in ")
check(len(frames) == 2 and
      int(frames[0].rsplit(" ", 1)[1]) - int(frames[1].split(",")[0]) >= 3,
      "two pointer moves over the photo and the screenshot's frame draw the photo view alone")
copied = err.split("the photo view alone copied to the display in ")
check(len(copied) == 2 and int(copied[1].split(",")[0]) >= 3,
      "those frames copy only the photo view's rectangle to the display (ModelerWindowFrame.h)")
check(len(copied) == 2 and copied[1].split(", ")[1].startswith("0 display pixels unlike"),
      "after them the display shows exactly the frame rendered (both views)")
photo = err.split("the photo copied (not drawn) in ")
check(len(photo) == 2 and int(photo[1].split(",")[0]) >= 2,
      "a hover copies the photo kept from its last drawing instead of drawing it again")

# 11. undo says what it undid; 12. q with unsaved edits says where they are kept
folder = fresh("undo")
code, err = run(os.path.join(folder, "coffee.monocle.json"), "--play",
                os.path.join(testing, "Modeler-undo.log"), "--window-screenshot",
                os.path.join(folder, "undo.png"), *size)
print(err.strip())
check(code == 0 and "3 curves" in err and "Undone: curve 3 added (y redoes it)." in err,
      "z says what it undid")
folder = fresh("quit-unsaved")
code, err = run(os.path.join(folder, "coffee.monocle.json"), "--play",
                os.path.join(testing, "Modeler-quit-unsaved.log"), "--window-screenshot",
                os.path.join(folder, "quit.png"), *size)
print(err.strip())
check(code == 0 and "Unsaved edits: they are kept in " +
      os.path.join(folder, "coffee.autosave.monocle.json") in err and "Press q again to quit" in err,
      "q with unsaved edits says where they are kept and asks again")

# 13. file errors: one line saying what to do, exit 1
bad = os.path.join(work, "bad.monocle.json")
with open(bad, "w") as f:
    f.write("{ not json")
nophoto = os.path.join(work, "nophoto")
shutil.rmtree(nophoto, ignore_errors=True)
os.makedirs(nophoto)
shutil.copy(os.path.join(data, "coffee.monocle.json"), nophoto)
for path, hint in ((os.path.join(work, "missing.monocle.json"), "Open a photo"),
                   (bad, "Fix the scene file"),
                   (os.path.join(nophoto, "coffee.monocle.json"), "Put the photo there"),
                   (os.path.join(work, "missing.png"), "Give a PNG or JPEG photo")):
    code, err = run(path, "--window-screenshot", os.path.join(work, "x.png"))
    print(err.strip())
    lines = [line for line in err.splitlines() if line.strip()]
    check(code == 1 and len(lines) == 1 and hint in lines[0] and os.path.basename(path) in lines[0],
          f"{os.path.basename(path)}: one line, exit 1, saying what to do ({hint})")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
