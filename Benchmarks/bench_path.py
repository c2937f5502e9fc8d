"""Path volumes against VTK's particle paths (issue 15, item 8), VTK Python.

The sibling of bench_streak.py, on the same field (vtkAnalyticFlowSource's
Unsteady Rotation on a 17^3 image, sampled as a time series, a step every
0.01; neither side evaluates the closed form) and the same seed planes.
The path volume (vtkFlowVolumeFilter, VolumeType PATH_VOLUME, StartTime at
a step of the series, TimeStep the series' spacing, NumberOfSteps layers,
refinement off, RK4 with 2 sub-steps per step: the time series walked in
one Update) and the peer, vtkParticlePathFilter (vtkParticleTracerBase: it
integrates each particle from one input step to the next with its fixed
step of half the interval, so RK4 with 2 steps per interval: equal
integration work; one injection, at its StartTime, no reinjection;
StaticSeeds, StaticMesh, no vorticity: its best settings), seeded with the
path volume's own seed points (its output 1), each with its own source,
over the same span (the peer's TerminationTime the series' time at the
path volume's last layer), fresh filters on each repeat.

Figures: the total time of each side, the vertex-steps (particle advances
of one input interval) a second, and their ratios (peer time / path-volume
time) with min / median / max over the repeats. Checked on every run: both
sides advanced every seed vertex over every interval, and the path
volume's last layer equals the peer's final positions within TOLERANCE
(the same RK4 steps from the same points in the same interpolated field:
they differ by round-off only; the measured maximum is printed).

    PYTHONPATH=<build>/lib/python3/dist-packages python3 bench_path.py [--quick]
"""
import os
import statistics
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersFlowPaths import vtkParticlePathFilter, vtkParticleTracerBase
from flowvolumes.FlowVolumesFilters import vtkFlowVolumeFilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fvbench import machine  # noqa: E402
from bench_streak import FIRST, load, seed_plane, series, spread, step_times, streak_volume  # noqa: E402

QUICK = "--quick" in sys.argv
# The largest distance allowed between the path volume's last layer and the
# peer's final positions. The peer writes float32 points: in [-1, 1]^3 each
# coordinate is rounded by at most 2^-25 (3.0e-8), the distance by at most
# 5.2e-8; the sides integrate in double, so the rest is round-off. Measured:
# at most 3e-8 (docs/benchmarks.md). One input interval more or less, a
# shifted start time or a field not interpolated in time the same way would
# move the points by about 6e-3 (one interval's displacement) or more.
TOLERANCE = 1e-7


def path_volume(steps, seed, layers, threads):
    return streak_volume(steps, seed, layers, threads, vtkFlowVolumeFilter.PATH_VOLUME)


def peer(steps, points, layers):
    pts = vtkPoints()
    pts.SetData(points.GetData())
    verts = vtkCellArray()
    for i in range(pts.GetNumberOfPoints()):
        verts.InsertNextCell(1)
        verts.InsertCellPoint(i)
    seeds = vtkPolyData()
    seeds.SetPoints(pts)
    seeds.SetVerts(verts)
    p = vtkParticlePathFilter()
    src = series(steps)
    p.SetInputConnection(src.GetOutputPort())
    p.SetInputData(1, seeds)  # its seed port
    times = step_times(steps, FIRST, layers + 1)
    p.SetStartTime(times[0])
    p.SetTerminationTime(times[-1])  # the steps' own values (it stalls on round-off)
    p.SetIntegratorType(vtkParticleTracerBase.RUNGE_KUTTA4)
    p.SetForceReinjectionEveryNSteps(0)  # one injection: a path
    p.SetStaticSeeds(1)
    p.SetMeshOverTimeToStatic()
    p.SetComputeVorticity(False)
    p.SetIgnorePipelineTime(1)  # driven by its TerminationTime, as ParaView's Particle Path
    return p, src, seeds


def last_layer(fv, layers):
    out = fv.GetOutput()
    step = vtk_to_numpy(out.GetPointData().GetArray("StepIndex"))
    xyz = vtk_to_numpy(out.GetPoints().GetData())
    return xyz[step == layers]


def peer_finals(p):
    """The last point of each particle's path, by the seed it was injected at,
    and the number of advances (points past each path's first)."""
    out = p.GetOutput()
    lines = out.GetLines()
    offsets = vtk_to_numpy(lines.GetOffsetsArray())
    conn = vtk_to_numpy(lines.GetConnectivityArray())
    xyz = vtk_to_numpy(out.GetPoints().GetData())
    injected = vtk_to_numpy(out.GetPointData().GetArray("InjectedPointId"))
    last = conn[offsets[1:] - 1]
    finals = np.zeros((len(last), 3))
    finals[injected[last]] = xyz[last]
    # Each path starts with its injection point written twice (at StartTime);
    # every later point is one advance of one input interval.
    return finals, len(conn) - 2 * len(last), len(last)


def run(resolution, layers, repeats):
    steps = layers + 10
    seed = seed_plane(resolution)
    rows, worst = {}, 0.0
    for threads in (1, 0):
        res, ratios_time, ratios_rate = [], [], []
        for _ in range(repeats):
            fv, keep = path_volume(steps, seed, layers, threads)
            s = time.perf_counter()
            fv.Update()
            ft = time.perf_counter() - s
            seeds = fv.GetOutputDataObject(1).GetPoints()
            nseed = seeds.GetNumberOfPoints()
            mine = last_layer(fv, layers)
            fd = fv.GetOutput().GetFieldData()
            substeps = fd.GetArray("AcceptedSubSteps").GetValue(0)
            missing = fd.GetArray("PathStepsMissing").GetValue(0)
            fwork = nseed * layers
            # 2 RK4 sub-steps an interval; where a layer's time (StartTime + n
            # TimeStep) misses the series' step time by round-off, one more,
            # round-off short, at the step: at most one per interval.
            assert missing == 0 and len(mine) == nseed and 2 * fwork <= substeps <= 3 * fwork, (
                "path volume: %d steps missing, %d of %d vertices in the last layer, "
                "%d sub-steps (expected 2 to 3 x %d)" % (missing, len(mine), nseed, substeps,
                                                        fwork))
            pr, *keep2 = peer(steps, seeds, layers)
            s = time.perf_counter()
            pr.Update()
            pt = time.perf_counter() - s
            finals, pwork, particles = peer_finals(pr)
            assert particles == nseed and pwork == fwork, (
                "peer: %d particles (expected %d), %d advances (expected %d)" % (
                    particles, nseed, pwork, fwork))
            dist = float(np.max(np.linalg.norm(finals - mine, axis=1)))
            assert dist <= TOLERANCE, "final positions differ by %.3g > %.3g" % (dist, TOLERANCE)
            worst = max(worst, dist)
            verts = fv.GetOutput().GetNumberOfPoints()
            ratios_time.append(pt / ft)
            ratios_rate.append((fwork / ft) / (pwork / pt))
            res.append((verts, pr.GetOutput().GetNumberOfPoints(), ft, pt, fwork / ft, pwork / pt,
                        substeps / fwork))
        rows[threads] = (res, ratios_time, ratios_rate)
    return seed.GetNumberOfPoints(), rows, worst


def main():
    print("machine:", machine())
    print("load average before:", load())
    layers = 6 if QUICK else 20
    repeats = 1 if QUICK else 3
    sizes = [8] if QUICK else [21, 70]
    print("\n%d layers (input intervals), RK4 2 steps each, %d repeats" % (layers, repeats))
    print("\n| seed vertices | path volume vertices / peer points | threads | "
          "total time, path volume / peer (ms) | time ratio peer / path volume "
          "min / median / max | vertex-steps a second, path volume / peer (M) | "
          "rate ratio min / median / max |")
    print("|---|---|---|---|---|---|---|")
    worst = 0.0
    for n in sizes:
        nseed, rows, w = run(n, layers, repeats)
        worst = max(worst, w)
        for threads, (res, rt, rr) in sorted(rows.items(), reverse=True):
            med = lambda i: statistics.median(r[i] for r in res)  # noqa: E731
            print("| %d | %d / %d | %s | %.1f / %.1f | %s | %.2f / %.2f | %s |" % (
                nseed, res[0][0], res[0][1], "1" if threads == 1 else "all", 1e3 * med(2),
                1e3 * med(3), spread(rt), 1e-6 * med(4), 1e-6 * med(5), spread(rr)))
        print("(path volume RK4 sub-steps per vertex-step at %d seeds: %.3f)" % (
            nseed, rows[1][0][0][6]))
    print("\nlargest distance, path volume's last layer to the peer's final positions: %.3g "
          "(allowed %.3g)" % (worst, TOLERANCE))
    print("load average after:", load())


if __name__ == "__main__":
    main()
