"""Helpers shared by the benchmark scripts: timing, the machine line, the
rotation flow volume of a given size, and VTK's projected-tetrahedra mapper
set up as the peer of the smoke (same colour, same opacity per unit length)."""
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


def peer_volume(grid, tau, color):
    """vtkOpenGLProjectedTetrahedraMapper on grid (a constant point scalar
    "One" is added), colour `color`, opacity tau per unit length."""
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
    a = 1.0 - math.exp(-tau)
    otf.AddPoint(0.0, a)
    otf.AddPoint(2.0, a)
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(1.0)
    vol = vtkVolume()
    vol.SetMapper(pt)
    vol.SetProperty(prop)
    return vol


def frame_time(rw, ren, read_back, frames):
    """Median time of `frames` renders, the camera turned 1 degree before
    each; read_back() waits for the frame (reads pixels)."""
    cam = ren.GetActiveCamera()
    times = []
    for _ in range(frames):
        cam.Azimuth(1.0)
        t = time.perf_counter()
        rw.Render()
        read_back()
        times.append(time.perf_counter() - t)
    cam.Azimuth(-float(frames))
    return statistics.median(times)
