"""pvpython test: the plug-in on `mpirun -np N pvserver` for N = 1, 2 and 4 gives the same results.

Saliency of coffee.png opened with the PNG reader (point data, split by ranks) and with the GDAL
reader (cell data, cannot be split), each rank's piece fetched on its own: within 1e-5 of the
field's maximum of the 1-rank field. Edge Tracer, NURBS Fit, Generalized Cylinder, Symmetric
Surfaces and Monocle Scene Model (serial filters: they run on rank 0 with all the data, empty on
the other ranks, ParaView's convention): the same points, bit for bit, and nothing on rank 1.

usage: pvpython TestPluginParallel.py MPIEXEC PVSERVER PLUGIN.so PHOTO.png SCENE.json
"""
import math
import os
import socket
import subprocess
import sys
import time

from paraview import servermanager as sm
from paraview.simple import (Connect, Delete, Disconnect, GetSources, LoadPlugin, OpenDataFile,
                             PNGSeriesReader, ProgrammableSource)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plugincurves  # noqa: E402 (the shared curves, beside this script)

mpiexec, pvserver, plugin, photo, scene = sys.argv[1:6]
SEEDS = [300, 16, 290, 381, 80, 169, 478, 169]  # README's clicks on the coffee photo
# not JunctionSaliency: a ratio λ1λ2/(λ1+λ2)² that float rounding moves anywhere in [0, 1/4]
# where both eigenvalues are near 0
MAPS = ("Lambda1", "Lambda2", "CurveSaliency")






def start_server(ranks):
    with socket.socket() as s:  # a free port on loopback
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    command = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), pvserver,
               "--force-offscreen-rendering", "--server-port=%d" % port]
    # pvpython is an MPI singleton itself: its Open MPI variables would make mpirun fail
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_", "HYDRA_", "PMI_"))}
    server = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True, env=env)
    deadline = time.time() + 120
    output = []
    while time.time() < deadline:
        line = server.stdout.readline()
        output.append(line)
        if "Accepting connection" in line or not line and server.poll() is not None:
            break
    assert server.poll() is None, "mpirun -np %d pvserver did not start:\n%s" % (
        ranks, "".join(output))
    return server, port


def stop_server(server):
    server.terminate()
    try:
        server.wait(timeout=30)
    except subprocess.TimeoutExpired:
        server.kill()
        server.wait()


def image_field(proxy, ranks):
    """The whole field assembled from each rank's piece: {name: {(i, j): value}}, the pieces'
    extents, and the grid's kind (points or cells)."""
    field = {name: {} for name in MAPS}
    extents = []
    for rank in range(ranks):
        piece = sm.Fetch(proxy, rank) if ranks > 1 else sm.Fetch(proxy)
        ext = piece.GetExtent()
        extents.append(ext)
        cells = piece.GetCellData().GetArray("CurveSaliency") is not None
        data = piece.GetCellData() if cells else piece.GetPointData()
        shrink = 1 if cells else 0
        width = ext[1] - ext[0] + 1 - shrink
        for name in MAPS:
            array = data.GetArray(name)
            assert array is not None, (rank, name, ext)
            target = field[name]
            for k in range(array.GetNumberOfTuples()):
                target[(ext[0] + k % width, ext[2] + k // width)] = array.GetValue(k)
    return field, extents


def points_of(data):
    p = data.GetPoints()
    return [] if p is None else [p.GetPoint(i) for i in range(p.GetNumberOfPoints())]


def polydata(proxy, ranks, port=0):
    """All the points (gathered from every rank) and, on N > 1 ranks, rank 1's point count."""
    whole = sm.Fetch(proxy, idx=port)
    others = sm.Fetch(proxy, 1, idx=port).GetNumberOfPoints() if ranks > 1 else 0
    return points_of(whole), others


def log(*args):
    print(*args, flush=True)


def run(ranks):
    server, port = start_server(ranks)
    try:
        connection = Connect("localhost", port)
        assert connection is not None and sm.ActiveConnection.IsRemote()
        pieces = sm.ActiveConnection.GetNumberOfDataPartitions()
        assert pieces == ranks, (pieces, ranks)
        LoadPlugin(plugin, remote=True, ns=globals())
        results = {}
        png = PNGSeriesReader(FileNames=[photo])
        gdal = OpenDataFile(photo)
        assert gdal.GetXMLName() == "GDALRasterReader", gdal.GetXMLName()
        for name, reader in (("png", png), ("gdal", gdal)):
            saliency = Saliency(Input=reader)  # noqa: F821 (defined by LoadPlugin)
            # explicit: a new filter's default array may come from the active source's output
            saliency.PhotoArray = ["POINTS", "PNGImage"] if name == "png" else ["CELLS", "Elevation"]
            saliency.UpdatePipeline()
            results["saliency " + name] = image_field(saliency, ranks)
            log("%d ranks: saliency of the %s reader fetched" % (ranks, name))
        saliency = Saliency(Input=png)  # noqa: F821
        saliency.PhotoArray = ["POINTS", "PNGImage"]
        tracer = EdgeTracer(Input=saliency)  # noqa: F821
        tracer.SeedPoints = SEEDS
        tracer.UpdatePipeline()
        results["Edge Tracer"] = polydata(tracer, ranks)
        log("%d ranks: Edge Tracer fetched" % ranks)
        fit = NURBSFit(Input=tracer)  # noqa: F821
        fit.Tolerance = 0.5
        fit.UpdatePipeline()
        results["NURBS Fit"] = polydata(fit, ranks)
        log("%d ranks: NURBS Fit fetched" % ranks)
        curves = ProgrammableSource()
        curves.OutputDataSetType = "vtkPolyData"
        curves.Script = plugincurves.CYLINDER_SCRIPT
        cfit = NURBSFit(Input=curves)  # noqa: F821
        cfit.Tolerance = 0.05
        cylinder = GeneralizedCylinder(Input=cfit, Photo=png)  # noqa: F821
        cylinder.RingResolution = 24
        cylinder.Attachments = [1, 0]
        cylinder.UpdatePipeline()
        results["Generalized Cylinder"] = polydata(cylinder, ranks)
        log("%d ranks: Generalized Cylinder fetched" % ranks)
        house = ProgrammableSource()
        house.OutputDataSetType = "vtkPolyData"
        house.Script = plugincurves.HOUSE_SCRIPT
        hfit = NURBSFit(Input=house)  # noqa: F821
        hfit.Tolerance = 0.01
        symmetric = SymmetricSurfaces(Input=hfit)  # noqa: F821
        symmetric.SymmetricPairs = [0, 5, 1, 6, 2, 7]
        symmetric.SurfaceCurves = [0, 0, 0, 1, 0, 2, 0, 3, 0, 4, 1, 1, 1, 8, 1, 6, 1, 9]
        symmetric.PlaneAngle = 45
        symmetric.UpdatePipeline()
        results["Symmetric Surfaces"] = polydata(symmetric, ranks)
        log("%d ranks: Symmetric Surfaces fetched" % ranks)
        model = MonocleSceneModel(FileName=scene)  # noqa: F821
        model.UpdatePipeline()
        results["Scene Model"] = polydata(model, ranks)
        log("%d ranks: Scene Model fetched" % ranks)
        for proxy in list(GetSources().values()):
            Delete(proxy)
        Disconnect()
        return results
    finally:
        stop_server(server)


reference = run(1)
for name in ("Edge Tracer", "NURBS Fit", "Generalized Cylinder", "Symmetric Surfaces",
             "Scene Model"):
    assert len(reference[name][0]) > 0, name
print("1 rank: %d traced points, %d model points" % (len(reference["Edge Tracer"][0]),
                                                     len(reference["Scene Model"][0])))
failures = []
for ranks in (2, 4):
    results = run(ranks)
    for name in ("saliency png", "saliency gdal"):
        whole, _ = reference[name]
        field, extents = results[name]
        top = max(abs(v) for v in whole["Lambda1"].values())
        worst = 0.0
        for m in MAPS:
            if set(field[m]) != set(whole[m]):
                failures.append("%s, %d ranks: %s covers %d pixels, not %d (pieces %s)" % (
                    name, ranks, m, len(field[m]), len(whole[m]), extents))
                worst = math.inf
                break
            worst = max(worst, max(abs(field[m][k] - v) for k, v in whole[m].items()))
        print("%s, %d ranks: pieces %s, max |difference| %.3g (field max %.3g)" % (
            name, ranks, extents, worst, top))
        if not worst <= 1e-5 * top:
            failures.append("%s, %d ranks: max difference %g > 1e-5 x %g" % (
                name, ranks, worst, top))
    for name in ("Edge Tracer", "NURBS Fit", "Generalized Cylinder", "Symmetric Surfaces",
                 "Scene Model"):
        points, on_rank_1 = results[name]
        same = points == reference[name][0]
        print("%s, %d ranks: %d points (1 rank: %d), identical: %s, on rank 1: %d" % (
            name, ranks, len(points), len(reference[name][0]), same, on_rank_1))
        if not same:
            failures.append("%s, %d ranks: not the 1-rank result" % (name, ranks))
        if on_rank_1:
            failures.append("%s, %d ranks: %d points on rank 1 (serial: rank 0 only)" % (
                name, ranks, on_rank_1))
assert not failures, "\n".join(failures)
print("1, 2 and 4 ranks agree")
