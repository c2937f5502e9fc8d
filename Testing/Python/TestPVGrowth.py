"""pvpython: growing smoke through the "Flow Volume" representation.

Grow Smoke on, the view time (ParaView's animation time) sets the growth
time G = (Growth Start + Growth Speed x time) x the largest |Time| (default
units): at time 0.25, 0.5 and 1 the image differs from the one before, the
filter does not re-execute (its output's MTime stays), the mapper uploads no
geometry (its upload counter stays), the mapper's growth time is the
documented one, and time 1 (the default speed) shows the whole flow volume
(the image without growth). The property names are those of the user guide;
bad values are refused with an error. Then a path volume of an unsteady
Analytic Flow (its time steps walked): the smoke grows with the view time,
the filter does not run again and the mapper uploads nothing."""
import math
import sys

from paraview import servermanager
from paraview.simple import *
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray

LoadPlugin(sys.argv[1], ns=globals())
# The wrapped rendering module (argv[2]: its directory), for the mapper's
# upload counter: the plugin's representation class itself is not wrapped.
sys.path.insert(0, sys.argv[2])
from flowvolumes.FlowVolumesRendering import vtkFlowVolumeMapper  # noqa: E402


def fail(msg):
    print("FAILED:", msg)
    sys.exit(1)


src = AnalyticFlow(Dimensions=[32, 32, 32])
fv = FlowVolume(Input=src, Vectors=["POINTS", "Velocity"], SeedCenter=[0.4, 0.6, 0.05],
                SeedRadius=0.04, NumberOfSteps=40, TimeStep=0.06)
view = CreateView("RenderView")
view.ViewSize = [400, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
disp = Show(fv, view)
disp.Tau = 12.0
view.CameraPosition = [1.0, -0.2, 0.7]
view.CameraFocalPoint = [0.6, 0.65, 0.06]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera(False)
for name, default in (("GrowSmoke", 0), ("GrowthStart", 0.0), ("GrowthSpeed", 1.0),
                      ("GrowthUnits", "Fraction Of Largest Time")):
    p = disp.GetProperty(name)
    if p is None:
        fail("representation property %s missing" % name)
    if getattr(disp, name) != default:
        fail("%s default %s, not %s" % (name, getattr(disp, name), default))

rep = disp.GetClientSideObject().GetActiveRepresentation()  # the Flow Volume one
mapper = rep.GetActiveVolumeMapper()
if rep.GetClassName() != "vtkFlowVolumeRepresentation" or not isinstance(mapper, vtkFlowVolumeMapper):
    fail("the active representation is a %s, its mapper a %s"
         % (rep.GetClassName(), mapper.GetClassName()))
producer = fv.GetClientSideObject()
rw = view.GetRenderWindow()


def pixels():
    Render(view)
    w, h = rw.GetSize()
    px = vtkUnsignedCharArray()
    rw.GetPixelData(0, 0, w - 1, h - 1, 0, px, 0)
    return [px.GetValue(i) for i in range(px.GetNumberOfValues())]


def smoke(px):
    return sum(1 for i in range(0, len(px), 3) if px[i] > 40)


view.ViewTime = 0.0
whole = pixels()
largest = max(abs(v) for v in producer.GetOutputDataObject(0).GetPointData().GetArray("Time").GetRange())
disp.GrowSmoke = 1
previous = pixels()
uploads = mapper.GetNumberOfUploads()
mtime = producer.GetOutputDataObject(0).GetMTime()
print("largest |Time| %g; %d smoke pixels without growth, %d at time 0; %d uploads"
      % (largest, smoke(whole), smoke(previous), uploads))
for t in (0.25, 0.5, 1.0):
    view.ViewTime = t
    px = pixels()
    changed = sum(1 for a, b in zip(previous, px) if a != b)
    print("time %g: growth time %g, %d smoke pixels, %d values changed, %d uploads"
          % (t, mapper.GetGrowthTime(), smoke(px), changed, mapper.GetNumberOfUploads()))
    if abs(mapper.GetGrowthTime() - t * largest) > 1e-12 * largest:
        fail("growth time %g at view time %g, not %g" % (mapper.GetGrowthTime(), t, t * largest))
    if changed == 0 or smoke(px) <= smoke(previous):
        fail("the smoke did not grow from time %g" % t)
    if mapper.GetNumberOfUploads() != uploads:
        fail("a view time change uploaded geometry")
    if producer.GetOutputDataObject(0).GetMTime() != mtime:
        fail("the filter re-executed for a view time change")
    previous = px
worst = max(abs(a - b) for a, b in zip(previous, whole))
print("time 1 against no growth: max difference %d/255" % worst)
if worst > 1:
    fail("the fully grown smoke is not the whole smoke")

# Time units: Growth Start 0.6 (Time units), speed 0: G = 0.6 at any time.
disp.GrowthUnits = "Time"
disp.GrowthStart = 0.6
disp.GrowthSpeed = 0.0
pixels()
if mapper.GetGrowthTime() != 0.6 or mapper.GetNumberOfUploads() != uploads:
    fail("Time units: growth time %g" % mapper.GetGrowthTime())

# Bad values: refused with an error, the value stays (the growth time with it).
from vtkmodules.vtkCommonCore import vtkCommand  # noqa: E402
errors = []
rep.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
view.ViewTime = 1.0
disp.GrowthSpeed = float("inf")
disp.GrowthStart = float("nan")
pixels()
print("bad values: %d errors; growth time %g" % (len(errors), mapper.GetGrowthTime()))
if len(errors) != 2 or mapper.GetGrowthTime() != 0.6:
    fail("bad growth values were not refused")

# A path volume of an unsteady flow (a time series: the source's 21 time
# steps walked): the animation moves, the smoke grows, and the filter does
# not run again nor the mapper upload again (it ran and uploaded at every
# frame while the path volume had the input's time steps).
Hide(fv, view)
flow = AnalyticFlow(FlowType="Unsteady Rotation", ModelBounds=[-0.7, 0.7, -0.7, 0.7, 0, 1],
                    Omega=3.0)
path = FlowVolume(Input=flow, Vectors=["POINTS", "Velocity"], VolumeType="PATH_VOLUME",
                  SeedCenter=[0.4, 0.0, 0.1], SeedRadius=0.08, TimeStep=0.02, NumberOfSteps=50)
pdisp = Show(path, view)
pdisp.GrowSmoke = 1
view.CameraPosition = [1.2, -1.6, 1.4]
view.CameraFocalPoint = [0.0, 0.1, 0.4]
view.ResetCamera(False)
view.ViewTime = 0.0
pixels()
prep = pdisp.GetClientSideObject().GetActiveRepresentation()
pmapper = prep.GetActiveVolumeMapper()
pproducer = path.GetClientSideObject()
pout = pproducer.GetOutputDataObject(0)
read = pout.GetFieldData().GetArray("TimeStepsRead")
plargest = max(abs(v) for v in pout.GetPointData().GetArray("Time").GetRange())
if read is None or read.GetValue(0) < 2 or abs(plargest - 1.0) > 1e-9:
    fail("the path volume did not walk the time steps (read %s, largest Time %g)"
         % (read and read.GetValue(0), plargest))
puploads = pmapper.GetNumberOfUploads()
pmtime = pout.GetMTime()
runs = []
pproducer.AddObserver("StartEvent", lambda o, e: runs.append(1))
previous = pixels()
for t in (0.3, 0.5, 1.0):
    view.ViewTime = t
    px = pixels()
    print("path volume, time %g: growth time %g, %d smoke pixels, %d filter runs, %d uploads"
          % (t, pmapper.GetGrowthTime(), smoke(px), len(runs),
             pmapper.GetNumberOfUploads() - puploads))
    if abs(pmapper.GetGrowthTime() - t * plargest) > 1e-12:
        fail("path volume: growth time %g at view time %g" % (pmapper.GetGrowthTime(), t))
    if smoke(px) <= smoke(previous):
        fail("path volume: the smoke did not grow from time %g" % t)
    if runs or pproducer.GetOutputDataObject(0).GetMTime() != pmtime:
        fail("path volume: a view time change ran the filter")
    if pmapper.GetNumberOfUploads() != puploads:
        fail("path volume: a view time change uploaded geometry")
    previous = px
print("OK")
