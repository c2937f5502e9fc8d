"""Plain VTK Python: the wrapped FlowVolumes module builds a flow volume."""
import sys

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData

import flowvolumes
from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter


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
errors = []
fv2 = vtkFlowVolumeFilter()
fv2.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
img = vtkImageData()
img.SetDimensions(4, 4, 4)
fv2.SetInputData(img)
fv2.Update()
if not errors or fv2.GetOutput().GetNumberOfCells() != 0:
    fail("no error for a field without vectors")
print("OK")
