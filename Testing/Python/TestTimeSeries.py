"""Path volumes of time series (VolumeType PATH_VOLUME), plain VTK Python.

The field is a rotation about z whose rate varies linearly in time, plus an
axial drift: v(x, t) = w(t) (-y, x, 0) + (0, 0, c), w(t) = A + B t. On an
image it is exact (trilinear interpolation of a linear field), and linear
interpolation between time steps is exact too, so every vertex of the path
volume from t0 must sit at its seed point rotated by
theta(t) = A (t - t0) + B (t^2 - t0^2) / 2 and lifted by c (t - t0), within
the integrator's error. Also: the steps asked of the input (only those
needed, in order, each once), at most two held, the result reused while
only the view time changes, re-executed when StartTime changes, the errors
(StartTime NaN or outside the steps, steps whose vectors
change name, an empty step, a step whose vectors are all NaN, a path volume
with no layer), remeshed and moving series (each step its own mesh), a
few NaN vectors in a later step (warned), one time only (one step or
ForceTime's [t, t]: the flow volume, warned), a path volume past the last step (warned, counted), a
steady input (the flow volume bit for bit), a time series as FLOW_VOLUME
(warned, suggesting Volume Type), and the estimated midpoints of Readvect.
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkImageData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from flowvolumes.FlowVolumesFilters import vtkFlowVolumeFilter
from fvtestmessages import Messages

A, B, C = 1.0, 0.5, 0.2
TIMES = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
failures = []


def fail(msg):
    print("FAILED:", msg)
    failures.append(msg)


def omega(t):
    return A + B * t


def image(t, n=11, name="velocity", scale=1.0):
    img = vtkImageData()
    img.SetDimensions(n, n, n)
    img.SetOrigin(-1, -1, -1)
    h = 2.0 / (n - 1)
    img.SetSpacing(h, h, h)
    idx = np.indices((n, n, n)).reshape(3, -1)[::-1].T  # x fastest
    p = -1.0 + h * idx
    w = omega(t) * scale
    v = np.stack([-w * p[:, 1], w * p[:, 0], C + 0 * p[:, 0]], axis=1)
    a = numpy_to_vtk(np.ascontiguousarray(v), deep=1)
    a.SetName(name)
    img.GetPointData().SetVectors(a)
    return img


class Series(VTKPythonAlgorithmBase):
    """A time series in memory; records the times it is asked for."""

    def __init__(self, times=TIMES, make=image):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1,
                                        outputType="vtkImageData")
        self.times, self.make, self.calls = times, make, []

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        info.Set(SDDP.TIME_STEPS(), self.times, len(self.times))
        info.Set(SDDP.TIME_RANGE(), [self.times[0], self.times[-1]], 2)
        info.Set(SDDP.WHOLE_EXTENT(), [0, 10, 0, 10, 0, 10], 6)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        t = info.Get(SDDP.UPDATE_TIME_STEP()) if info.Has(SDDP.UPDATE_TIME_STEP()) else 0.0
        self.calls.append(t)
        out = vtkImageData.GetData(outInfo)
        out.ShallowCopy(self.make(t))
        out.GetInformation().Set(vtkDataObject.DATA_TIME_STEP(), t)
        return 1


def make_filter(inp, t0=0.7, steps=12, dt=0.1, volume=1, refine=1):
    fv = vtkFlowVolumeFilter()
    if isinstance(inp, vtkImageData):
        fv.SetInputData(inp)
    else:
        fv.SetInputConnection(inp.GetOutputPort())
    fv.SetVolumeType(volume)
    fv.SetStartTime(t0)
    fv.SetTimeStep(dt)
    fv.SetNumberOfSteps(steps)
    fv.SetSeedCenter(0.5, 0, 0)
    fv.SetSeedNormal(0, 1, 0)
    fv.SetSeedRadius(0.1)
    fv.SetAlignSeedWithFlow(0)
    fv.SetRefinement(refine)
    fv.SetComputeSeedPoints(1)
    return fv


def field_value(out, name):
    a = out.GetFieldData().GetArray(name)
    return None if a is None else a.GetValue(0)


def closed_form_error(out, t0):
    pts = vtk_to_numpy(out.GetPoints().GetData())
    seed = vtk_to_numpy(out.GetPointData().GetArray("SeedPoint"))
    t = t0 + vtk_to_numpy(out.GetPointData().GetArray("Time"))
    th = A * (t - t0) + 0.5 * B * (t * t - t0 * t0)
    c, s = np.cos(th), np.sin(th)
    exp = np.stack([c * seed[:, 0] - s * seed[:, 1], s * seed[:, 0] + c * seed[:, 1],
                    seed[:, 2] + C * (t - t0)], axis=1)
    return np.abs(pts - exp).max()


# 1. The path volume against the closed form; the steps asked for.
src = Series()
fv = make_filter(src)
seen = Messages(fv)
fv.UpdateTimeStep(0.0)
out = fv.GetOutput()
err = closed_form_error(out, 0.7)
print("path volume: %d tets, vertex error %.3g, steps read %s" % (out.GetNumberOfCells(), err,
                                                                 src.calls))
if seen.errors or out.GetNumberOfCells() == 0:
    fail("path volume: %s" % seen.errors)
if not err < 1e-6:
    fail("path volume: vertex error %g against the closed form" % err)
# t0 = 0.7 lies in [0.5, 1); the last surface at 1.9 needs the step 2.0.
if src.calls != [0.5, 1.0, 1.5, 2.0]:
    fail("steps asked of the input: %s, expected [0.5, 1.0, 1.5, 2.0]" % src.calls)
for name, want in (("TimeStepsRead", 4), ("TimeStepsHeld", 2), ("OutsideTimeSamples", 0),
                   ("PathStepsMissing", 0), ("VolumeType", 1), ("EstimatedMidpoints", 0)):
    if field_value(out, name) != want:
        fail("%s is %s, expected %s" % (name, field_value(out, name), want))
if abs(field_value(out, "PathEndTime") - 1.9) > 1e-12:
    fail("PathEndTime %s, expected 1.9" % field_value(out, "PathEndTime"))
# A path volume does not depend on the view time: no time of its own.
for port in (0, 1):
    info = fv.GetOutputInformation(port)
    if info.Has(SDDP.TIME_STEPS()) or info.Has(SDDP.TIME_RANGE()):
        fail("output %d has TIME_STEPS %s, TIME_RANGE %s: a path volume has no time" %
             (port, info.Get(SDDP.TIME_STEPS()), info.Get(SDDP.TIME_RANGE())))
if fv.GetOutput().GetInformation().Get(vtkDataObject.DATA_TIME_STEP()) != 0.0:
    fail("the output's DATA_TIME_STEP is not the time asked for")
ref_points = vtk_to_numpy(out.GetPoints().GetData()).copy()

# 2. Another view time: the same path volume, nothing read again, the
# filter not run again (its output untouched).
src.calls = []
out_mtime = fv.GetOutput().GetMTime()
fv.UpdateTimeStep(2.5)
if src.calls or not np.array_equal(vtk_to_numpy(fv.GetOutput().GetPoints().GetData()),
                                   ref_points):
    fail("a new view time re-read %s or changed the path volume" % src.calls)
if fv.GetOutput().GetMTime() != out_mtime:
    fail("a new view time ran the filter again")
print("new view time: nothing read, the same %d points" % len(ref_points))

# 3. StartTime changed: a new walk from the step at or before it.
src.calls = []
fv.SetStartTime(1.2)
fv.UpdateTimeStep(2.5)
err = closed_form_error(fv.GetOutput(), 1.2)
if src.calls != [1.0, 1.5, 2.0, 2.5] or not err < 1e-6:
    fail("StartTime 1.2: read %s, vertex error %g" % (src.calls, err))
print("StartTime 1.2: read %s, vertex error %.3g" % (src.calls, err))

# 4. Past the last step: ends there, warned and counted.
fv2 = make_filter(Series(), t0=2.2, steps=20)
seen2 = Messages(fv2)
fv2.UpdateTimeStep(0.0)
o2 = fv2.GetOutput()
missing = field_value(o2, "PathStepsMissing")
if seen2.errors or missing != 12 or abs(field_value(o2, "PathEndTime") - 3.0) > 1e-12 or \
        not any("last time step" in w for w in seen2.warnings):
    fail("past the last step: missing %s, end %s, %s" % (missing, field_value(o2, "PathEndTime"),
                                                         seen2.warnings))
elif not closed_form_error(o2, 2.2) < 1e-6:
    fail("past the last step: vertex error")
print("past the last step: ends at 3.0, %s steps missing, warned" % missing)

# 5. Errors.
def error_of(fv):
    m = Messages(fv)
    fv.UpdateTimeStep(0.0)
    return m.errors, fv.GetOutput().GetNumberOfCells()


for what, setup, words in (
        ("NaN StartTime", lambda f: f.SetStartTime(float("nan")), ("StartTime", "finite")),
        ("StartTime before the steps", lambda f: f.SetStartTime(-1.0), ("StartTime", "outside")),
        ("StartTime at the last step", lambda f: f.SetStartTime(3.0), ("StartTime", "outside")),
        ("backward", lambda f: f.SetIntegrationDirection(1), ("FORWARD",))):
    f = make_filter(Series())
    setup(f)
    errors, cells = error_of(f)
    if cells != 0 or not any(all(w in e for w in words) for e in errors):
        fail("%s: %s (cells %d)" % (what, errors, cells))
    print("%s: error '%s'" % (what, errors[0][:100] if errors else None))


def renamed(t):
    return image(t, name="velocity" if t < 1.2 else "wind")


def emptied(t):
    return image(t) if t < 1.2 else vtkImageData()


def all_nan(t):
    img = image(t)
    if t > 1.2:
        vtk_to_numpy(img.GetPointData().GetVectors())[:] = np.nan
    return img


for what, make, words in (("renamed vectors", renamed, ("time step 3", "wind", "velocity")),
                          ("empty step", emptied, ("time step 3", "no dataset")),
                          ("NaN step", all_nan, ("time step 3", "every vector", "NaN"))):
    f = make_filter(Series(make=make))
    errors, cells = error_of(f)
    if cells != 0 or not any(all(w in e for w in words) for e in errors):
        fail("%s: %s (cells %d)" % (what, errors, cells))
    print("%s: error '%s'" % (what, errors[0][:110] if errors else None))
    # The filter recovers: a good series next.
    good = Series()
    f.SetInputConnection(good.GetOutputPort())
    errors, cells = error_of(f)
    if errors or cells == 0:
        fail("%s: no recovery (%s)" % (what, errors))

# 5b. Each step is its own mesh: a remeshed series (11^3 then 9^3 points)
# and a moving one (the points shifted with t) give the closed form, exact
# on every mesh; a few NaN vectors in a later step are warned, naming it.
def remeshed(t):
    return image(t, n=11 if t < 1.2 else 9)


def moving(t):
    img = image(t)
    img.SetOrigin(-1 + 0.02 * t, -1, -1)
    p = np.array([img.GetPoint(i) for i in range(img.GetNumberOfPoints())])
    w = omega(t)
    v = vtk_to_numpy(img.GetPointData().GetVectors())
    v[:, 0], v[:, 1] = -w * p[:, 1], w * p[:, 0]
    return img


def some_nan(t):
    img = image(t)
    if t > 1.2:
        vtk_to_numpy(img.GetPointData().GetVectors())[-5:] = np.nan  # far from the smoke
    return img


for what, make in (("remeshed", remeshed), ("moving", moving), ("some NaN", some_nan)):
    f = make_filter(Series(make=make))
    m = Messages(f)
    f.UpdateTimeStep(0.0)
    err = closed_form_error(f.GetOutput(), 0.7) if f.GetOutput().GetNumberOfCells() else None
    warned = any("time step 3 (t = 1.5)" in w and "NaN" in w for w in m.warnings)
    if m.errors or f.GetOutput().GetNumberOfCells() != 3456 or not err < 1e-6 or \
            warned != (what == "some NaN"):
        fail("%s series: %s, error %s, warnings %s" % (what, m.errors, err, m.warnings))
    print("%s series: %d tets, vertex error %.3g" % (what, f.GetOutput().GetNumberOfCells(), err))

# 5c. One time only (one step, or ForceTime's [t, t]): the flow volume of
# that field, bit for bit, warned; a path volume with no layer: an error.
for times in ([0.7], [1.0, 1.0]):
    f = make_filter(Series(times=times))
    m = Messages(f)
    f.UpdateTimeStep(0.0)
    g = make_filter(Series(times=times), volume=0)
    g.UpdateTimeStep(0.0)
    same = np.array_equal(vtk_to_numpy(f.GetOutput().GetPoints().GetData()),
                          vtk_to_numpy(g.GetOutput().GetPoints().GetData()))
    if m.errors or not same or not any("only one time" in w for w in m.warnings):
        fail("times %s: %s %s, same as the flow volume: %s" % (times, m.errors, m.warnings, same))
    print("times %s: the flow volume of that field, warned" % times)
f = make_filter(Series(), t0=2.95)
errors, cells = error_of(f)
if cells != 0 or not any("no layer" in e and "StartTime + TimeStep (3.05)" in e for e in errors):
    fail("no layer: %s (cells %d)" % (errors, cells))
print("no layer: error '%s'" % (errors[0].splitlines()[1][:90] if errors else None))

# 6. A steady input: PATH_VOLUME is its flow volume, bit for bit.
steady = image(1.0)
a = make_filter(steady, volume=0)
a.Update()
b = make_filter(steady, volume=1)
b.Update()
pa = vtk_to_numpy(a.GetOutput().GetPoints().GetData())
pb = vtk_to_numpy(b.GetOutput().GetPoints().GetData())
if not np.array_equal(pa, pb) or a.GetOutput().GetNumberOfCells() != b.GetOutput().GetNumberOfCells():
    fail("steady input: PATH_VOLUME differs from FLOW_VOLUME")
print("steady input: PATH_VOLUME = FLOW_VOLUME, %d points bit for bit" % len(pa))

# 7. A time series as FLOW_VOLUME: the field at the view time, warned with
# the advice to use Volume Type.
src = Series()
f = make_filter(src, volume=0)
m = Messages(f)
f.UpdateTimeStep(1.0)
if m.errors or src.calls != [1.0] or not any("Volume Type" in w for w in m.warnings):
    fail("FLOW_VOLUME of a time series: %s %s" % (src.calls, m.warnings))
print("FLOW_VOLUME of a time series: the step at the view time, warned")

# 8. Readvect midpoints in a walk: estimated, counted; still close.
def sheared(t):
    img = image(t)
    v = vtk_to_numpy(img.GetPointData().GetVectors())
    p = np.array([img.GetPoint(i) for i in range(img.GetNumberOfPoints())])
    v[:, 2] += 3.0 * (1.0 + t) * p[:, 0]  # a shear that grows in time: edges stretch
    return img


f = make_filter(Series(make=sheared), steps=8)
f.SetMidpointMethod(1)
m = Messages(f)
f.UpdateTimeStep(0.0)
o = f.GetOutput()
est = field_value(o, "EstimatedMidpoints")
if m.errors or not est or est <= 0:
    fail("Readvect in a walk: EstimatedMidpoints %s (%s)" % (est, m.errors))
print("Readvect in a walk: %d midpoints estimated, %d images estimated" %
      (est or 0, field_value(o, "EstimatedImages") or 0))

# 9. Automatic scales (TimeStep 0, NumberOfSteps 0, or one of them) fit in
# the input's times: the path volume ends at or before the last step (3.0),
# noted once; scales typed in are kept (case 4).
for dt, steps in ((0.0, 0), (0.0, 50), (0.25, 0)):
    f = make_filter(Series(), t0=2.2, steps=steps, dt=dt)
    m = Messages(f)
    f.UpdateTimeStep(0.0)
    o = f.GetOutput()
    used_dt, used_n = field_value(o, "TimeStepUsed"), field_value(o, "NumberOfStepsUsed")
    end = 2.2 + used_dt * used_n
    if m.errors or o.GetNumberOfCells() == 0 or end > 3.0 + 1e-9 or \
            field_value(o, "PathStepsMissing") or \
            not any("within the input's times" in w for w in m.warnings):
        fail("automatic scales (%g, %d): dt %s x %s ends at %s, %s %s" %
             (dt, steps, used_dt, used_n, end, m.errors, m.warnings))
    elif dt > 0 and used_dt != dt or steps > 0 and used_n != steps:
        fail("automatic scales: a scale typed in changed (%s, %s)" % (used_dt, used_n))
    print("automatic scales (%g, %d): %s x %s, ending at %.12g" % (dt, steps, used_dt, used_n,
                                                                  end))

if failures:
    sys.exit(1)
print("OK")
