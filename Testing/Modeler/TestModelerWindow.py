# SPDX-License-Identifier: BSD-3-Clause
"""The Modeler window (monocle-modeler without --export), driven by recorded event logs under
Xvfb: a model half built (the bundled coffee scene plus one traced curve) rendered and compared
with its baseline; the autosave restores the last edit after the process is killed (SIGKILL);
Ctrl+S saves and removes the autosave, Ctrl+E exports glTF, OBJ and PLY; a bare photo starts a
new scene; a missing input is a clear error.

    python3 TestModelerWindow.py MONOCLE_MODELER COMPARE_IMAGE DATA_DIR TESTING_DATA BASELINE WORK
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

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

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
