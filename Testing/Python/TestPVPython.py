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
# Time step and steps from the field (0: automatic): the seed moves 1% of the
# diagonal per step at the speed near it, 100 steps cross the domain.
if fv.TimeStep != 0 or fv.NumberOfSteps != 0 or fv.Integrator != "Dormand-Prince 5(4)":
    fail("integration defaults")
fv.UpdatePipeline()
auto = servermanager.Fetch(fv)
used = [auto.GetFieldData().GetArray(n).GetTuple1(0) for n in
        ("TimeStepUsed", "NumberOfStepsUsed", "ProbeSpeed")]
print("automatic: time step %g, %d steps, probe speed %g" % tuple(used))
if not (used[0] > 0 and used[1] == 100 and abs(used[0] * used[2] - 0.01 * 3 ** 0.5) < 1e-12):
    fail("automatic scales %s" % used)
fv.TimeStep = 0.05  # the rest as before the automatic scales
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

# Changing the seed origin (what the plane widget does) re-executes.
fv.SeedCenter = [0.36, 0.45, 0.4]
fv.UpdatePipeline()
moved = servermanager.Fetch(fv)
if moved.GetNumberOfCells() == 0 or moved.GetPoints().GetBounds() == out.GetPoints().GetBounds():
    fail("moving the seed origin did not re-execute")
fv.SeedCenter = [0.35, 0.45, 0.4]

# Changing the seed re-executes.
fv.SeedRadius = 0.02
fv.Integrator = "Runge-Kutta 4"
fv.UpdatePipeline()
out2 = servermanager.Fetch(fv)
if out2.GetNumberOfCells() == 0 or out2.GetPoints().GetBounds() == out.GetPoints().GetBounds():
    fail("the filter did not re-execute")

# A flow volume made while another is the active source: its default vectors
# are its input's, never a field-data array (SeedNormal) of the active one.
SetActiveSource(fv)
other = FlowVolume(Input=src)
if list(other.Vectors) != ["POINTS", "Velocity"]:
    fail("a second flow volume's default vectors: %s" % list(other.Vectors))
Delete(other)

# A seed source from the list (a plane) instead of the built-in polygon.
fv2 = FlowVolume(Input=src, Vectors=["POINTS", "Velocity"], TimeStep=0.05)
fv2.SeedType = "Source"
fv2.SeedSource.Origin = [0.35, 0.55, 0.1]
fv2.SeedSource.Point1 = [0.45, 0.55, 0.1]
fv2.SeedSource.Point2 = [0.35, 0.65, 0.1]
fv2.SeedSource.XResolution = 4
fv2.SeedSource.YResolution = 4
fv2.NumberOfSteps = 5
fv2.UpdatePipeline()
if servermanager.Fetch(fv2).GetNumberOfCells() == 0:
    fail("no flow volume from a plane seed source")
Delete(fv2)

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

# The "Flow Volume" representation: the filter's default in a render view,
# its smoke properties, an image against a baseline, and puffs that follow
# the view time without re-executing the filter.
import os
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

baseline_dir, temp_dir = sys.argv[2], sys.argv[3]
os.makedirs(temp_dir, exist_ok=True)
fv.NumberOfSteps = 40
fv.SeedCenter = [0.4, 0.6, 0.05]
fv.SeedRadius = 0.04
fv.TimeStep = 0.06
fv.Integrator = "Dormand-Prince 5(4)"
view = CreateView("RenderView")
view.ViewSize = [400, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.1, 0.1, 0.14]
disp = Show(fv, view)
if disp.Representation != "Flow Volume":
    fail("default representation %s" % disp.Representation)
seed_disp = Show(OutputPort(fv, 1), view)
if seed_disp.Representation != "Wireframe":
    fail("seed output representation %s" % seed_disp.Representation)
seed = servermanager.Fetch(fv, None, 1) if False else fv.GetClientSideObject().GetOutputDataObject(1)
if seed.GetNumberOfPolys() == 0:
    fail("the seed output is empty")
for name in ("SmokeColor", "Tau", "CompositeMode", "Compressible", "Puffs", "PuffPeriod",
             "PuffDutyCycle", "PuffPhase", "PuffSpeed"):
    if disp.GetProperty(name) is None:
        fail("representation property %s missing" % name)
disp.SmokeColor = [1.0, 0.55, 0.15]
disp.Tau = 12.0
view.CameraPosition = [1.0, -0.2, 0.7]
view.CameraFocalPoint = [0.6, 0.65, 0.06]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera(False)


def compare(name):
    png = os.path.join(temp_dir, name + ".png")
    SaveScreenshot(png, view, ImageResolution=[400, 300])
    t = vtkTesting()
    for a in ("-V", os.path.join(baseline_dir, name + ".png"), "-T", temp_dir):
        t.AddArgument(a)
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    return t.RegressionTest(r, 0.05)


if compare("TestPVPythonFlowVolume") != vtkTesting.PASSED:
    fail("the Flow Volume representation differs from its baseline")

producer = fv.GetClientSideObject()
before = producer.GetOutputDataObject(0).GetMTime()
disp.Puffs = 1
disp.PuffPeriod = 8
disp.PuffSpeed = 4.0
view.ViewTime = 0.0
png0 = os.path.join(temp_dir, "puffs0.png")
SaveScreenshot(png0, view, ImageResolution=[400, 300])
view.ViewTime = 1.0
if compare("TestPVPythonFlowVolumePuffs") != vtkTesting.PASSED:
    fail("puffs at time 1 differ from their baseline")
if producer.GetOutputDataObject(0).GetMTime() != before:
    fail("the filter re-executed for a puff phase change")
r0, r1 = vtkPNGReader(), vtkPNGReader()
r0.SetFileName(png0)
r1.SetFileName(os.path.join(temp_dir, "TestPVPythonFlowVolumePuffs.png"))
r0.Update()
r1.Update()
a0, a1 = r0.GetOutput().GetPointData().GetScalars(), r1.GetOutput().GetPointData().GetScalars()
if all(a0.GetValue(i) == a1.GetValue(i) for i in range(a0.GetNumberOfValues())):
    fail("the puffs did not move with the view time")
# Suspend Smoke While Interacting: no smoke in interactive renders (the
# paper's option for faster interaction), smoke again in still renders.
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
disp.Puffs = 0
disp.SuspendWhileInteracting = 1
rw = view.GetRenderWindow()


def smoke_pixels():
    w, h = rw.GetSize()
    px = vtkUnsignedCharArray()
    rw.GetPixelData(0, 0, w - 1, h - 1, 0, px, 0)
    # orange smoke, not the white seed wireframe
    return sum(1 for i in range(0, px.GetNumberOfValues(), 3)
               if px.GetValue(i) > 120 and px.GetValue(i + 2) < 90)


view.InteractiveRender()
moving = smoke_pixels()
Render(view)
still = smoke_pixels()
print("smoke pixels: %d while interacting, %d still" % (moving, still))
if moving != 0 or still == 0:
    fail("SuspendWhileInteracting")
print("OK (representation)")
