"""pvpython: one-colour smoke by default, and the smoke while the camera
moves.

1. Show() of a flow volume (with ParaView's automatic colour legends, the
   GUI's default) picks no colour array, so no colour legend is shown, and
   the smoke is drawn; colouring by an array and back to Solid Color draws
   the same smoke (the smoke has one colour: ParaView's guard that hides
   volumes without a colour array must not hide it).
2. Above ParaView's LOD threshold (set to 0 here, so every interactive
   render asks for LOD) an interactive render draws the same smoke as a still
   render, not ParaView's LOD surface (a decimated surface coloured by the
   output's scalars)."""
import sys

from paraview.simple import *
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

LoadPlugin(sys.argv[1], ns=globals())


def fail(msg):
    print("FAILED:", msg)
    sys.exit(1)


def grab(view, rerender=True):
    """The back buffer as it is (no re-render): a list of RGB tuples."""
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(view.GetRenderWindow())
    w2i.ReadFrontBufferOff()
    w2i.SetShouldRerender(rerender)
    w2i.Update()
    s = w2i.GetOutput().GetPointData().GetScalars()
    c = s.GetNumberOfComponents()
    v = [s.GetValue(i) for i in range(s.GetNumberOfValues())]
    return [tuple(v[i:i + 3]) for i in range(0, len(v), c)]


GetSettingsProxy("GeneralSettings").ScalarBarMode = "Automatically show and/or hide color bars"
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
Hide(src, view)
Render(view)

# 1. Solid Color by default: no colour array, no legend, smoke drawn.
view.CameraPosition = [1.0, -0.2, 0.7]
view.CameraFocalPoint = [0.6, 0.65, 0.06]
view.CameraViewUp = [0, 0, 1]
print("default colouring:", list(disp.ColorArrayName), "legend shown:",
      disp.IsScalarBarVisible(view))
if disp.ColorArrayName[1] or disp.IsScalarBarVisible(view):
    fail("the one-colour smoke is coloured by %s with a legend" % list(disp.ColorArrayName))
solid = grab(view)
solid_lit = sum(1 for p in solid if max(p) > 8)
ColorBy(disp, ("POINTS", "Time"))
by_time = grab(view)
ColorBy(disp, None)
solid_again = grab(view)
print("Solid Color: %d lit pixels; coloured by Time: %d differ; Solid Color again: %d differ"
      % (solid_lit, sum(1 for a, b in zip(solid, by_time) if a != b),
         sum(1 for a, b in zip(solid, solid_again) if a != b)))
if solid_lit < 1000:
    fail("Solid Color draws almost no smoke (%d lit pixels)" % solid_lit)
if solid != by_time or solid != solid_again:
    fail("the smoke depends on the colour array")

# LOD: every interactive render above the threshold.
view.LODThreshold = 0.0
view.CameraPosition = [1.0, -0.2, 0.7]
view.CameraFocalPoint = [0.6, 0.65, 0.06]
view.CameraViewUp = [0, 0, 1]
Render(view)
still = grab(view)
view.SMProxy.InteractiveRender()
moving = grab(view, rerender=False)
smoke = disp.SmokeColor
lit = [p for p in still if max(p) > 8]
if len(lit) < 1000:
    fail("the still render shows almost no smoke (%d pixels)" % len(lit))
# Every lit pixel of smoke has the smoke's hue: R >= G >= B for the default
# orange (1, 0.6, 0.2); ParaView's LOD surface is blue or rainbow.
off_hue = sum(1 for p in moving if max(p) > 8 and not (p[0] >= p[1] >= p[2]))
differ = sum(1 for a, b in zip(still, moving) if max(abs(x - y) for x, y in zip(a, b)) > 2)
print("still: %d lit pixels; interactive: %d pixels differ by more than 2/255, %d lit pixels "
      "not of the smoke's hue (smoke colour %s)" % (len(lit), differ, off_hue, list(smoke)))
if off_hue > 0 or differ > len(lit) // 100:
    fail("the interactive render is not the smoke")
print("OK")
