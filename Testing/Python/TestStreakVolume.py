"""Streak volumes in the filter (VolumeType STREAK_VOLUME), plain VTK Python.

The field: vtkAnalyticFlowSource's Unsteady Rotation, v = w(t) (-y, x, 0) +
(0, 0, W (1 + eps cos f t)), w(t) = Omega (1 + eps sin f t), whose flow map
is a rigid motion (reimplemented here from the formulas, not from the C++
header). Checked:
 1. 24 frames played forward with UseAnalyticField (the closed form): every
    vertex at the closed-form image of its release point (SeedPoint) from
    its release time (view time - Time) to the view time; each frame bit
    for bit the streak volume a fresh filter builds at that time; one
    rebuild in all; the particle advances per frame flat once the streak is
    full, and a fraction of what a fresh build at the last frame costs.
 2. A jump back and a parameter change rebuild (and equal a fresh build).
 3. The same flow as an in-memory time series (the source's samples, 41
    steps: one release per step): the steps read per frame only those from the last release to
    the view time, at most 3 held, none sampled outside, each frame bit for
    bit a fresh build, within the a priori time-interpolation bound of the
    closed form.
 4. Before StartTime: empty, one warning for several frames. No view time:
    StartTime + NumberOfSteps TimeStep. After the last step: the last step,
    warned.
 5. Errors: BACKWARD, a TimeStep longer than the series' spacing, StartTime
    outside the steps.
 6. A steady input: the streak volume with all layers released is the flow
    volume (the same tets, the points to round-off: RK4, no refinement); the output declares
    the time range [StartTime, StartTime + N dt].
"""
import math
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter
from fvtestmessages import Messages

OMEGA, EPS, FREQ, AXIAL = 1.0, 0.25, 2.0 * math.pi, 0.5
T0, DT, N = 0.2, 0.05, 10
failures = []


def fail(msg):
    print("FAILED:", msg)
    failures.append(msg)


def flow_map(p, t0, t):
    """The Unsteady Rotation's flow map from (p, t0) to t (p: n x 3; t0: n)."""
    ang = OMEGA * ((t - t0) + EPS * (np.cos(FREQ * t0) - np.cos(FREQ * t)) / FREQ)
    lift = AXIAL * ((t - t0) + EPS * (np.sin(FREQ * t) - np.sin(FREQ * t0)) / FREQ)
    c, s = np.cos(ang), np.sin(ang)
    return np.stack([c * p[:, 0] - s * p[:, 1], s * p[:, 0] + c * p[:, 1], p[:, 2] + lift], axis=1)


def source(steps=81):
    src = vtkAnalyticFlowSource()
    src.SetFlowTypeToUnsteadyRotation()
    src.SetModelBounds(-1, 1, -1, 1, -1, 1)
    src.SetDimensions(9, 9, 9)  # linear in space: trilinear interpolation is exact
    src.SetTimeInterval(0.0, 2.0)
    src.SetNumberOfTimeSteps(steps)
    return src


def streak(src, analytic=1, t0=T0, dt=DT, n=N):
    fv = vtkFlowVolumeFilter()
    fv.SetInputConnection(src.GetOutputPort())
    fv.SetUseAnalyticField(analytic)
    fv.SetVolumeType(vtkFlowVolumeFilter.STREAK_VOLUME)
    fv.SetStartTime(t0)
    fv.SetTimeStep(dt)
    fv.SetNumberOfSteps(n)
    fv.SetSeedCenter(0.5, 0.0, -0.8)
    fv.SetSeedNormal(0, 1, 0)
    fv.SetSeedRadius(0.12)
    fv.SetAlignSeedWithFlow(0)
    fv.SetComputeSeedPoints(1)
    # The closed form by DOPRI5's dense output: vertices off by the order of
    # the tolerance (3e-5 at the default 1e-6 x the diagonal); 1e-8 keeps
    # them within the 1e-5 the closed-form checks ask for.
    fv.SetAbsoluteTolerance(1e-8)
    fv.SetRelativeTolerance(1e-8)
    return fv


def fd(out, name):
    a = out.GetFieldData().GetArray(name)
    return None if a is None else a.GetValue(0)


def arrays(out):
    """Everything of an output that must match bit for bit."""
    r = {"points": vtk_to_numpy(out.GetPoints().GetData()).copy() if out.GetPoints() else None,
         "cells": vtk_to_numpy(out.GetCells().GetConnectivityArray()).copy()
         if out.GetNumberOfCells() else None}
    for kind, data in (("p", out.GetPointData()), ("c", out.GetCellData())):
        for i in range(data.GetNumberOfArrays()):
            r[kind + data.GetArrayName(i)] = vtk_to_numpy(data.GetArray(i)).copy()
    return r


def same(a, b):
    if a.keys() != b.keys():
        return "arrays %s vs %s" % (sorted(a), sorted(b))
    for k in a:
        if (a[k] is None) != (b[k] is None) or (a[k] is not None and not np.array_equal(a[k], b[k])):
            return "array %s differs" % k
    return ""


def closed_form_error(out, T):
    if out.GetNumberOfPoints() == 0:
        return 0.0
    pts = vtk_to_numpy(out.GetPoints().GetData())
    seed = vtk_to_numpy(out.GetPointData().GetArray("SeedPoint"))
    age = vtk_to_numpy(out.GetPointData().GetArray("Time"))
    state = vtk_to_numpy(out.GetPointData().GetArray("VertexState"))
    if state.any():
        fail("T %g: %d vertices stopped" % (T, np.count_nonzero(state)))
    return np.abs(pts - flow_map(seed, T - age, T)).max()


def fresh(make, T):
    f = make()
    f.UpdateTimeStep(T)
    return f.GetOutput()


# 1. Frames forward, the closed form.
src = source()
fv = streak(src)
seen = Messages(fv)
frames = [T0 + 0.037 * i for i in range(24)]
work = []
for i, T in enumerate(frames):
    fv.UpdateTimeStep(T)
    out = fv.GetOutput()
    err = closed_form_error(out, T)
    ref = fresh(lambda: streak(source()), T)
    diff = same(arrays(out), arrays(ref))
    work.append(fd(out, "FrameParticleAdvances"))
    if i < 3 or i % 6 == 0 or diff or not err < 1e-5:
        print("T %.3f: %d points, %d tets, error %.2g, action %d, advances %d%s" % (
            T, out.GetNumberOfPoints(), out.GetNumberOfCells(), err, fd(out, "StreakAction"),
            work[-1], ", " + diff if diff else ""))
    if not err < 1e-5:
        fail("T %g: vertex error %g against the closed form" % (T, err))
    if diff:
        fail("T %g: the incremental frame differs from a fresh build: %s" % (T, diff))
    if fd(out, "StreakAction") != (2 if i == 0 else 1) or fd(out, "StreakRebuilds") != 1:
        fail("T %g: action %s, rebuilds %s" % (T, fd(out, "StreakAction"),
                                              fd(out, "StreakRebuilds")))
    if fd(out, "ViewTime") != T or out.GetInformation().Get(out.DATA_TIME_STEP()) != T:
        fail("T %g: ViewTime %s" % (T, fd(out, "ViewTime")))
    if i > 0 and (fd(out, "ExactParticles") != fd(ref, "ExactParticles") or
                  fd(out, "EstimatedParticles") != 0):
        fail("T %g: with history every new particle is integrated exactly" % T)
if seen.errors:
    fail("errors: %s" % seen.errors)
last = fv.GetOutput()
if last.GetNumberOfCells() == 0 or fd(last, "Releases") != math.floor((frames[-1] - T0) / DT) + 1:
    fail("last frame: %d tets, %s releases" % (last.GetNumberOfCells(), fd(last, "Releases")))
# Full from T0 + N DT = 0.7 on (frame 14): the work of a frame flat.
full = [w for T, w in zip(frames, work) if T > T0 + N * DT + DT]
rebuild = fd(ref, "FrameParticleAdvances")
print("advances per frame once full: %s; a fresh build at the last frame: %d" % (full, rebuild))
# A frame that crosses a release advances every particle, one that does not
# only carries the view: flat means no growth with the frames played.
half = len(full) // 2
if not full or max(full[half:]) > max(full[:half]) or \
        abs(np.mean(full[half:]) - np.mean(full[:half])) > 0.3 * np.mean(full[:half]):
    fail("the work per frame is not flat: %s" % full)
if not rebuild > 5 * max(full):
    fail("a fresh build (%d advances) is not much dearer than a frame (%s)" % (rebuild, full))

# 2. A jump back, a parameter change: rebuilt.
fv.UpdateTimeStep(0.5)
out = fv.GetOutput()
if fd(out, "StreakAction") != 2 or fd(out, "StreakRebuilds") != 2 or \
        same(arrays(out), arrays(fresh(lambda: streak(source()), 0.5))):
    fail("jump back: action %s, rebuilds %s" % (fd(out, "StreakAction"), fd(out, "StreakRebuilds")))
fv.SetNumberOfSteps(6)
fv.UpdateTimeStep(0.6)
out = fv.GetOutput()
if fd(out, "StreakAction") != 2 or same(arrays(out),
                                        arrays(fresh(lambda: streak(source(), n=6), 0.6))):
    fail("NumberOfSteps changed: action %s" % fd(out, "StreakAction"))
src.SetAmplitude(0.3)  # upstream changed: rebuilt
fv.UpdateTimeStep(0.65)
if fd(fv.GetOutput(), "StreakAction") != 2:
    fail("the source changed: action %s" % fd(fv.GetOutput(), "StreakAction"))
print("jump back, NumberOfSteps, the source changed: rebuilt")

# 3. The same flow as a time series in memory (the source's samples).
steps = 41
spacing = 2.0 / (steps - 1)
series = source(steps)
reads = []
series.AddObserver("StartEvent", lambda o, e: reads.append(
    o.GetOutputInformation(0).Get(SDDP.UPDATE_TIME_STEP())))
fs = streak(series, analytic=0)
seen = Messages(fs)
# A priori bound of linear interpolation in time: |v - v_lin| <= spacing^2 / 8
# max |v_tt|, carried over the oldest age N DT (the flow map is a rigid
# motion: errors add up without growth).
r_max = 0.5 + 0.12 + 1e-9
vtt = OMEGA * EPS * FREQ ** 2 * r_max + AXIAL * EPS * FREQ ** 2
bound = spacing ** 2 / 8.0 * vtt * N * DT
worst = 0.0
for i, T in enumerate(frames):
    reads.clear()
    fs.UpdateTimeStep(T)
    out = fs.GetOutput()
    err = closed_form_error(out, T)
    worst = max(worst, err)
    ref = fresh(lambda: streak(source(steps), analytic=0), T)
    diff = same(arrays(out), arrays(ref))
    # Steps between the last release before the previous frame and T.
    prev = frames[i - 1] if i else T0
    t_from = T0 + math.floor((prev - T0) / DT + 1e-9) * DT
    want = int(math.ceil(T / spacing - 1e-9)) - int(math.floor(t_from / spacing + 1e-9)) + 1
    if diff:
        fail("series T %g: the incremental frame differs from a fresh build: %s" % (T, diff))
    if not err <= bound:
        fail("series T %g: error %g above the interpolation bound %g" % (T, err, bound))
    if fd(out, "TimeStepsHeld") > 3 or fd(out, "OutsideTimeSamples") != 0 or \
            fd(out, "TimeStepsRead") > max(want, 2):
        fail("series T %g: read %s (at most %d), held %s, outside %s" % (
            T, fd(out, "TimeStepsRead"), max(want, 2), fd(out, "TimeStepsHeld"),
            fd(out, "OutsideTimeSamples")))
    if i > 0 and (fd(out, "StreakAction") != 1 or fd(out, "ExactParticles") != 0):
        fail("series T %g: action %s, exact particles %s" % (T, fd(out, "StreakAction"),
                                                             fd(out, "ExactParticles")))
print("time series (spacing %g): largest error %.3g (bound %.3g), last frame read %d steps" % (
    spacing, worst, bound, fd(fs.GetOutput(), "TimeStepsRead")))
if seen.errors:
    fail("series errors: %s" % seen.errors)

# 4. Before StartTime, no view time, after the last step.
fb = streak(source())
seen = Messages(fb)
for T in (0.0, 0.05, 0.1):
    fb.UpdateTimeStep(T)
    if fb.GetOutput().GetNumberOfPoints() or fd(fb.GetOutput(), "StreakAction") != 0:
        fail("before StartTime (T %g): not empty" % T)
notes = [w for w in seen.warnings if "before StartTime" in w]
if seen.errors or len(notes) != 1:
    fail("before StartTime: errors %s, notes %s" % (seen.errors, notes))
fn = streak(source())
fn.Update()
if abs(fd(fn.GetOutput(), "ViewTime") - (T0 + N * DT)) > 1e-12:
    fail("no view time: ViewTime %s" % fd(fn.GetOutput(), "ViewTime"))
fl = streak(source(21), analytic=0)
seen = Messages(fl)
fl.UpdateTimeStep(2.5)
if fd(fl.GetOutput(), "ViewTime") != 2.0 or not any("last time step" in w for w in seen.warnings):
    fail("after the last step: ViewTime %s, %s" % (fd(fl.GetOutput(), "ViewTime"), seen.warnings))
print("before StartTime: empty, one note; no view time: %g; after the last step: %g" % (
    fd(fn.GetOutput(), "ViewTime"), fd(fl.GetOutput(), "ViewTime")))

# 5. Errors.
for what, make, words in (
        ("backward", lambda: streak(source()), ("forward only",)),
        ("TimeStep over the spacing", lambda: streak(source(11), analytic=0, dt=0.3),
         ("TimeStep", "spacing")),
        ("StartTime outside", lambda: streak(source(11), analytic=0, t0=-1.0),
         ("StartTime", "outside"))):
    f = make()
    if what == "backward":
        f.SetIntegrationDirection(1)
    m = Messages(f)
    f.UpdateTimeStep(1.0)
    if f.GetOutput().GetNumberOfCells() or not any(all(w in e for w in words) for e in m.errors):
        fail("%s: %s" % (what, m.errors))
    print("%s: error '%s'" % (what, m.errors[0][:110] if m.errors else None))

# 6. A steady input: all released = the flow volume.
steady = vtkAnalyticFlowSource()
steady.SetFlowTypeToRotation()
steady.SetModelBounds(-1, 1, -1, 1, -1, 1)
steady.SetDimensions(9, 9, 9)
flow = streak(steady, analytic=0, t0=0.0)
flow.SetVolumeType(vtkFlowVolumeFilter.FLOW_VOLUME)
sv = streak(steady, analytic=0, t0=1.5)
for f in (flow, sv):
    f.SetIntegrator(vtkFlowVolumeFilter.RUNGE_KUTTA_4)
    f.SetRefinement(0)
flow.Update()
sv.UpdateInformation()
rng = sv.GetOutputInformation(0).Get(SDDP.TIME_RANGE())
sv.UpdateTimeStep(1.5 + N * DT)


def ordered(out):
    """The points in an order that round-off does not change."""
    p = vtk_to_numpy(out.GetPoints().GetData())
    key = np.round(p, 9)
    return p[np.lexsort((key[:, 2], key[:, 1], key[:, 0]))]


a, b = ordered(flow.GetOutput()), ordered(sv.GetOutput())
gap = np.abs(a - b).max() if a.shape == b.shape else float("inf")
print("steady: flow volume %d tets, streak volume %d tets, largest point difference %.2g, "
      "time range %s" % (flow.GetOutput().GetNumberOfCells(), sv.GetOutput().GetNumberOfCells(),
                         gap, rng))
# The same arithmetic but for the times the steps start at (t0 + j dt): round-off.
if not gap < 1e-12 or flow.GetOutput().GetNumberOfCells() != sv.GetOutput().GetNumberOfCells():
    fail("steady: the streak volume with all layers released is not the flow volume")
if rng is None or abs(rng[0] - 1.5) > 0 or abs(rng[1] - (1.5 + N * DT)) > 1e-12:
    fail("steady: time range %s" % (rng,))

if failures:
    print("%d failures" % len(failures))
    sys.exit(1)
print("OK")
