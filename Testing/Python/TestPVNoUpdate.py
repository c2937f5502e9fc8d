"""pvpython: the filter made on an input that has not run yet.

`FlowVolume(Input=source)` before the source ran: ParaView's domains know
no arrays and no bounds. The Vectors property is then ['', ...] (no name):
the filter chooses the vectors itself, as when none is named; the Seed
Radius domain leaves the radius at 0 (ParaView's own bounds domain would
give -0.1), which the filter takes as 5% of the field's largest extent.
Checked: the property values, a flow volume built (tets > 0, no error),
the seed's circumradius = 5% of the extent, and the same flow volume as
the one made after UpdatePipeline (where the domains set the same radius).
The Seed Center stays at the origin (documented): the test sets it."""
import sys

from paraview import servermanager
from paraview.simple import *

sys.path.insert(0, sys.argv[2])
from fvtestmessages import Messages  # noqa: E402

LoadPlugin(sys.argv[1], ns=globals())
messages = Messages()


def fail(msg):
    print("FAILED:", msg)
    sys.exit(1)


def build(update_first):
    src = AnalyticFlow(FlowType="Rotation", ModelBounds=[-1, 1, -1, 1, 0, 4])
    if update_first:
        src.UpdatePipeline()
    fv = FlowVolume(Input=src)
    messages.watch(fv.GetClientSideObject())
    radius = fv.SeedRadius
    fv.SeedCenter = [0.5, 0.0, 2.0]
    fv.TimeStep = 0.05
    fv.NumberOfSteps = 10
    fv.UpdatePipeline()
    out = servermanager.Fetch(fv)
    return radius, list(fv.Vectors), out


radius, vectors, out = build(False)
if radius != 0.0:
    fail("Seed Radius before the input ran is %r, not 0" % radius)
if vectors[-1] not in ("", None):
    fail("Vectors before the input ran: %r" % vectors)
if messages.errors:
    fail("errors: %s" % messages.errors)
n = out.GetNumberOfCells()
if n == 0:
    fail("no flow volume built before the input ran")
# The seed's vertices are the first points (S0); their largest distance from
# the centre is the circumradius: 5% of the largest extent (4).
pts = out.GetPoints()
c = (0.5, 0.0, 2.0)
r = 0.0
for i in range(out.GetNumberOfPoints()):
    if out.GetPointData().GetArray("StepIndex").GetValue(i) != 0:
        continue
    p = pts.GetPoint(i)
    r = max(r, sum((p[k] - c[k]) ** 2 for k in range(3)) ** 0.5)
if abs(r - 0.2) > 1e-9:
    fail("seed circumradius %.12g, not 5%% of the extent (0.2)" % r)
radius2, vectors2, out2 = build(True)
if abs(radius2 - 0.2) > 1e-12:
    fail("Seed Radius after UpdatePipeline is %r, not 0.2" % radius2)
if out2.GetNumberOfCells() != n or out2.GetNumberOfPoints() != out.GetNumberOfPoints():
    fail("before/after UpdatePipeline differ: %d/%d tets" % (n, out2.GetNumberOfCells()))
worst = max(
    max(abs(a - b) for a, b in zip(out.GetPoint(i), out2.GetPoint(i)))
    for i in range(out.GetNumberOfPoints()))
if worst != 0.0:
    fail("before/after UpdatePipeline: points differ by %g" % worst)
print("ok: %d tets, seed radius %.3g, the same flow volume as after UpdatePipeline" % (n, r))
