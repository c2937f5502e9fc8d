"""Plain VTK Python: the wrapped FlowVolumes module builds a flow volume."""
import sys

from vtkmodules.vtkCommonDataModel import vtkImageData

import flowvolumes
from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter

from fvtestmessages import Messages


def fail(msg):
    print("FAILED:", msg)
    sys.exit(1)


src = vtkAnalyticFlowSource()
src.SetFlowTypeToTornado()
src.SetDimensions(32, 32, 32)

fv = vtkFlowVolumeFilter()
fv.SetInputConnection(src.GetOutputPort())
fv.SetSeedCenter(0.35, 0.45, 0.4)
fv.SetSeedRadius(0.04)
fv.SetTimeStep(0.05)
fv.SetNumberOfSteps(10)
fv.Update()
out = fv.GetOutput()
print(out.GetNumberOfPoints(), "points,", out.GetNumberOfCells(), "tets")
if out.GetNumberOfCells() == 0:
    fail("no tets")
if any(out.GetCellType(i) != 10 for i in range(out.GetNumberOfCells())):  # VTK_TETRA
    fail("a cell is not a tetrahedron")
for name in ("Time", "StepIndex", "VertexState"):
    if out.GetPointData().GetArray(name) is None:
        fail("point array %s missing" % name)
for name in ("StepIndex", "Volume", "DensityScale"):
    if out.GetCellData().GetArray(name) is None:
        fail("cell array %s missing" % name)
steps = out.GetPointData().GetArray("StepIndex").GetRange()
if steps != (0.0, 10.0):
    fail("point StepIndex range %s" % (steps,))
times = out.GetPointData().GetArray("Time").GetRange()
if abs(times[1] - 0.5) > 1e-15:
    fail("last surface at t = %r, not 0.5" % times[1])
evals = out.GetFieldData().GetArray("VelocityEvaluations").GetValue(0)
if evals <= 0:
    fail("no velocity evaluations counted")

# Optional arrays cost nothing when off: they are absent.
fv.ComputeDensityScaleOff()
fv.ComputeVolumeOff()
fv.Update()
if fv.GetOutput().GetCellData().GetArray("DensityScale") is not None:
    fail("DensityScale present although off")
if fv.GetOutput().GetCellData().GetArray("Volume") is not None:
    fail("Volume present although off")

# A field without vectors: an error event and an empty output, no exception.
fv2 = vtkFlowVolumeFilter()
errors = Messages(fv2).errors
img = vtkImageData()
img.SetDimensions(4, 4, 4)
fv2.SetInputData(img)
fv2.Update()
if not errors or fv2.GetOutput().GetNumberOfCells() != 0:
    fail("no error for a field without vectors")

# UseAnalyticField: the closed form of an Analytic Flow instead of its samples.
# ABC on 8^3 samples has a large interpolation error, so the outputs differ,
# and the closed-form S_1 matches a Taylor step of the source's own Evaluate.
abc = vtkAnalyticFlowSource()
abc.SetFlowTypeToABC()
abc.SetModelBounds(-4, 4, -4, 4, -4, 4)
abc.SetDimensions(8, 8, 8)
params = [0.0] * 16
abc.GetParameters(params)
if params[0] != vtkAnalyticFlowSource.ABC:
    fail("GetParameters: type %r" % params[0])
fa = vtkFlowVolumeFilter()
fa.SetInputConnection(abc.GetOutputPort())
fa.SetSeedCenter(0.1, 0.2, 0.3)
fa.SetSeedRadius(0.2)
fa.SetTimeStep(1e-3)
fa.SetNumberOfSteps(1)
fa.SetRefinement(0)
fa.SetComputeSeedPoints(1)
worst = {}
for analytic in (1, 0):
    fa.SetUseAnalyticField(analytic)
    fa.Update()
    o = fa.GetOutput()
    step = o.GetPointData().GetArray("StepIndex")
    seed = o.GetPointData().GetArray("SeedPoint")
    v = [0.0, 0.0, 0.0]
    err = 0.0
    for i in range(o.GetNumberOfPoints()):
        if step.GetValue(i) == 1:
            x0 = seed.GetTuple3(i)
            abc.Evaluate(x0, v)
            err = max(err, max(abs(o.GetPoint(i)[k] - (x0[k] + 1e-3 * v[k])) for k in range(3)))
    worst[analytic] = err
print("S_1 against x0 + v dt: closed form %.2e, sampled %.2e" % (worst[1], worst[0]))
if not worst[1] < 1e-5:  # O(dt^2 |grad v| |v|), about 1e-5
    fail("UseAnalyticField: S_1 is %g from x0 + v dt" % worst[1])
if not worst[0] > 10 * worst[1]:
    fail("UseAnalyticField: no better than the 8^3 samples")
# On an input that is not an Analytic Flow: an error and an empty output.
fb = vtkFlowVolumeFilter()
errors = Messages(fb).errors
fb.SetInputData(src.GetOutput().NewInstance())
fb.SetUseAnalyticField(1)
fb.Update()
if not errors or fb.GetOutput().GetNumberOfCells() != 0:
    fail("UseAnalyticField on plain image data: no error")
print("OK")

# The smoke mapper from plain VTK Python (needs an X server: the test command
# runs CTest under xvfb-run).
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from flowvolumes.FlowVolumesRendering import vtkFlowVolumeMapper

fv.ComputeDensityScaleOn()
fv.Update()
mapper = vtkFlowVolumeMapper()
mapper.SetInputConnection(fv.GetOutputPort())
mapper.SetTau(20.0)
mapper.SetSmokeColor(1.0, 0.5, 0.0)
volume = vtkVolume()
volume.SetMapper(mapper)
ren = vtkRenderer()
ren.AddVolume(volume)
rw = vtkRenderWindow()
rw.SetOffScreenRendering(1)
rw.SetSize(120, 90)
rw.AddRenderer(ren)
if vtkFlowVolumeMapper.IsSupported(rw):
    ren.ResetCamera()
    rw.Render()
    px = vtkUnsignedCharArray()
    rw.GetPixelData(0, 0, 119, 89, 0, px, 0)
    red = sum(1 for i in range(0, px.GetNumberOfValues(), 3) if px.GetValue(i) > 20)
    print(mapper.GetNumberOfUploadedTets(), "tets drawn,", red, "smoke pixels")
    if red == 0 or mapper.GetNumberOfUploadedTets() != fv.GetOutput().GetNumberOfCells():
        fail("the mapper drew nothing")
else:
    print("mapper not supported by this context: skipped its check")
print("OK (mapper)")

# Depth peeling (ParaView's default for translucent scenes) with no
# translucent geometry: the same image as without it (the smoke is drawn once).
if vtkFlowVolumeMapper.IsSupported(rw):
    def frame(peel):
        r2 = vtkRenderer()
        v2 = vtkVolume()
        v2.SetMapper(mapper)
        r2.AddVolume(v2)
        r2.SetUseDepthPeeling(peel)
        r2.SetUseDepthPeelingForVolumes(peel)
        w2 = vtkRenderWindow()
        w2.SetOffScreenRendering(1)
        w2.SetMultiSamples(0)
        w2.SetSize(120, 90)
        w2.AddRenderer(r2)
        r2.ResetCamera()
        w2.Render()
        p = vtkUnsignedCharArray()
        w2.GetPixelData(0, 0, 119, 89, 0, p, 0)
        return [p.GetValue(i) for i in range(p.GetNumberOfValues())]
    plain, peeled = frame(0), frame(1)
    diff = max(abs(a - b) for a, b in zip(plain, peeled))
    print("depth peeling: max difference", diff)
    if diff > 1 or max(plain) == 0:
        fail("depth peeling changes the smoke (drawn twice?)")
print("OK (depth peeling)")
