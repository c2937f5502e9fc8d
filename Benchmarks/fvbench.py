"""Helpers shared by the benchmark scripts: timing, the machine line, the
analytic fields and the filter runs of the work-precision report (with their
vertex errors and the knee of a work-precision curve), the rotation flow
volume of a given size, the offscreen window with the smoke mapper, and VTK's
projected-tetrahedra mapper set up as the peer of the smoke (same colour,
same optical depth per unit length)."""
import math
import os
import platform
import statistics
import time


def best(f, repeat=3):
    """(the shortest of `repeat` timings of f(), f's last result)."""
    times, r = [], None
    for _ in range(repeat):
        s = time.perf_counter()
        r = f()
        times.append(time.perf_counter() - s)
    return min(times), r


def machine():
    """CPU, cores, memory, platform and Python version, one line."""
    cpu = platform.processor() or platform.machine()
    mem = 0.0
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
        for line in open("/proc/meminfo"):
            if line.startswith("MemTotal"):
                mem = int(line.split()[1]) / 2 ** 20
    except OSError:
        pass
    return "%s, %d cores, %.0f GiB, %s, Python %s" % (
        cpu, os.cpu_count(), mem, platform.platform(terse=True), platform.python_version())


def load():
    """The load average (1, 5, 15 minutes), for the machine line of a benchmark."""
    return "load average %.2f %.2f %.2f" % os.getloadavg()


def spread(values, fmt="%.3g"):
    """'min / median / max' of values."""
    return " / ".join(fmt % v for v in (min(values), statistics.median(values), max(values)))


def knee(xs, ys):
    """Index of the knee of a decreasing log-log curve y(x): the point farthest
    below the chord from the first to the last point (Kneedle)."""
    import numpy as np
    lx, ly = np.log10(xs), np.log10(ys)
    if len(lx) < 3:
        return len(lx) - 1
    d = (ly[-1] - ly[0]) * (lx - lx[0]) - (lx[-1] - lx[0]) * (ly - ly[0])
    return int(np.argmax(-d * np.sign(lx[-1] - lx[0])))


def analytic(kind, bounds, dims=9, matrix=None):
    """The image data of vtkAnalyticFlowSource's flow `kind` ("Rotation",
    "Hill", ...) on `bounds`, dims^3 samples, with `matrix` for "Linear"."""
    from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource
    src = vtkAnalyticFlowSource()
    getattr(src, "SetFlowTypeTo" + kind)()
    src.SetModelBounds(*bounds)
    src.SetDimensions(dims, dims, dims)
    if matrix is not None:
        src.SetMatrix(*matrix)
    src.Update()
    return src.GetOutput()


def make_filter(field, centre, radius, dt, steps, sides, exact_field=False, **kw):
    """A vtkFlowVolumeFilter on `field` without refinement, with seed points,
    without clamping the seed; exact_field: the closed form of an analytic
    field instead of its samples; kw: further Set<Name>(value) calls."""
    from flowvolumes.FlowVolumesFilters import vtkFlowVolumeFilter
    fv = vtkFlowVolumeFilter()
    fv.SetInputData(field)
    fv.SetSeedCenter(*centre)
    fv.SetSeedRadius(radius)
    fv.SetNumberOfSides(sides)
    fv.SetTimeStep(dt)
    fv.SetNumberOfSteps(steps)
    fv.SetRefinement(0)
    fv.SetComputeSeedPoints(1)
    fv.SetUseAnalyticField(1 if exact_field else 0)
    fv.SetClampSeedToBounds(0)
    for k, v in kw.items():
        getattr(fv, "Set" + k)(v)
    return fv


def run_filter(fv, repeat=3):
    """Best of `repeat` runs of fv: a dict of its time, points, point times,
    seed points, vertex states, tets and the counts it reports."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    def go():
        fv.Modified()
        fv.Update()
        return fv.GetOutput()
    t, out = best(go, repeat)
    fd = out.GetFieldData()
    res = {
        "time": t,
        "points": vtk_to_numpy(out.GetPoints().GetData()).astype(float),
        "t": vtk_to_numpy(out.GetPointData().GetArray("Time")).astype(float),
        "seed": vtk_to_numpy(out.GetPointData().GetArray("SeedPoint")).astype(float),
        "state": vtk_to_numpy(out.GetPointData().GetArray("VertexState")),
        "tets": vtk_to_numpy(out.GetCells().GetConnectivityArray()).reshape(-1, 4).astype(np.int64),
        "evals": fd.GetArray("VelocityEvaluations").GetValue(0),
        "splits": fd.GetArray("Splits").GetValue(0),
        "inverted": fd.GetArray("InvertedTets").GetValue(0),
    }
    return res


def errors(res, exact):
    """(max, RMS) distance of the vertices of run_filter's `res` to `exact`,
    and the relative error of the tets' total volume."""
    import numpy as np
    import fvexact
    d = np.linalg.norm(res["points"] - exact, axis=1)
    v = fvexact.tet_volumes(res["points"], res["tets"]).sum()
    ve = fvexact.tet_volumes(exact, res["tets"]).sum()
    return float(d.max()), float(np.sqrt(np.mean(d * d))), abs(v - ve) / abs(ve)


def rotation_volume(target):
    """A flow volume of solid-body rotation (half a turn of a seed at x = 0.5)
    with about `target` tets, no refinement."""
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
    from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter
    rot = vtkAnalyticFlowSource()
    rot.SetFlowTypeToRotation()
    rot.SetModelBounds(-1, 1, -1, 1, -1, 1)
    rot.SetDimensions(9, 9, 9)
    fv = vtkFlowVolumeFilter()
    fv.SetInputConnection(rot.GetOutputPort())
    fv.SetSeedCenter(0.5, 0, 0)
    fv.SetSeedRadius(0.25)
    fv.SetNumberOfSides(max(8, int(round(math.sqrt(target / 40.0) * 3))))
    fv.SetRefinement(0)
    fv.SetNumberOfSteps(1)
    fv.Update()
    steps = max(1, int(round(target / fv.GetOutput().GetNumberOfCells())))
    fv.SetNumberOfSteps(steps)
    fv.SetTimeStep(4.5 / steps)
    fv.Update()
    g = vtkUnstructuredGrid()
    g.ShallowCopy(fv.GetOutput())
    return g


def offscreen_render(grid, w, h):
    """An offscreen w x h window, black background, no multisampling, with
    vtkFlowVolumeMapper drawing `grid`: (window, renderer, mapper, volume)."""
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    from flowvolumes.FlowVolumesRendering import vtkFlowVolumeMapper
    ren = vtkRenderer()
    ren.SetBackground(0, 0, 0)
    rw = vtkRenderWindow()
    rw.SetMultiSamples(0)
    rw.SetSize(w, h)
    rw.SetOffScreenRendering(1)
    rw.AddRenderer(ren)
    mapper = vtkFlowVolumeMapper()
    mapper.SetInputData(grid)
    vol = vtkVolume()
    vol.SetMapper(mapper)
    ren.AddVolume(vol)
    return rw, ren, mapper, vol


def peer_volume(grid, tau, color, legacy=False):
    """vtkOpenGLProjectedTetrahedraMapper on grid (a constant point scalar
    "One" is added), colour `color`, optical depth tau per unit length.

    The peer's convention (VTK 9.2, vtkOpenGLProjectedTetrahedraMapper::
    ProjectTetrahedra and vtkglProjectedTetrahedraFS.glsl): the scalar opacity
    a of a vertex (vtkProjectedTetrahedraMapper::MapScalarsToColors, stored
    as a byte, floor(255.9999 a) / 255) is an attenuation coefficient, not an
    opacity: at the thick vertex the thickness d (eye space) is divided by
    ScalarOpacityUnitDistance u, and each fragment draws alpha =
    1 - exp(-a d / u). So the optical depth per unit length is a / u: a = 1
    (exactly 255 / 255) and u = 1 / tau give tau. (vtkVolumeProperty's
    documentation, "over a distance of 1.0 units a given opacity is
    accumulated", is the ray caster's convention; with it, a = 1 - exp(-tau)
    and u = 1, the peer draws (1 - exp(-tau)) per unit length, much dimmer
    when tau > 1: `legacy` sets that, to measure the old figures.)"""
    from vtkmodules.vtkCommonCore import vtkFloatArray
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolume, vtkVolumeProperty
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLProjectedTetrahedraMapper
    one = vtkFloatArray()
    one.SetName("One")
    one.SetNumberOfTuples(grid.GetNumberOfPoints())
    one.Fill(1.0)
    grid.GetPointData().SetScalars(one)
    pt = vtkOpenGLProjectedTetrahedraMapper()
    pt.SetInputData(grid)
    prop = vtkVolumeProperty()
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(0.0, *color)
    ctf.AddRGBPoint(2.0, *color)
    otf = vtkPiecewiseFunction()
    if legacy:
        a, unit = 1.0 - math.exp(-tau), 1.0
    else:
        a, unit = (1.0, 1.0 / tau) if tau > 0 else (0.0, 1.0)
    otf.AddPoint(0.0, a)
    otf.AddPoint(2.0, a)
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(unit)
    vol = vtkVolume()
    vol.SetMapper(pt)
    vol.SetProperty(prop)
    return vol


def frame_times(rw, ren, read_back, frames):
    """The times of `frames` renders, the camera turned 1 degree before each
    (turned back at the end, not re-rendered); read_back() waits for the
    frame (reads pixels)."""
    cam = ren.GetActiveCamera()
    times = []
    for _ in range(frames):
        cam.Azimuth(1.0)
        t = time.perf_counter()
        rw.Render()
        read_back()
        times.append(time.perf_counter() - t)
    cam.Azimuth(-float(frames))
    return times


def frame_time(rw, ren, read_back, frames):
    """Median of frame_times."""
    return statistics.median(frame_times(rw, ren, read_back, frames))


def pixel_data(rw, w, h):
    """The RGB pixels of the window's w x h front buffer (rows from the
    bottom) as a vtkUnsignedCharArray."""
    from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
    px = vtkUnsignedCharArray()
    rw.GetPixelData(0, 0, w - 1, h - 1, 0, px, 0)
    return px


def exact_smoke(grid, ren, tau, color):
    """The exact smoke of grid as ren shows it (vtkFlowVolumeRayIntegrator):
    (optical depth per pixel, vtkDoubleArray; RGB image over black,
    vtkUnsignedCharArray)."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkUnsignedCharArray
    from flowvolumes.FlowVolumesRendering import vtkFlowVolumeRayIntegrator
    ray = vtkFlowVolumeRayIntegrator()
    ray.SetTau(tau)
    depth = vtkDoubleArray()
    ray.ComputeOpticalDepth(grid, ren, depth)
    image = vtkUnsignedCharArray()
    vtkFlowVolumeRayIntegrator.Composite(depth, color, (0, 0, 0), image)
    return depth, image
