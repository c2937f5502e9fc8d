"""pvpython: a failed run draws nothing, and the next good run draws its own
smoke. A good flow volume is rendered; a bad parameter (Time Step -1) makes an
error and an empty output, and the render then has no smoke; a good run with
other parameters then draws the same image as a new filter with those
parameters (not the smoke from before the error)."""
import os
import sys

from paraview.simple import *

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fvtestmessages import Messages  # noqa: E402

plugin = sys.argv[1]
LoadPlugin(plugin, ns=globals())


def fail(msg):
    print("FAILED:", msg)
    sys.exit(1)


def make_view():
    view = CreateView("RenderView")
    view.ViewSize = [400, 300]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    Render(view)  # the first render resets the camera: before it is set
    return view


def pixels(view):
    """The view's image, from a fixed camera, as (lit pixel count, bytes)."""
    view.CameraPosition = [1.0, -0.2, 0.7]
    view.CameraFocalPoint = [0.6, 0.65, 0.06]
    view.CameraViewUp = [0, 0, 1]
    view.CameraViewAngle = 30
    Render(view)
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    grab = vtkWindowToImageFilter()
    grab.SetInput(view.GetRenderWindow())
    grab.ReadFrontBufferOff()
    grab.Update()
    scalars = grab.GetOutput().GetPointData().GetScalars()
    values = [scalars.GetValue(i) for i in range(scalars.GetNumberOfValues())]
    comps = scalars.GetNumberOfComponents()
    lit = sum(1 for i in range(0, len(values), comps) if max(values[i:i + 3]) > 8)
    return lit, bytes(values)


src = AnalyticFlow(Dimensions=[32, 32, 32])
src.UpdatePipeline()
params = dict(SeedCenter=[0.4, 0.6, 0.05], SeedRadius=0.04, NumberOfSteps=40, TimeStep=0.06)
fv = FlowVolume(Input=src, Vectors=["POINTS", "Velocity"], **params)
messages = Messages(fv.GetClientSideObject())
view = make_view()
disp = Show(fv, view)
disp.Tau = 12.0
seed_disp = Show(OutputPort(fv, 1), view)
seed_disp.Visibility = 0  # the smoke alone is measured

good, _ = pixels(view)
print("good run:", good, "lit pixels")
if good < 2000:
    fail("the good run drew no smoke (%d lit pixels)" % good)

# 1. A bad parameter: an error, an empty output, no smoke.
fv.TimeStep = -1.0
bad, _ = pixels(view)
print("failed run:", bad, "lit pixels;", len(messages.errors), "error(s)")
if not any("TimeStep" in e for e in messages.errors):
    fail("no error about the Time Step: %s" % messages.errors)
if fv.GetDataInformation().GetNumberOfCells() != 0:
    fail("the failed run's output has cells")
if bad != 0:
    fail("the failed run still draws smoke (%d lit pixels)" % bad)
# The seed output is empty too.
seed_disp.Visibility = 1
seed_lit, _ = pixels(view)
if seed_lit != 0:
    fail("the failed run still draws the seed (%d lit pixels)" % seed_lit)
seed_disp.Visibility = 0

# 2. Good again, with other parameters: the image of a new filter with them.
fv.TimeStep = 0.06
fv.NumberOfSteps = 25
again, image = pixels(view)
print("good run after the error:", again, "lit pixels")
params["NumberOfSteps"] = 25
ref = FlowVolume(Input=src, Vectors=["POINTS", "Velocity"], **params)
ref_view = make_view()
ref_disp = Show(ref, ref_view)
ref_disp.Tau = 12.0
ref_lit, ref_image = pixels(ref_view)
print("new filter with the same parameters:", ref_lit, "lit pixels")
if again < 2000 or image != ref_image:
    fail("the run after the error does not draw its own smoke (%d against %d lit pixels)"
         % (again, ref_lit))

# 3. Another failure, from the seed source: a plane outside the field.
fv.SeedType = "Source"
fv.SeedSource.Origin = [5.0, 5.0, 5.0]
fv.SeedSource.Point1 = [5.1, 5.0, 5.0]
fv.SeedSource.Point2 = [5.0, 5.1, 5.0]
outside, _ = pixels(view)
print("seed outside the field:", outside, "lit pixels")
if outside != 0:
    fail("a seed outside the field still draws smoke (%d lit pixels)" % outside)
print("OK")
