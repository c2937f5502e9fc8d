"""The shipped state file (Examples/tornado.pvsm) loads with the plugin and
shows the tornado's flow volume as smoke."""
import sys

from paraview import servermanager
from paraview.simple import *

LoadPlugin(sys.argv[1], ns=globals())
LoadState(sys.argv[2])
fv = FindSource("FlowVolume")
if fv is None:
    print("FAILED: no FlowVolume in the state")
    sys.exit(1)
view = GetActiveViewOrCreate("RenderView")
display = GetDisplayProperties(fv, view)
tets = servermanager.Fetch(fv).GetNumberOfCells()
print("state: %d tets, representation %s" % (tets, display.Representation))
if tets < 1000 or display.Representation != "Flow Volume":
    print("FAILED: the state's flow volume")
    sys.exit(1)
Render(view)
print("OK")
