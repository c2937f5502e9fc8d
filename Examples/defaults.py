"""The first Apply on real data: the Flow Volume filter and representation with
all their defaults (nothing set but the input) on the project's real datasets
and on an analytic field scaled by 1e-3 and 1e3 in space and in speed (the
same flow in other units: the flow volumes must be the same up to the scale).

    pvbatch Examples/defaults.py --plugin <FlowVolumes.so> [--data <folder>] [--output <dir>] [--check]

For each case it prints the time step and number of steps the filter chose,
how far the flow volume reaches from the seed (as a fraction of the field's
diagonal), the share of its points inside the field (probed), and how many
pixels of the saved image the smoke changes; it writes <output>/defaults-<case>.png.
With --check it exits with status 1 unless every case reaches at least 10% of
the diagonal, keeps every point in the field (probed), and shows smoke on at
least 0.5% of the image, and the scaled tornadoes have time steps in the
ratio length / speed (to 1e-9) and the same number of tetrahedra within 5%. --only NAME runs the cases whose name starts with NAME. <folder> holds combustor/, office/, disk_out_ref/ and carotid/
as in pyvista/vtk-data's Data/ (this project reads them from ../shared/data by
default); cases whose files are missing are skipped.
"""
import argparse
import math
import time
import os
import sys

from paraview.simple import *
from paraview import servermanager
from vtkmodules.vtkFiltersCore import vtkProbeFilter
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                   "..", "..", "shared", "data"))
parser.add_argument("--output", default="flowvolumes-output")
parser.add_argument("--check", action="store_true")
parser.add_argument("--size", type=int, nargs=2, default=[800, 600])
parser.add_argument("--only", nargs="*", default=[])
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)
LoadPlugin(args.plugin, ns=globals())


def real_cases():
    d = args.data
    comb = os.path.join(d, "combustor", "combxyz.bin")
    if os.path.exists(comb):
        yield "combustor", lambda: PLOT3DReader(
            FileName=comb, QFileName=[os.path.join(d, "combustor", "combq.bin")],
            Functions=[200, 110])
    office = os.path.join(d, "office", "office.binary.vtk")
    if os.path.exists(office):
        yield "office", lambda: LegacyVTKReader(FileNames=[office])
    disk = os.path.join(d, "disk_out_ref", "disk_out_ref.ex2")
    if os.path.exists(disk):
        def exodus():
            r = ExodusIIReader(FileName=[disk])
            r.PointVariables = ["V"]
            return r
        yield "disk_out_ref", exodus
    carotid = os.path.join(d, "carotid", "carotid.vtk")
    if os.path.exists(carotid):
        yield "carotid", lambda: LegacyVTKReader(FileNames=[carotid])


def scaled_tornado(space, speed):
    """Crawfis' tornado (32^3 samples of the unit cube) with lengths times
    space and speeds times speed: a Transform scales the points and the
    vectors by space, a Calculator the vectors by speed / space."""
    def make():
        src = AnalyticFlow(Dimensions=[32, 32, 32])
        scaled = Transform(Input=src)
        scaled.Transform.Scale = [space, space, space]
        return Calculator(Input=scaled, ResultArrayName="Velocity",
                          Function="Velocity*%r" % (speed / space))
    return make


def cases():
    yield from real_cases()
    for space, speed in ((1.0, 1.0), (1e-3, 1e3), (1e3, 1e-3)):
        yield "tornado-space%g-speed%g" % (space, speed), scaled_tornado(space, speed)


def field_value(data, name, default=float("nan")):
    a = data.GetFieldData().GetArray(name)
    return a.GetTuple1(0) if a is not None and a.GetNumberOfTuples() else default


def lit_pixels(view, background):
    grab = vtkWindowToImageFilter()
    grab.SetInput(view.GetRenderWindow())
    grab.ReadFrontBufferOff()
    grab.Update()
    rgb = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    return int((np.abs(rgb - np.array(background)).max(axis=1) > 8).sum()), len(rgb)


def run(name, make):
    reader = make()
    reader.UpdatePipeline()
    fv = FlowVolume(Input=reader)  # every setting at its default
    start = time.perf_counter()
    fv.UpdatePipeline()
    elapsed = time.perf_counter() - start
    vol = servermanager.Fetch(fv)
    seed = servermanager.Fetch(OutputPort(fv, 1))
    field = servermanager.Fetch(reader)
    if field.IsA("vtkMultiBlockDataSet"):
        merged = MergeBlocks(Input=reader)
        field = servermanager.Fetch(merged)
    b = field.GetBounds()
    diagonal = math.sqrt(sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3)))
    centre = vtk_to_numpy(seed.GetPoints().GetData()).mean(axis=0)
    points = vtk_to_numpy(vol.GetPoints().GetData()) if vol.GetNumberOfPoints() else np.zeros((1, 3))
    reach = float(np.sqrt(((points - centre) ** 2).sum(axis=1)).max()) / diagonal
    # Every point of the flow volume (up to 20 000, evenly strided) probed
    # in the field: inside it, or not.
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.util.numpy_support import numpy_to_vtk
    sample = vtkPoints()
    sample.SetData(numpy_to_vtk(np.ascontiguousarray(points[::max(1, len(points) // 20000)]),
                                deep=True))
    probed = vtkPolyData()
    probed.SetPoints(sample)
    probe = vtkProbeFilter()
    probe.SetInputData(probed)
    probe.SetSourceData(field)
    probe.Update()
    mask = probe.GetOutput().GetPointData().GetArray(probe.GetValidPointMaskArrayName())
    inside = float(vtk_to_numpy(mask).mean()) if mask.GetNumberOfTuples() else 0.0

    view = CreateView("RenderView")
    view.ViewSize = args.size
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    background = [0.08, 0.09, 0.12]
    view.Background = background
    outline = Show(reader, view)
    outline.SetRepresentationType("Outline")
    smoke = Show(fv, view)  # the Flow Volume representation, its defaults
    Show(OutputPort(fv, 1), view)
    view.ResetCamera(False)
    Render(view)
    lit, total = lit_pixels(view, [round(255 * c) for c in background])
    smoke.Visibility = 0
    Render(view)
    lit_without, _ = lit_pixels(view, [round(255 * c) for c in background])
    smoke.Visibility = 1
    png = os.path.join(args.output, "defaults-%s.png" % name)
    SaveScreenshot(png, view, ImageResolution=args.size)
    shown = max(0, lit - lit_without) / total
    print("%-28s %5.1f s, dt %-10.4g steps %-5d tets %-8d reach %5.1f%% of the diagonal, inside %6.2f%%, "
          "smoke on %5.2f%% of the image -> %s"
          % (name, elapsed, field_value(vol, "TimeStepUsed"), int(field_value(vol, "NumberOfStepsUsed", -1)),
             vol.GetNumberOfCells(), 100 * reach, 100 * inside, 100 * shown, png))
    ok = reach >= 0.1 and inside >= 1.0 - 1e-9 and shown >= 0.005 and vol.GetNumberOfCells() > 0
    tets[name] = vol.GetNumberOfCells()
    steps[name] = field_value(vol, "TimeStepUsed")
    for proxy in (fv, reader):
        Delete(proxy)
    Delete(view)
    return ok


tets, steps = {}, {}
failed = [name for name, make in cases()
          if (not args.only or any(name.startswith(o) for o in args.only)) and not run(name, make)]
# The same flow in other units: the time step scales as length / speed
# exactly, the flow volume alike (its refinement decisions may differ by
# round-off, so the counts within 5%).
base = "tornado-space1-speed1"
scaled = [n for n in tets if n.startswith("tornado-")]
if base in tets and len(scaled) > 1:
    low, high = min(tets[n] for n in scaled), max(tets[n] for n in scaled)
    worst = 0.0
    for n in scaled:
        space, speed = (float(x) for x in n[len("tornado-space"):].split("-speed"))
        worst = max(worst, abs(steps[n] / (steps[base] * space / speed) - 1.0))
    print("scaled tornadoes: %d to %d tetrahedra; time steps within %.1e of length / speed"
          % (low, high, worst))
    if high > 1.05 * low or worst > 1e-9:
        failed.append("tornado scale invariance")
if failed:
    print("cases below the bounds (reach >= 10% of the diagonal, every point in the field, smoke on "
          ">= 0.5% of the image, scaled fields alike):", ", ".join(failed))
    if args.check:
        sys.exit(1)
print("OK" if not failed else "")
