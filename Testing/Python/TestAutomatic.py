"""Scales from the field (TimeStep 0, NumberOfSteps 0, MoveSeedIntoFlow,
MaximumNumberOfTets), against answers known in closed form:
 - uniform flow v = (u, 0, 0): the probe speed is u exactly, the time step
   0.01 x diagonal / u, 100 steps, so the seed moves 1% of the diagonal per
   step; the same field in other units (lengths x L, speeds x U) gives the
   time step x L / U and the same flow volume scaled;
 - a field at rest in a ball (a solid) with the centre inside it: the seed
   starts outside the ball, at most a lattice cell beyond its surface, with
   a warning; a centre in the flow stays put (the same output as without
   MoveSeedIntoFlow);
 - a field at rest everywhere: an error naming the zero velocity;
 - the work budget: a stretching flow ends at the first layer that reaches
   MaximumNumberOfTets (so below budget + one layer), says so in the field
   data and a warning, and warned early (before its end) with a
   projection."""
import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fvtestmessages import Messages  # noqa: E402

failures = []


def check(what, ok):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def image(n, spacing, vectors):
    """An n^3 image of the given spacing with point vectors (n^3 x 3)."""
    img = vtkImageData()
    img.SetDimensions(n, n, n)
    img.SetSpacing(spacing, spacing, spacing)
    a = numpy_to_vtk(np.ascontiguousarray(vectors), deep=1)
    a.SetName("Velocity")
    img.GetPointData().SetVectors(a)
    return img


def points_of(img):
    n = img.GetDimensions()[0]
    s = img.GetSpacing()[0]
    k, j, i = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    return np.stack([i.ravel() * s, j.ravel() * s, k.ravel() * s], axis=1)


def run(field, messages=None, **props):
    fv = vtkFlowVolumeFilter()
    fv.SetInputData(field)
    m = Messages(fv)
    for k, v in props.items():
        getattr(fv, "Set" + k)(*v) if isinstance(v, tuple) else getattr(fv, "Set" + k)(v)
    fv.Update()
    out = fv.GetOutput()
    seed = fv.GetOutputDataObject(1)
    fd = out.GetFieldData()

    def value(name):
        a = fd.GetArray(name)
        return a.GetTuple1(0) if a is not None else None
    return out, seed, value, m


# 1. Uniform flow, and the same flow in other units.
n = 17
for length, speed in ((1.0, 1.0), (1e-3, 1e3), (1e3, 1e-3)):
    base = np.zeros((n ** 3, 3))
    base[:, 0] = 2.0 * speed
    field = image(n, length / (n - 1), base)
    diagonal = math.sqrt(3.0) * length
    out, seed, value, m = run(field, SeedCenter=(0.2 * length, 0.5 * length, 0.5 * length),
                              SeedRadius=0.1 * length)
    dt, steps, probe = value("TimeStepUsed"), value("NumberOfStepsUsed"), value("ProbeSpeed")
    check("uniform (lengths x %g, speeds x %g): probe speed %r = %g" % (length, speed, probe,
                                                                         2.0 * speed),
          probe is not None and abs(probe / (2.0 * speed) - 1) < 1e-12)
    check("uniform (x %g, x %g): time step %r = 0.01 diagonal / speed" % (length, speed, dt),
          dt is not None and abs(dt * 2.0 * speed / (0.01 * diagonal) - 1) < 1e-12)
    check("uniform (x %g, x %g): 100 steps (%r)" % (length, speed, steps), steps == 100)
    x = vtk_to_numpy(out.GetPoints().GetData()) if out.GetNumberOfPoints() else np.zeros((1, 3))
    # The seed moves 1% of the diagonal per step until it leaves the box.
    far = min(0.2 * length + 100 * 0.01 * diagonal, length)
    check("uniform (x %g, x %g): the volume reaches x = %g (%g)" % (length, speed, far,
                                                                  x[:, 0].max()),
          abs(x[:, 0].max() - far) < 1e-9 * length)
    if length == 1.0:
        reference = out.GetNumberOfCells()
        ref_x = x
    else:
        check("uniform (x %g, x %g): the same flow volume scaled (%d tets vs %d)"
              % (length, speed, out.GetNumberOfCells(), reference),
              out.GetNumberOfCells() == reference and
              np.abs(x / length - ref_x).max() < 1e-9)

# 2. A ball at rest (a solid) in a uniform flow.
n = 33
field = image(n, 1.0 / (n - 1), np.zeros((n ** 3, 3)))
p = points_of(field)
v = np.zeros_like(p)
v[:, 0] = 1.0
ball = np.linalg.norm(p - 0.5, axis=1) < 0.2
v[ball] = 0.0
field = image(n, 1.0 / (n - 1), v)
out, seed, value, m = run(field, SeedCenter=(0.5, 0.5, 0.5), SeedRadius=0.03,
                          MoveSeedIntoFlow=1, NumberOfSteps=5)
c = vtk_to_numpy(seed.GetPoints().GetData()).mean(axis=0) if seed.GetNumberOfPoints() else None
dist = np.linalg.norm(c - 0.5) if c is not None else 0.0
# Trilinear samples blend the rest into the flow within a cell (1/32) of
# the ball's surface; the survey's lattice cells are 1/24.
check("solid ball: the seed starts outside it (centre %.3f from the ball's centre; radius 0.2, "
      "field cells 0.031, lattice cells 0.042)" % dist,
      0.2 - 1.0 / 32 <= dist <= 0.2 + 1.0 / 24 * math.sqrt(3) and out.GetNumberOfCells() > 0)
check("solid ball: a warning says where the seed starts",
      any("the nearest point in the flow" in w for w in m.warnings))
kept, _, _, m1 = run(field, SeedCenter=(0.1, 0.5, 0.5), SeedRadius=0.03, MoveSeedIntoFlow=1,
                     NumberOfSteps=5)
plain, _, _, _ = run(field, SeedCenter=(0.1, 0.5, 0.5), SeedRadius=0.03, NumberOfSteps=5)
check("a centre in the flow stays put (same output with and without MoveSeedIntoFlow)",
      kept.GetNumberOfCells() == plain.GetNumberOfCells() > 0 and
      np.array_equal(vtk_to_numpy(kept.GetPoints().GetData()),
                     vtk_to_numpy(plain.GetPoints().GetData())) and
      not any("nearest point in the flow" in w for w in m1.warnings))

# 3. At rest everywhere: no speed to take a time scale from.
out, seed, value, m = run(image(9, 0.125, np.zeros((9 ** 3, 3))), SeedCenter=(0.5, 0.5, 0.5),
                          SeedRadius=0.1)
check("at rest: an error naming the zero velocity (%s)" % m.errors[-1:],
      any("velocity is zero" in e for e in m.errors) and out.GetNumberOfCells() == 0)

# 4. The work budget, on the tornado (its surfaces stretch).
src = vtkAnalyticFlowSource()
src.SetFlowTypeToTornado()
src.SetDimensions(32, 32, 32)
src.Update()
budget = 20000
out, seed, value, m = run(src.GetOutput(), SeedCenter=(0.35, 0.45, 0.4), SeedRadius=0.04,
                          TimeStep=0.05, NumberOfSteps=200, MaximumNumberOfTets=budget)
steps = out.GetCellData().GetArray("StepIndex")
last = int(vtk_to_numpy(steps).max()) if out.GetNumberOfCells() else -1
per_layer = np.bincount(vtk_to_numpy(steps)) if out.GetNumberOfCells() else np.zeros(1)
reached = value("TetBudgetReachedAtStep")
check("budget: ends at step %r of 200, %d tets (budget %d, last layer %d)"
      % (reached, out.GetNumberOfCells(), budget, per_layer[-1]),
      reached == last + 1 and budget <= out.GetNumberOfCells() < budget + per_layer[-1] + 1)
early = [i for i, w in enumerate(m.warnings) if "would reach about" in w]
final = [i for i, w in enumerate(m.warnings) if "work budget" in w and "was reached" in w]
check("budget: warned early with a projection, then at the end",
      len(early) == 1 and len(final) == 1 and early[0] < final[0])
free, _, value2, _ = run(src.GetOutput(), SeedCenter=(0.35, 0.45, 0.4), SeedRadius=0.04,
                         TimeStep=0.05, NumberOfSteps=20, MaximumNumberOfTets=0)
check("budget 0: no limit, nothing said", value2("TetBudgetReachedAtStep") == 0)

print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
