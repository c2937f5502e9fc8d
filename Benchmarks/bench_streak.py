"""Streak volumes against VTK's streak lines (issue 15, item 8), VTK Python.

The field: vtkAnalyticFlowSource's Unsteady Rotation on a 17^3 image,
sampled as a time series (TIME_STEPS every 0.01; neither side evaluates the
closed form). The streak volume (vtkFlowVolumeFilter, VolumeType
STREAK_VOLUME, one release per input step, NumberOfSteps layers, refinement
off, RK4 with 2 sub-steps per step) and the peer, vtkStreaklineFilter
(vtkParticleTracerBase: it integrates each particle from one input step to
the next with its fixed step of half the interval, so RK4 with 2 steps per
interval: equal integration work; ForceReinjectionEveryNSteps 1, the streak
line's release every step; StaticSeeds, StaticMesh, no vorticity: its best
settings), seeded with the streak volume's own seed points (its output 1),
each with its own source so their time requests do not interfere, played
frame by frame over the same view times (the streak volume by UpdateTimeStep,
the peer by its TerminationTime), fresh filters on each repeat.

Figures: the time per animation frame (the last frame, where each holds
`layers` releases: about 10^4 or 10^5 vertices), the particle advances
(one input interval each) a second over all frames, and their ratios
(peer time / streak-volume time) with min / median / max over the repeats;
then the streak volume alone over 100 frames after it is full (flat: the
median of the first 10 frames against the last 10), with the peer's for
contrast (it keeps every particle it released).

Full mode adds the flatness at about 10^5 vertices (a 70 x 70 seed plane),
the streak volume alone; --flat-only runs only that.

    PYTHONPATH=<build>/lib/python3/dist-packages python3 bench_streak.py [--quick | --flat-only]
"""
import os
import statistics
import sys
import time

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.vtkFiltersFlowPaths import vtkParticleTracerBase, vtkStreaklineFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fvbench import machine  # noqa: E402

QUICK = "--quick" in sys.argv
SPACING = 0.01
FIRST = 5  # the first release at the 6th step


def series(steps):
    src = vtkAnalyticFlowSource()
    src.SetFlowTypeToUnsteadyRotation()
    src.SetModelBounds(-1, 1, -1, 1, -1, 1)
    src.SetDimensions(17, 17, 17)
    src.SetTimeInterval(0.0, SPACING * (steps - 1))
    src.SetNumberOfTimeSteps(steps)
    return src


def seed_plane(n):
    # Across the flow (v_y = w x > 0 near y = 0, x > 0), off the image's grid
    # planes.
    y = 0.0301
    plane = vtkPlaneSource()
    plane.SetOrigin(0.2013, y, -0.9017)
    plane.SetPoint1(0.8013, y, -0.9017)
    plane.SetPoint2(0.2013, y, -0.5017)
    plane.SetResolution(n, n)
    plane.Update()
    return plane.GetOutput()


def streak_volume(steps, seed, layers, threads, volume_type=vtkFlowVolumeFilter.STREAK_VOLUME):
    """The filter on the series of `steps` steps from the seed (a streak
    volume, or volume_type), RK4 with 2 sub-steps, no refinement, no caps;
    returns it and its source."""
    fv = vtkFlowVolumeFilter()
    src = series(steps)
    fv.SetInputConnection(src.GetOutputPort())
    fv.SetSeedType(vtkFlowVolumeFilter.SOURCE)
    fv.SetSourceData(seed)
    fv.SetVolumeType(volume_type)
    fv.SetStartTime(step_times(steps, FIRST, 1)[0])
    fv.SetTimeStep(SPACING)
    fv.SetNumberOfSteps(layers)
    fv.SetIntegrator(vtkFlowVolumeFilter.RUNGE_KUTTA_4)
    fv.SetNumberOfSubSteps(2)
    fv.SetRefinement(0)
    fv.SetMaximumNumberOfVertices(10 ** 7)
    fv.SetMaximumNumberOfTets(10 ** 9)
    fv.SetNumberOfThreads(threads)
    return fv, src


def peer(steps, points):
    pts = vtkPoints()
    pts.SetData(points.GetData())
    verts = vtkCellArray()
    for i in range(pts.GetNumberOfPoints()):
        verts.InsertNextCell(1)
        verts.InsertCellPoint(i)
    seeds = vtkPolyData()
    seeds.SetPoints(pts)
    seeds.SetVerts(verts)
    p = vtkStreaklineFilter()
    src = series(steps)
    p.SetInputConnection(src.GetOutputPort())
    p.SetInputData(1, seeds)  # its seed port
    p.SetStartTime(step_times(steps, FIRST, 1)[0])
    p.SetIntegratorType(vtkParticleTracerBase.RUNGE_KUTTA4)
    p.SetForceReinjectionEveryNSteps(1)
    p.SetStaticSeeds(1)
    p.SetMeshOverTimeToStatic()
    p.SetComputeVorticity(False)
    # Driven by its TerminationTime (its own convention; the pipeline time
    # ignored), as ParaView's Streak Line does.
    p.SetIgnorePipelineTime(1)
    return p, src, seeds


def step_times(steps, first, count):
    """The series' own time values, from step `first` on: both sides are
    played at exactly the steps' times (vtkStreaklineFilter stalls when its
    TerminationTime misses a step's time by round-off)."""
    src = series(steps)
    src.UpdateInformation()
    times = src.GetOutputInformation(0).Get(SDDP.TIME_STEPS())
    return list(times)[first:first + count]


def play(alg, frames, count):
    """Per-frame times and particle advances of playing alg over frames."""
    times, work = [], []
    for t in frames:
        s = time.perf_counter()
        if isinstance(alg, vtkParticleTracerBase):
            alg.SetTerminationTime(t)
            alg.Update()
        else:
            alg.UpdateTimeStep(t)
        times.append(time.perf_counter() - s)
        work.append(count(alg.GetOutput()))
    return times, work


def streak_work(out):
    a = out.GetFieldData().GetArray("FrameParticleAdvances")
    return a.GetValue(0) if a else 0


def peer_work(out):
    return out.GetNumberOfPoints()  # every particle alive moved one interval


def load():
    try:
        return open("/proc/loadavg").read().split()[0]
    except OSError:
        return "?"


def spread(xs):
    return "%.3g / %.3g / %.3g" % (min(xs), statistics.median(xs), max(xs))


def compare(resolution, layers, repeats):
    steps = layers + 10
    frames = step_times(steps, FIRST, layers + 1)
    seed = seed_plane(resolution)
    rows = {}
    for threads in (1, 0):
        ratios_frame, ratios_rate, res = [], [], []
        for _ in range(repeats):
            fv, keep = streak_volume(steps, seed, layers, threads)
            st, sw = play(fv, frames, streak_work)
            points = fv.GetOutputDataObject(1).GetPoints()
            pr, *keep2 = peer(steps, points)
            pt, pw = play(pr, frames, peer_work)
            verts = fv.GetOutput().GetNumberOfPoints()
            srate, prate = sum(sw) / sum(st), sum(pw) / sum(pt)
            ratios_frame.append(pt[-1] / st[-1])
            ratios_rate.append(srate / prate)
            res.append((verts, pr.GetOutput().GetNumberOfPoints(), st[-1], pt[-1], srate, prate))
        rows[threads] = (res, ratios_frame, ratios_rate)
    return seed.GetNumberOfPoints(), rows


def flat(resolution, layers, frames_after, with_peer=True):
    steps = layers + frames_after + 11
    frames = step_times(steps, FIRST, layers + frames_after + 1)
    seed = seed_plane(resolution)
    fv, keep = streak_volume(steps, seed, layers, 0)
    st, _ = play(fv, frames, streak_work)
    st = st[layers + 1:]
    head = (fv.GetOutput().GetNumberOfPoints(), statistics.median(st[:10]),
            statistics.median(st[-10:]))
    if not with_peer:
        return head
    pr, *keep2 = peer(steps, fv.GetOutputDataObject(1).GetPoints())
    pt, _ = play(pr, frames, peer_work)
    pt = pt[layers + 1:]
    return head + (statistics.median(pt[:10]), statistics.median(pt[-10:]),
                   pr.GetOutput().GetNumberOfPoints())


def main():
    print("machine:", machine())
    print("load average before:", load())
    if "--flat-only" in sys.argv:  # only the 10^5-vertex flatness
        v, s10, s_last = flat(70, 20, 100, with_peer=False)
        print("streak volume over 100 frames after it is full (%d vertices): median first 10 "
              "frames %.2f ms, last 10 %.2f ms" % (v, 1e3 * s10, 1e3 * s_last))
        print("load average after:", load())
        return
    layers = 6 if QUICK else 20
    repeats = 1 if QUICK else 3
    sizes = [(8, layers)] if QUICK else [(21, layers), (70, layers)]
    print("\n| seed vertices | streak volume vertices (last frame) | peer particles | threads | "
          "time per frame, streak volume / peer (ms) | frame-time ratio peer / streak "
          "min / median / max | particle advances a second, streak volume / peer (M) | "
          "rate ratio min / median / max |")
    print("|---|---|---|---|---|---|---|---|")
    for n, l in sizes:
        nseed, rows = compare(n, l, repeats)
        for threads, (res, rf, rr) in sorted(rows.items(), reverse=True):
            med = lambda i: statistics.median(r[i] for r in res)  # noqa: E731
            print("| %d | %d | %d | %s | %.1f / %.1f | %s | %.2f / %.2f | %s |" % (
                nseed, res[0][0], res[0][1], "1" if threads == 1 else "all", 1e3 * med(2),
                1e3 * med(3), spread(rf), 1e-6 * med(4), 1e-6 * med(5), spread(rr)))
    after = 10 if QUICK else 100
    v, s10, s_last, p10, p_last, pn = flat(8 if QUICK else 21, layers, after)
    print("\nstreak volume over %d frames after it is full (%d vertices): median first 10 frames "
          "%.2f ms, last 10 %.2f ms; the peer %.2f ms then %.2f ms (%d particles at the end)" % (
              after, v, 1e3 * s10, 1e3 * s_last, 1e3 * p10, 1e3 * p_last, pn))
    if not QUICK:
        # About 10^5 vertices: the streak volume alone (the peer, keeping
        # every release, would advance some 3.6e7 particles over these frames:
        # about 6 minutes at its rate).
        v, s10, s_last = flat(70, layers, after, with_peer=False)
        print("streak volume over %d frames after it is full (%d vertices): median first 10 "
              "frames %.2f ms, last 10 %.2f ms (the peer not run)" % (after, v, 1e3 * s10,
                                                                     1e3 * s_last))
    print("load average after:", load())


if __name__ == "__main__":
    main()
