"""The Flow Volume filter's field input in ParaView (pvpython; issue 14,
items 4 and 6).

- The Vectors property's default (vtkSMFlowVolumeVectorsDomain): Velocity
  over the active Momentum; a neutral "Result" over "Normals"; the active
  neutral array kept where none is named as a velocity; the real PLOT3D
  combustor (PLOT3DReader, Functions 200 and 110: Momentum is its active
  vectors) starts on Velocity (skipped when the data is absent). The stock
  ArrayListDomain picks Momentum and Normals there.
- SlabThickness: an advanced property, default 0; a 2D image (Plane-like
  Wavelet slice) is an error without it and gives a flow volume with it,
  whose field data says the slab.

    pvpython TestPVFieldInput.py <FlowVolumes.so> [<data folder>]
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

plugin = sys.argv[1]
data = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..", "..",
                                                          "shared", "data")
LoadPlugin(plugin, ns=globals())

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


def arrays(*pairs):
    """A Wavelet with 3-component point arrays made by Calculators, in order:
    the last one is the active vectors."""
    src = Wavelet(WholeExtent=[-4, 4, -4, 4, -4, 4])
    for name, expr in pairs:
        src = Calculator(Input=src, ResultArrayName=name, Function=expr)
    src.UpdatePipeline()
    return src


src = arrays(("Velocity", "iHat+0.1*jHat"), ("Momentum", "2*iHat"))
fv = FlowVolume(Input=src)
check(list(fv.Vectors) == ["POINTS", "Velocity"], "Velocity before the active Momentum: %s" % fv.Vectors)
src = arrays(("Normals", "kHat"), ("Result", "jHat"), ("Normals", "kHat"))
fv = FlowVolume(Input=src)
check(list(fv.Vectors) == ["POINTS", "Result"], "Result before the active Normals: %s" % fv.Vectors)
src = arrays(("Normals", "kHat"), ("flow", "jHat"))
fv = FlowVolume(Input=src)
check(list(fv.Vectors) == ["POINTS", "flow"], "the active neutral 'flow' kept: %s" % fv.Vectors)

comb = os.path.join(data, "combustor")
if os.path.isfile(os.path.join(comb, "combxyz.bin")):
    r = PLOT3DReader(FileName=os.path.join(comb, "combxyz.bin"),
                     QFileName=[os.path.join(comb, "combq.bin")], Functions=[200, 110])
    r.UpdatePipeline()
    fv = FlowVolume(Input=r)
    check(list(fv.Vectors) == ["POINTS", "Velocity"], "PLOT3D combustor starts on Velocity: %s" % fv.Vectors)
    fv.Vectors = ["POINTS", "Momentum"]
    check(list(fv.Vectors) == ["POINTS", "Momentum"], "an explicit choice stays")
else:
    print("skipped: the PLOT3D combustor is not in", comb)

# SlabThickness.
flat = Wavelet(WholeExtent=[-5, 5, -5, 5, 0, 0])
flat = Calculator(Input=flat, ResultArrayName="Velocity", Function="-coordsY*iHat+coordsX*jHat")
flat.UpdatePipeline()
fv = FlowVolume(Input=flat, SeedCenter=[3.0, 0.0, 0.0], SeedRadius=0.2, NumberOfSteps=5)
prop = fv.GetProperty("SlabThickness")
check(prop is not None and prop.SMProperty.GetPanelVisibility() == "advanced" and fv.SlabThickness == 0.0,
      "SlabThickness: advanced, default 0")
fv.UpdatePipeline()
check(servermanager.Fetch(fv).GetNumberOfCells() == 0, "2D image without the slab: nothing")
fv.SlabThickness = 1.0
fv.UpdatePipeline()
out = servermanager.Fetch(fv)
fd = out.GetFieldData()
check(out.GetNumberOfCells() > 0 and fd.GetArray("SlabThickness") is not None and
      fd.GetArray("SlabThickness").GetValue(0) == 1.0,
      "2D image with SlabThickness 1: %d tets, field data says the slab" % out.GetNumberOfCells())

if failures:
    print("%d FAILED" % len(failures))
    sys.exit(1)
print("all passed")
