"""Each parameter written once: the table (Filters/Core/Parameters.h, exposed as
vtkMonocleParameters) against the VTK filters, the plug-in XML, the scene file and the document.

usage: TestParameters.py XML PARAMETERS.md FILTERS.md PHOTO.png SCRATCH_DIR [--write]

XML: the Filters folder (every Filters/<Section>/Monocle<Section>.xml) or one plug-in XML file.

Fails when any of them differs from the table:
- a VTK filter's default (Get<Property>() of a new filter) or its clamp (Set beyond the range);
- the plug-in XML: the property missing, its default_values, a range domain reaching outside the
  table's range, a boolean without a BooleanDomain; or a numeric XML property of a Monocle filter
  that the table does not know (add it to the table, or to NOT_IN_TABLE below with the reason);
- the scene file: a key not read into its filter by vtkMonocleSceneReader.Configure*;
- docs/PARAMETERS.md: not the text this script generates from the table (--write rewrites it);
- docs/FILTERS.md: a property table's default (the column after the property) not the table's.
"""
import glob
import json
import os
import sys
import xml.etree.ElementTree as ET

import monocle

P = monocle.vtkMonocleParameters
xml_path, doc_path, filters_path, photo, scratch = sys.argv[1:6]
write = "--write" in sys.argv[6:]
os.makedirs(scratch, exist_ok=True)
failures = []

# XML properties of Monocle filters that are not parameters of the table, and why.
NOT_IN_TABLE = {
    ("vtkMonocleSaliency", "MaximumNumberOfPixels"): "a resource cap (vtkIdType), not a model parameter",
    ("vtkMonocleEdgeTracer", "SeedPoints"): "the clicks: data, not a parameter",
    ("vtkMonocleEdgeTracer", "SeedClicks"): "the clicks of the widget: data, not a parameter",
    ("vtkMonocleEdgeTracer", "SeedClickCurveIds"): "the clicks' grouping: data, not a parameter",
    ("vtkMonocleSceneClicks", "Points"): "the clicks: data, not a parameter",
    ("vtkMonocleSceneClicks", "ClickCurveIds"): "the clicks' grouping: data, not a parameter",
    ("vtkMonocleSceneClicks", "Curves"): "the curves' labels: data, not a parameter",
    ("vtkMonocleSceneClicks", "CurveLabels"): "the curves' labels by name: data, not a parameter",
    ("vtkMonocleSceneClicks", "Attachments"): "the parts' relations: data, not a parameter",
    ("vtkMonocleSymmetricSurfaces", "EstimateSymmetryDirection"): "the scene's symmetry.direction is present or not",
    ("vtkMonocleSymmetricSurfaces", "SymmetryDirection"): "a 2-vector: the scene's symmetry.direction",
    ("vtkMonocleSceneReconstruction", "NumberOfThreads"): "threads of the whole rebuild; no Core default",
    ("vtkMonocleNurbsReader", "SamplesPerSpan"): "the reader's sampling, the same meaning as the fit's",
    ("vtkMonocleGeneralizedCylinder", "Camera"): "the scene's camera object (Camera.h), not a Core parameter",
    ("vtkMonocleGeneralizedCylinder", "FocalLength"): "the scene's camera object (Camera.h), not a Core parameter",
    ("vtkMonocleSymmetricSurfaces", "Camera"): "the scene's camera object (Camera.h), not a Core parameter",
    ("vtkMonocleSymmetricSurfaces", "FocalLength"): "the scene's camera object (Camera.h), not a Core parameter",
}
CONFIGURE = {
    "saliency": "ConfigureSaliency",
    "tracing": "ConfigureEdgeTracer",
    "fitting": "ConfigureNurbsFit",
    "cylinders": "ConfigureGeneralizedCylinder",
    "symmetry": "ConfigureSymmetricSurfaces",
}


def fail(message):
    failures.append(message)


def same(a, b):
    return float(a) == float(b)


n = P.GetNumberOfParameters()
assert n >= 30, n
specs = []
for i in range(n):
    specs.append(dict(index=i, group=P.GetGroup(i), key=P.GetSceneKey(i), cls=P.GetVTKClass(i),
                      prop=P.GetProperty(i), kind=P.GetKind(i), default=P.GetDefault(i),
                      minimum=P.GetMinimum(i), maximum=P.GetMaximum(i), unit=P.GetUnit(i),
                      doc=P.GetDescription(i)))
assert P.FindParameter("vtkMonocleEdgeTracer", "SearchRadius") >= 0
assert P.FindParameter("vtkMonocleEdgeTracer", "NoSuchProperty") == -1
assert P.FindSceneParameter("tracing", "searchRadius") == P.FindParameter(
    "vtkMonocleEdgeTracer", "SearchRadius")

# 1. the VTK filters: defaults and clamps
for s in specs:
    where = "%s::%s" % (s["cls"], s["prop"])
    obj = getattr(monocle, s["cls"])()
    get, put = getattr(obj, "Get" + s["prop"]), getattr(obj, "Set" + s["prop"])
    if not same(get(), s["default"]):
        fail("%s: VTK default %r, the table's %r" % (where, get(), s["default"]))
    if s["kind"] == P.BOOLEAN:
        continue
    unbounded = abs(s["maximum"]) >= 1e9
    step = 1 if s["kind"] == P.INTEGER else 1e-3
    conv = int if s["kind"] == P.INTEGER else float
    if not unbounded and s["maximum"] < 2**31 - 1:
        put(conv(s["maximum"] + step))
        if not same(get(), s["maximum"]):
            fail("%s: VTK clamps above at %r, the table's maximum is %r" % (where, get(), s["maximum"]))
    if not unbounded:
        put(conv(s["minimum"] - step))
        if not same(get(), s["minimum"]):
            fail("%s: VTK clamps below at %r, the table's minimum is %r" % (where, get(), s["minimum"]))

# 2. the plug-in XML
# the sections' XML files (Filters/<Section>/Monocle<Section>.xml), or one file
if os.path.isdir(xml_path):
    xml_files = sorted(glob.glob(os.path.join(xml_path, "*", "Monocle*.xml")))
else:
    xml_files = [xml_path]
if not xml_files:
    fail("no plug-in XML under %s" % xml_path)
xml_props = {}
for proxy in (e for f in xml_files for e in ET.parse(f).getroot().iter()):
    cls = proxy.get("class", "")
    if not cls.startswith("vtkMonocle"):
        continue
    for prop in proxy:
        if prop.tag.endswith("VectorProperty") and prop.get("default_values") is not None:
            xml_props[(cls, prop.get("name"))] = prop
table_props = {(s["cls"], s["prop"]) for s in specs}
for key in sorted(set(xml_props) - table_props - set(NOT_IN_TABLE)):
    fail("%s::%s is in the plug-in XML but not in the parameter table" % key)
for s in specs:
    where = "%s::%s" % (s["cls"], s["prop"])
    prop = xml_props.get((s["cls"], s["prop"]))
    if prop is None:
        fail("%s: not in the plug-in XML" % where)
        continue
    if prop.get("command") != "Set" + s["prop"]:
        fail("%s: the XML's command is %s" % (where, prop.get("command")))
    if not same(prop.get("default_values"), s["default"]):
        fail("%s: XML default %s, the table's %r" % (where, prop.get("default_values"), s["default"]))
    domains = {d.tag: d for d in prop if d.tag.endswith("Domain")}
    if s["kind"] == P.BOOLEAN and "BooleanDomain" not in domains:
        fail("%s: a boolean without a BooleanDomain in the XML" % where)
    for tag in ("DoubleRangeDomain", "IntRangeDomain"):
        d = domains.get(tag)
        if d is None:
            continue
        if d.get("min") is not None and float(d.get("min")) < s["minimum"]:
            fail("%s: the XML's range starts at %s, below the table's %r" % (where, d.get("min"), s["minimum"]))
        if d.get("max") is not None and float(d.get("max")) > s["maximum"]:
            fail("%s: the XML's range ends at %s, above the table's %r" % (where, d.get("max"), s["maximum"]))
    doc = prop.find("Documentation")
    if doc is None or not (doc.text or "").strip():
        fail("%s: no Documentation in the XML" % where)

# 3. the scene file: every key reaches its filter through vtkMonocleSceneReader.Configure*
groups = {}
expected = {}
for s in specs:
    if not s["key"]:
        continue
    if s["kind"] == P.BOOLEAN:
        value = not bool(s["default"])
    else:
        hi = min(s["maximum"], s["minimum"] + 100)
        value = s["minimum"] + 0.25 * (hi - s["minimum"])
        if s["kind"] == P.INTEGER:
            value = int(value)
        if same(value, s["default"]):
            value = value + (1 if s["kind"] == P.INTEGER else 0.125)
    groups.setdefault(s["group"], {})[s["key"]] = value
    expected[(s["cls"], s["prop"])] = (s["group"], s["key"], value)
# the thresholds are read as given; keep high ≥ low so that the scene is a sensible one
scene = {"format": "monocle-scene", "version": 1,
         "photo": {"path": os.path.abspath(photo)},
         "curves": [{"id": 0, "label": "limb", "seed": [10, 20]}]}
scene.update(groups)
scene_path = os.path.join(scratch, "every-parameter.monocle.json")
with open(scene_path, "w") as f:
    json.dump(scene, f, indent=1)
reader = monocle.vtkMonocleSceneReader()
reader.SetFileName(scene_path)
filters = {}
for s in specs:
    if s["cls"] not in filters:
        filters[s["cls"]] = getattr(monocle, s["cls"])()
for group, method in CONFIGURE.items():
    cls = next(s["cls"] for s in specs if s["group"] == group)
    if not getattr(reader, method)(filters[cls]):
        fail("vtkMonocleSceneReader.%s refused the scene" % method)
for (cls, prop), (group, key, value) in sorted(expected.items()):
    got = getattr(filters[cls], "Get" + prop)()
    if not same(got, value):
        fail("scene %s.%s = %r reached %s::%s as %r" % (group, key, value, cls, prop, got))

# 4. docs/PARAMETERS.md, generated from the table
KIND = {P.REAL: "real", P.INTEGER: "integer", P.BOOLEAN: "boolean"}


def number(v, kind):
    if kind == P.BOOLEAN:
        return "true" if v else "false"
    if kind == P.INTEGER or float(v).is_integer() and abs(v) < 1e15:
        return "%d" % v if abs(v) < 2**31 else "%g" % v
    return "%g" % v


lines = [
    "# Monocle's parameters",
    "",
    "Generated from the one parameter table (`Filters/Core/Parameters.h`, exposed as",
    "`vtkMonocleParameters`) by `Testing/Python/TestParameters.py --write`; the test",
    "`Python.ParametersAgree` fails when this file, a VTK filter, the plug-in XML or the scene",
    "file differs from the table. Defaults are the Core parameter structs'; the range is what the",
    "scene file accepts and what the VTK filter clamps to (±10⁹: not clamped). The plug-in's",
    "sliders may span less. A parameter without a scene key is not stored in scene files.",
    "",
]
for group in ("saliency", "tracing", "fitting", "cylinders", "symmetry"):
    rows = [s for s in specs if s["group"] == group]
    lines += ["## %s (`%s`)" % (group, rows[0]["cls"]), "",
              "| property | scene key | kind | default | range | unit | meaning |",
              "|---|---|---|---|---|---|---|"]
    for s in rows:
        rng = "—" if s["kind"] == P.BOOLEAN else "[%s, %s]" % (
            number(s["minimum"], s["kind"]), number(s["maximum"], s["kind"]))
        lines.append("| `%s` | %s | %s | %s | %s | %s | %s |" % (
            s["prop"], "`%s.%s`" % (group, s["key"]) if s["key"] else "—", KIND[s["kind"]],
            number(s["default"], s["kind"]), rng, s["unit"] or "", s["doc"]))
    lines.append("")
text = "\n".join(lines)
if write:
    with open(doc_path, "w") as f:
        f.write(text)
    print("wrote", doc_path)
else:
    try:
        with open(doc_path) as f:
            current = f.read()
    except OSError:
        current = None
    if current != text:
        fail("%s is not what the table generates: run Testing/Python/TestParameters.py with "
             "--write (and review the change)" % doc_path)

# 5. docs/FILTERS.md: the defaults in each filter's property table
WORDS = {"on": 1, "off": 0, "true": 1, "false": 0}


def parse_default(cell, cls):
    word = cell.strip().split(" ")[0].strip("`").replace(",", "")
    if word.lower() in WORDS:
        return WORDS[word.lower()]
    if hasattr(getattr(monocle, cls), word):  # an enumeration's name: AUTOMATIC
        return getattr(getattr(monocle, cls), word)
    try:
        return float(word)
    except ValueError:
        return None


checked = 0
section = None
with open(filters_path) as f:
    for line in f:
        if line.startswith("## "):
            section = line.split()[1]
            continue
        cells = line.split("|")
        if section is None or len(cells) < 4 or not cells[1].strip().startswith("`"):
            continue
        names = [c.strip().strip("`") for c in cells[1].split(",")]
        values = cells[2].split(",") if len(names) > 1 else [cells[2]]
        classes = [section] + (["vtkMonocleNurbsReader"] if section == "vtkMonocleNurbsFit" else [])
        for name, value in zip(names, values):
            i = next((P.FindParameter(c, name) for c in classes if P.FindParameter(c, name) >= 0), -1)
            if i < 0:
                continue
            got = parse_default(value, P.GetVTKClass(i))
            checked += 1
            if got is None or not same(got, P.GetDefault(i)):
                fail("%s: %s::%s's default is %r there, the table's %r"
                     % (filters_path, section, name, value.strip(), P.GetDefault(i)))
if checked < 25:
    fail("%s: only %d defaults found in its property tables" % (filters_path, checked))

for f in failures:
    print("FAIL:", f)
assert not failures, "%d disagreement(s) with the parameter table" % len(failures)
print("%d parameters agree across Core, VTK, the plug-in XML, the scene file and %s" % (n, doc_path))
