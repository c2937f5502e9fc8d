"""pvpython: the plugin loads, FlowVolume runs with documented defaults and
gives the arrays; bad input reports an error and leaves the pipeline usable."""
import sys

from paraview import servermanager
from paraview.simple import *

plugin = sys.argv[1]
LoadPlugin(plugin, ns=globals())


def fail(msg):
    print("FAILED:", msg)
    sys.exit(1)


src = AnalyticFlow(Dimensions=[32, 32, 32])
src.UpdatePipeline()
fv = FlowVolume(Input=src)
# Defaults come from the field: the centre of its bounds, 5% of its extent.
if list(fv.SeedCenter) != [0.5, 0.5, 0.5] or abs(fv.SeedRadius - 0.05) > 1e-12:
    fail("defaults %s %s" % (list(fv.SeedCenter), fv.SeedRadius))
if list(fv.Vectors) != ["POINTS", "Velocity"]:
    fail("vectors default %s" % list(fv.Vectors))
if fv.TimeStep != 0.05 or fv.NumberOfSteps != 20 or fv.Integrator != "Dormand-Prince 5(4)":
    fail("integration defaults")
fv.SeedCenter = [0.35, 0.45, 0.4]
fv.SeedRadius = 0.04
fv.NumberOfSteps = 10
fv.UpdatePipeline()
out = servermanager.Fetch(fv)
print(out.GetClassName(), out.GetNumberOfPoints(), "points,", out.GetNumberOfCells(), "tets")
if out.GetClassName() != "vtkUnstructuredGrid" or out.GetNumberOfCells() == 0:
    fail("no flow volume")
for name in ("Time", "StepIndex", "VertexState"):
    if out.GetPointData().GetArray(name) is None:
        fail("point array %s missing" % name)
for name in ("StepIndex", "Volume", "DensityScale"):
    if out.GetCellData().GetArray(name) is None:
        fail("cell array %s missing" % name)
for name in ("VelocityEvaluations", "Splits", "FrozenVertices", "DroppedTets", "InvertedTets",
             "RejectedSubSteps"):
    if out.GetFieldData().GetArray(name) is None:
        fail("field data %s missing" % name)
n1 = out.GetNumberOfCells()

# Changing the seed re-executes.
fv.SeedRadius = 0.02
fv.Integrator = "Runge-Kutta 4"
fv.UpdatePipeline()
out2 = servermanager.Fetch(fv)
if out2.GetNumberOfCells() == 0 or out2.GetPoints().GetBounds() == out.GetPoints().GetBounds():
    fail("the filter did not re-execute")

# Bad input: a field without vectors. An error, an empty output, and the
# pipeline still works afterwards.
wavelet = Wavelet()
bad = FlowVolume(Input=wavelet)
bad.UpdatePipeline()
if servermanager.Fetch(bad).GetNumberOfCells() != 0:
    fail("output from a field without vectors")
fv.NumberOfSteps = 5
fv.UpdatePipeline()
if servermanager.Fetch(fv).GetNumberOfCells() == 0:
    fail("pipeline unusable after bad input")
print("OK")
