"""Backward and both-direction flow volumes (IntegrationDirection), checked
against independent answers:
 - BACKWARD in v is FORWARD in -v (the same field with its vectors negated by
   numpy) with times and step indices negated: the same points bit for bit;
 - in the uniform flow v = (1, 0, 0) (exact for RK4) the upstream volume lies
   at x <= the seed's x, Time spans [-N dt, 0], and its volume is the seed's
   area times the distance N dt (up to the polygon's area);
 - BOTH is FORWARD and BACKWARD appended: tets and volumes add up, the two
   Time ranges join at 0."""
import math
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter

failures = []


def check(what, ok):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def analytic(flow, n=24):
    src = vtkAnalyticFlowSource()
    getattr(src, "SetFlowTypeTo" + flow)()
    src.SetDimensions(n, n, n)
    src.Update()
    return src.GetOutput()


def negated(img):
    out = vtkImageData()
    out.DeepCopy(img)
    v = vtk_to_numpy(img.GetPointData().GetVectors())
    a = numpy_to_vtk(np.ascontiguousarray(-v), deep=1)
    a.SetName(img.GetPointData().GetVectors().GetName())
    out.GetPointData().SetVectors(a)
    return out


def run(field, direction, **kw):
    fv = vtkFlowVolumeFilter()
    fv.SetInputData(field)
    fv.SetIntegrationDirection(direction)
    for k, v in kw.items():
        getattr(fv, "Set" + k)(*(v if isinstance(v, tuple) else (v,)))
    fv.Update()
    return fv.GetOutput()


def arr(ug, name, cells=False):
    data = ug.GetCellData() if cells else ug.GetPointData()
    return vtk_to_numpy(data.GetArray(name))


# 1. BACKWARD in v == FORWARD in -v, times negated (tornado: a real 3D flow).
tornado = analytic("Tornado")
c = tornado.GetCenter()
common = dict(SeedCenter=(c[0] + 0.1, c[1], c[2]), SeedRadius=0.06, TimeStep=0.05, NumberOfSteps=8,
              AlignSeedWithFlow=1)
back = run(tornado, vtkFlowVolumeFilter.BACKWARD, **common)
fwd_neg = run(negated(tornado), vtkFlowVolumeFilter.FORWARD, **common)
pb, pf = vtk_to_numpy(back.GetPoints().GetData()), vtk_to_numpy(fwd_neg.GetPoints().GetData())
check("backward: %d tets, as many as forward in -v (%d)" % (back.GetNumberOfCells(),
                                                           fwd_neg.GetNumberOfCells()),
      back.GetNumberOfCells() == fwd_neg.GetNumberOfCells() > 0)
check("backward points equal forward-in--v points bit for bit",
      pb.shape == pf.shape and np.array_equal(pb, pf))
check("backward Time = -(forward-in--v Time)", np.array_equal(arr(back, "Time"), -arr(fwd_neg, "Time")))
check("backward StepIndex = -(forward-in--v StepIndex) on points and cells",
      np.array_equal(arr(back, "StepIndex"), -arr(fwd_neg, "StepIndex"))
      and np.array_equal(arr(back, "StepIndex", True), -arr(fwd_neg, "StepIndex", True)))

# 2. Uniform flow (1, 0, 0): exact answers.
uniform = analytic("Uniform")
b = uniform.GetBounds()
centre = ((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2)
dt, n, r, sides = 0.02, 10, 0.1, 24
u = dict(SeedCenter=centre, SeedRadius=r, TimeStep=dt, NumberOfSteps=n, NumberOfSides=sides,
         Integrator=0, Refinement=0)
speed = np.linalg.norm(vtk_to_numpy(uniform.GetPointData().GetVectors())[0])
up = run(uniform, vtkFlowVolumeFilter.BACKWARD, **u)
down = run(uniform, vtkFlowVolumeFilter.FORWARD, **u)
both = run(uniform, vtkFlowVolumeFilter.BOTH, **u)
x = vtk_to_numpy(up.GetPoints().GetData())
direction = vtk_to_numpy(uniform.GetPointData().GetVectors())[0] / speed
along = (x - np.array(centre)) @ direction
check("upstream points lie upstream of the seed (max %.3g along the flow)" % along.max(),
      along.max() <= 1e-12)
t = arr(up, "Time")
check("upstream Time spans [%.3g, %.3g] = [-N dt, 0]" % (t.min(), t.max()),
      abs(t.min() + n * dt) < 1e-12 and t.max() == 0.0)
area = 0.5 * sides * r * r * math.sin(2 * math.pi / sides)  # the polygon's area
vol_up = arr(up, "Volume", True).sum()
exact = area * speed * n * dt
check("upstream volume %.6g = polygon area x distance %.6g (rel. %.1e)"
      % (vol_up, exact, abs(vol_up - exact) / exact), abs(vol_up - exact) <= 1e-9 * exact)
check("both: tets %d = forward %d + backward %d" % (both.GetNumberOfCells(), down.GetNumberOfCells(),
                                                    up.GetNumberOfCells()),
      both.GetNumberOfCells() == down.GetNumberOfCells() + up.GetNumberOfCells())
tb = arr(both, "Time")
check("both: Time spans [%.3g, %.3g]" % (tb.min(), tb.max()),
      abs(tb.min() + n * dt) < 1e-12 and abs(tb.max() - n * dt) < 1e-12)
vb, vd = arr(both, "Volume", True).sum(), arr(down, "Volume", True).sum()
check("both: volume %.6g = forward %.6g + backward %.6g" % (vb, vd, vol_up),
      abs(vb - (vd + vol_up)) <= 1e-12 * vb)
ev = lambda g: int(vtk_to_numpy(g.GetFieldData().GetArray("VelocityEvaluations"))[0])
check("both: velocity evaluations add up (%d = %d + %d)" % (ev(both), ev(down), ev(up)),
      ev(both) == ev(down) + ev(up))
check("no NaN or Inf in any output array", all(
    np.isfinite(vtk_to_numpy(a.GetArray(i))).all() for g in (up, both, back)
    for a in (g.GetPointData(), g.GetCellData()) for i in range(a.GetNumberOfArrays())))
print("%d checks failed" % len(failures))
sys.exit(1 if failures else 0)
