"""pvpython test: a pvserver started here on loopback loads the plug-in (REQUIRED_ON_SERVER), the
client runs "Monocle Scene Model" on the bundled blox scene remotely and fetches the model.

usage: pvpython TestPluginRemote.py PVSERVER PLUGIN.so SCENE
"""
import socket
import subprocess
import sys
import time

from paraview import servermanager as sm
from paraview.simple import Connect, Disconnect, LoadPlugin

pvserver, plugin, scene = sys.argv[1:4]
with socket.socket() as s:  # a free port on loopback
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
server = subprocess.Popen([pvserver, "--force-offscreen-rendering", "--server-port=%d" % port],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
try:
    deadline = time.time() + 60
    while time.time() < deadline:
        line = server.stdout.readline()
        if "Accepting connection" in line or not line and server.poll() is not None:
            break
    assert server.poll() is None, "pvserver did not start"
    connection = Connect("localhost", port)
    assert connection is not None and sm.ActiveConnection.IsRemote()
    LoadPlugin(plugin, remote=True, ns=globals())
    model = MonocleSceneModel(FileName=scene)  # noqa: F821 (defined by LoadPlugin)
    model.UpdatePipeline()
    data = sm.Fetch(model)
    assert data.GetNumberOfPolys() >= 6, data.GetNumberOfPolys()
    assert data.GetPointData().GetArray("TextureCoordinates") is not None
    print("remote pvserver on port %d: %d triangles fetched" % (port, data.GetNumberOfPolys()))
    Disconnect()
finally:
    server.terminate()
    try:
        server.wait(timeout=20)
    except subprocess.TimeoutExpired:
        server.kill()
