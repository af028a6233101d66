"""paraview --script test (the GUI, through Utilities/paraview.sh): the GUI's Python finds
ParaView's module in the SDK and loads the plug-in. The GUI's exit code does not tell a failed
script, so the script writes what it found to OUT, which the test command checks.

usage: paraview --script=TestPluginGuiPython.py --exit, with MONOCLE_GUI_PLUGIN=PLUGIN.so and MONOCLE_GUI_OUT=OUT
"""
import os

import paraview
from paraview import servermanager as sm
from paraview.simple import LoadPlugin

plugin, out = os.environ["MONOCLE_GUI_PLUGIN"], os.environ["MONOCLE_GUI_OUT"]
LoadPlugin(plugin, remote=False, ns=globals())
pxm = sm.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
found = pxm.GetPrototypeProxy("filters", "MonocleSaliency") is not None
with open(out, "w") as f:
    f.write("%s %s\n" % (os.path.realpath(paraview.__file__), "Saliency" if found else "none"))
