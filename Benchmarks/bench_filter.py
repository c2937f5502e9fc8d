"""FlowVolumes filter benchmark: advection speed against vtkStreamTracer,
tets/s, a 100k-tet flow volume, memory per tet.

    PYTHONPATH=build/lib/python3/dist-packages python3 Benchmarks/bench_filter.py [--quick]
        [--curvilinear] [--unstructured] [--repeats N] [--data FOLDER]

--curvilinear, --unstructured: only those grids (the unstructured cases run
only then), each case repeated N times in alternation with the tracer
(ratio min / median / max; the tracer on both SMP backends, and for the
unstructured grids both of its cell searches, the ratio against its best),
with a hash of the flow volume's points.

Both tools trace the same seed vertices through the same field with the same
integrator (RK4) and the same number of steps, in this one run. A
"point-step" is one RK4 step of one point. vtkStreamTracer is measured with
VTK's Sequential and STDThread SMP backends and compared against its best.
It integrates in arc length, so its step is set to the mean speed times our
time step, and its steps are counted from its output points.
"""
import argparse
import os
import sys
import time

from vtkmodules.vtkCommonCore import vtkSMPTools, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersFlowPaths import vtkStreamTracer
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter

from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fvbench import best, machine  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--quick", action="store_true", help="small sizes (a smoke run)")
parser.add_argument("--curvilinear", action="store_true",
                    help="only the curvilinear structured grids (combustor, warped grid)")
parser.add_argument("--unstructured", action="store_true",
                    help="only the unstructured grids (tetrahedra, hexahedra, mixed cells)")
parser.add_argument("--repeats", type=int, default=5,
                    help="repeats of each curvilinear and unstructured case (ratio min / median / max)")
parser.add_argument("--data", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                   "..", "..", "shared", "data"),
                    help="folder with the combustor (PLOT3D); its case is skipped without it")
args = parser.parse_args()


def flow_volume(field, sides, steps, substeps=1, refine=False, integrator=0, dt=0.01,
                centre=(0.5, 0, 0), radius=0.3, threads=0):
    fv = vtkFlowVolumeFilter()
    fv.SetInputData(field)
    fv.SetSeedCenter(centre)
    fv.SetSeedRadius(radius)
    fv.SetNumberOfSides(sides)
    fv.SetTimeStep(dt)
    fv.SetNumberOfSteps(steps)
    fv.SetIntegrator(integrator)
    fv.SetNumberOfSubSteps(substeps)
    fv.SetRefinement(refine)
    fv.SetNumberOfThreads(threads)
    fv.SetMaximumNumberOfTets(0)  # no work budget: the 6.3 M-tet runs are past the default
    return fv


def tracer_run(field, seeds, steps, step_length, backend, interpolator="DataSetPointLocator",
               runs=2):
    """vtkStreamTracer (RK4, `steps` steps of arc length `step_length`) from
    `seeds` on the SMP `backend`, locating cells with `interpolator`
    ("DataSetPointLocator", VTK's default: vtkClosestPointStrategy, or
    "CellLocator": vtkCellLocatorStrategy): (the shortest of `runs`
    timings, its points beyond the seeds)."""
    vtkSMPTools.SetBackend(backend)
    st = vtkStreamTracer()
    getattr(st, "SetInterpolatorTypeTo" + interpolator)()
    st.SetInputData(field)
    st.SetSourceData(seeds)
    st.SetIntegratorTypeToRungeKutta4()
    st.SetIntegrationDirectionToForward()
    st.SetIntegrationStepUnit(vtkStreamTracer.LENGTH_UNIT)
    st.SetInitialIntegrationStep(step_length)
    st.SetMaximumNumberOfSteps(steps)
    st.SetMaximumPropagation(1e30)
    st.SetTerminalSpeed(1e-30)
    st.SetComputeVorticity(False)

    def go():
        st.Modified()
        st.Update()
        return st.GetOutput().GetNumberOfPoints() - seeds.GetNumberOfPoints()

    t, n = best(go, runs)
    vtkSMPTools.SetBackend("Sequential")
    return t, n


def compare(label, field, sides, steps, repeat, substeps=1):
    # Our filter, RK4, `substeps` RK4 steps per layer, no refinement: a fixed
    # vertex set.
    fv = flow_volume(field, sides, steps, substeps)
    fv.Update()  # builds the field's sampler once (kept between runs)
    out = fv.GetOutput()
    nverts = int((out.GetPointData().GetArray("StepIndex").GetRange()[1] == steps) and
                 out.GetNumberOfPoints() // (steps + 1))

    def go():
        fv.Modified()
        fv.Update()
        return fv.GetOutput().GetNumberOfCells()

    t, tets = best(go, repeat)
    ours = nverts * steps * substeps / t
    # The same vertices for the tracer.
    s0 = vtkPoints()
    for i in range(nverts):
        s0.InsertNextPoint(out.GetPoint(i))
    seeds = vtkPolyData()
    seeds.SetPoints(s0)
    speed = sum((p[0] ** 2 + p[1] ** 2) ** 0.5 for p in (out.GetPoint(i) for i in range(nverts))) / nverts
    rows = []
    for backend in ("Sequential", "STDThread"):
        tt, npts = tracer_run(field, seeds, steps * substeps, speed * 0.01 / substeps, backend)
        rows.append((backend, tt, npts, npts / tt))
    bestpeer = max(r[3] for r in rows)
    print("\n## %s: %d seed vertices x %d RK4 steps (%d per layer, %d layers)" % (
        label, nverts, steps * substeps, substeps, steps))
    print("| tool | time (s) | point-steps | point-steps/s | ratio |")
    print("|---|---|---|---|---|")
    print("| vtkFlowVolumeFilter (STDThread, 2 threads) | %.4f | %d | %.3g | %.1fx |" % (
        t, nverts * steps * substeps, ours, ours / bestpeer))
    for backend, tt, npts, rate in rows:
        print("| vtkStreamTracer (%s) | %.4f | %d | %.3g | 1/%.1f |" % (
            backend, tt, npts, rate, ours / rate))
    print("\nflow volume: %d tets in %.4f s = %.3g tets/s" % (tets, t, tets / t))
    return ours / bestpeer


def warped_grid(n, amplitude=0.06):
    """An n^3 vtkStructuredGrid of [-1, 1]^3, every interior node moved by a
    smooth warp (the boundary planes kept), with the solid-body rotation
    (-y, x, 0) sampled exactly at its nodes: the analytic field on a
    curvilinear grid."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkCommonDataModel import vtkStructuredGrid
    import math
    sg = vtkStructuredGrid()
    sg.SetDimensions(n, n, n)
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    vel = vtkDoubleArray()
    vel.SetName("Velocity")
    vel.SetNumberOfComponents(3)
    pi = math.pi
    for k in range(n):
        for j in range(n):
            for i in range(n):
                u, v, w = (-1 + 2.0 * i / (n - 1), -1 + 2.0 * j / (n - 1), -1 + 2.0 * k / (n - 1))
                x = u + amplitude * math.sin(pi * u) * math.sin(pi * v)
                y = v + amplitude * math.sin(pi * v) * math.sin(pi * w)
                z = w + amplitude * math.sin(pi * w) * math.sin(pi * u)
                pts.InsertNextPoint(x, y, z)
                vel.InsertNextTuple3(-y, x, 0.0)
    sg.SetPoints(pts)
    sg.GetPointData().SetVectors(vel)
    return sg


def curvilinear(label, field, centre, radius, dt, sides, steps, repeats, substeps=1,
                kind="curvilinear", interpolators=("DataSetPointLocator",)):
    """The flow volume (RK4, `substeps` per layer, refinement off) against
    vtkStreamTracer from its seed vertices on its best SMP backend (and
    best of `interpolators`), timed in alternation `repeats` times: the
    ratio of point-steps/s per repeat (min / median / max), and a hash of
    the flow volume's points."""
    import hashlib
    import statistics
    fv = flow_volume(field, sides, steps, substeps, dt=dt, centre=centre, radius=radius)
    first = time.perf_counter()
    fv.Update()  # builds the field's sampler (kept between runs)
    first = time.perf_counter() - first
    out = fv.GetOutput()
    nverts = out.GetNumberOfPoints() // (steps + 1)
    if out.GetPointData().GetArray("StepIndex").GetRange()[1] != steps:
        nverts = 0
    s0 = vtkPoints()
    disp = 0.0
    for i in range(nverts):
        p, q = out.GetPoint(i), out.GetPoint(nverts + i)
        s0.InsertNextPoint(p)
        disp += sum((a - b) ** 2 for a, b in zip(p, q)) ** 0.5
    seeds = vtkPolyData()
    seeds.SetPoints(s0)
    length = disp / max(nverts, 1) / substeps  # the mean length of one RK4 step
    digest = hashlib.sha256(b"".join(
        b"%.17g %.17g %.17g;" % out.GetPoint(i) for i in range(out.GetNumberOfPoints()))).hexdigest()

    def ours():
        fv.Modified()
        fv.Update()
        return fv.GetOutput().GetNumberOfCells()

    work = nverts * steps * substeps
    configs = [(b, i) for i in interpolators for b in ("Sequential", "STDThread")]
    mine, peers, ratios = [], {c: [] for c in configs}, []
    for _ in range(repeats):
        t, _ = best(ours, 1)
        mine.append(t)
        rates = []
        for backend, interp in configs:
            tt, npts = tracer_run(field, seeds, steps * substeps, length, backend, interp,
                                  1 if len(configs) > 2 else 2)
            peers[(backend, interp)].append((tt, npts))
            rates.append(npts / tt)
        ratios.append((work / t) / max(rates))
    med = statistics.median
    print("\n## %s: %s: %d seed vertices x %d RK4 steps (%d per layer, %d layers)" % (
        kind, label, nverts, steps * substeps, substeps, steps))
    print("| tool | time (s) | point-steps | point-steps/s |")
    print("|---|---|---|---|")
    print("| vtkFlowVolumeFilter (STDThread, 2 threads) | %.4f | %d | %.3g |" % (
        med(mine), work, work / med(mine)))
    for (backend, interp), runs in peers.items():
        tt, npts = med([r[0] for r in runs]), runs[0][1]
        name = backend if len(interpolators) == 1 else "%s, %s" % (backend, interp)
        print("| vtkStreamTracer (%s) | %.4f | %d | %.3g |" % (name, tt, npts, npts / tt))
    print("first update (the field's sampler built, then one run): %.3f s" % first)
    print("ratio point-steps/s, flow volume / tracer's best backend, over %d repeats: "
          "min %.2f / median %.2f / max %.2f" % (repeats, min(ratios), med(ratios), max(ratios)))
    print("flow volume points sha256 %s (%d points, %d tets)" % (
        digest[:16], out.GetNumberOfPoints(), out.GetNumberOfCells()))
    return med(ratios)


def curvilinear_cases():
    """The combustor (PLOT3D, when the data folder has it) and the rotation
    on a warped 48^3 (quick: 24^3) curvilinear grid, 1 and 10 RK4 steps per
    layer."""
    from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader
    results = {}
    xyz = os.path.join(args.data, "combustor", "combxyz.bin")
    if os.path.isfile(xyz):
        r = vtkMultiBlockPLOT3DReader()
        r.SetXYZFileName(xyz)
        r.SetQFileName(os.path.join(args.data, "combustor", "combq.bin"))
        r.SetScalarFunctionNumber(100)
        r.SetVectorFunctionNumber(200)
        r.Update()
        comb = r.GetOutput()
        steps = 10 if args.quick else 40
        for sub in (1, 10):
            results["combustor x%d" % sub] = curvilinear(
                "combustor (PLOT3D)", comb, (3.0, 0.0, 28.0), 0.6, 0.0005, 64, steps // (sub // 5 + 1),
                args.repeats, sub)
    else:
        print("\ncombustor: no data in %s, skipped" % args.data)
    sg = warped_grid(24 if args.quick else 48)
    steps = 20 if args.quick else 100
    for sub in (1, 10):
        results["warped x%d" % sub] = curvilinear(
            "rotation on a warped %d^3 curvilinear grid" % sg.GetDimensions()[0], sg, (0.5, 0, 0), 0.3,
            0.01, 128, steps // (sub // 5 + 1), args.repeats, sub)
    print("\nsummary (curvilinear, median ratio): " + ", ".join(
        "%s %.2fx" % kv for kv in results.items()))
    return results


def lattice(n, fill, amplitude=0.06):
    """An n^3 lattice of [-1, 1]^3 as a vtkUnstructuredGrid, its interior
    nodes moved by warped_grid's warp, with the solid-body rotation at its
    nodes; fill: "hex" (hexahedra), or "mixed": hexahedra below z = 0,
    above it wedges (2 per lattice cell) for x < 0 and tetrahedra (6 per
    lattice cell, round the main diagonal, matching the wedges' faces) for
    x >= 0."""
    import numpy as np
    from vtkmodules.util import numpy_support as ns
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkUnstructuredGrid
    sg = warped_grid(n, amplitude)
    m = n - 1
    k, j, i = np.meshgrid(np.arange(m), np.arange(m), np.arange(m), indexing="ij")
    b = (i + n * (j + n * k)).ravel()
    c = np.stack([b, b + 1, b + 1 + n, b + n, b + n * n, b + 1 + n * n, b + 1 + n + n * n,
                  b + n + n * n], axis=1)
    i, k = i.ravel(), k.ravel()
    if fill == "hex":
        groups = [(12, c)]
    else:
        lower, wedge, tet = k < m // 2, (k >= m // 2) & (i < m // 2), (k >= m // 2) & (i >= m // 2)
        w = c[wedge]
        t = c[tet]
        paths = [(1, 2), (1, 5), (3, 2), (3, 7), (4, 5), (4, 7)]
        groups = [(12, c[lower]),
                  (13, np.concatenate([w[:, [0, 3, 7, 1, 2, 6]], w[:, [0, 7, 4, 1, 6, 5]]])),
                  (10, np.concatenate([t[:, [0, p, q, 6]] for p, q in paths]))]
    conn = np.concatenate([g.ravel() for _, g in groups]).astype(np.int64)
    sizes = np.concatenate([np.full(len(g), g.shape[1]) for _, g in groups])
    types = np.concatenate([np.full(len(g), ty) for ty, g in groups]).astype(np.uint8)
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    cells = vtkCellArray()
    cells.SetData(ns.numpy_to_vtk(offsets, deep=1), ns.numpy_to_vtk(conn, deep=1))
    ug = vtkUnstructuredGrid()
    ug.SetPoints(sg.GetPoints())
    ug.SetCells(ns.numpy_to_vtk(types, deep=1, array_type=3), cells)
    ug.GetPointData().SetVectors(sg.GetPointData().GetVectors())
    return ug


def unstructured_cases():
    """Tetrahedra (the 64^3 rotation image triangulated, as in the tables
    above; quick: 24^3), hexahedra and mixed cells (a warped 64^3 lattice;
    quick: 24^3), 1 and 10 RK4 steps per layer; the tracer on the best of
    both SMP backends and both of its cell searches."""
    results = {}
    n = 24 if args.quick else 64
    rot = vtkAnalyticFlowSource()
    rot.SetFlowTypeToRotation()
    rot.SetModelBounds(-1, 1, -1, 1, -1, 1)
    rot.SetDimensions(n, n, n)
    rot.Update()
    tri = vtkDataSetTriangleFilter()
    tri.SetInputData(rot.GetOutput())
    tri.Update()
    grids = [("tetrahedra", "the %d^3 rotation image triangulated (%d tetrahedra)" % (
        n, tri.GetOutput().GetNumberOfCells()), tri.GetOutput())]
    for fill, name in (("hex", "hexahedra"), ("mixed", "mixed cells")):
        ug = lattice(n, fill)
        grids.append((name, "rotation on a warped %d^3 lattice of %s (%d cells)" % (
            n, name, ug.GetNumberOfCells()), ug))
    steps = 20 if args.quick else 100
    for key, label, ug in grids:
        for sub in (1, 10):
            results["%s x%d" % (key, sub)] = curvilinear(
                label, ug, (0.5, 0.0, 0.0), 0.3, 0.01, 128, steps // (sub // 5 + 1), args.repeats,
                sub, kind="unstructured", interpolators=("DataSetPointLocator", "CellLocator"))
    print("\nsummary (unstructured, median ratio): " + ", ".join(
        "%s %.2fx" % kv for kv in results.items()))
    return results


print("# FlowVolumes filter benchmark")
print("machine: %s, VTK SMP backends Sequential/STDThread, load %.2f %.2f %.2f" % (
    (machine(),) + os.getloadavg()))
start = time.perf_counter()
if args.curvilinear or args.unstructured:
    if args.curvilinear:
        curvilinear_cases()
    if args.unstructured:
        unstructured_cases()
    print("load after: %.2f %.2f %.2f; wall time %.1f s" % (
        os.getloadavg() + (time.perf_counter() - start,)))
    sys.exit(0)
n = 32 if args.quick else 64
rot = vtkAnalyticFlowSource()
rot.SetFlowTypeToRotation()
rot.SetModelBounds(-1, 1, -1, 1, -1, 1)
rot.SetDimensions(n, n, n)
rot.Update()
image = rot.GetOutput()
sides = 64 if args.quick else 256
steps = 20 if args.quick else 200
r_img = compare("solid-body rotation, %d^3 image data" % n, image, sides, steps, 3)
r_img10 = compare("solid-body rotation, %d^3 image data" % n, image, sides, steps // 10, 3, 10)
r_img50 = compare("solid-body rotation, %d^3 image data" % n, image, sides, max(1, steps // 50), 3,
                  50 if not args.quick else 20)

tri = vtkDataSetTriangleFilter()
tri.SetInputData(image)
tri.Update()
ug = tri.GetOutput()
label = "the same field on an unstructured grid (%d tetrahedra)" % ug.GetNumberOfCells()
r_ug = compare(label, ug, sides // 2, steps // 2, 2)
r_ug10 = compare(label, ug, sides // 2, steps // 20, 2, 10)

# A 100k-tet flow volume of the tornado with the defaults (DOPRI5, refinement).
tor = vtkAnalyticFlowSource()
tor.SetDimensions(64, 64, 64)
tor.Update()
fv = vtkFlowVolumeFilter()
fv.SetInputData(tor.GetOutput())
fv.SetSeedCenter(0.4, 0.6, 0.05)
fv.SetSeedRadius(0.04)
fv.SetTimeStep(0.06)
def go():
    fv.Modified()
    fv.Update()
    return fv.GetOutput().GetNumberOfCells()


# The first step count that gives at least 100k tets (3 in the quick run).
for nsteps in ([3] if args.quick else [25, 40, 55, 70, 85, 100]):
    fv.SetNumberOfSteps(nsteps)
    fv.Update()
    if fv.GetOutput().GetNumberOfCells() >= 100000:
        break
t, tets = best(go, 3)
o = fv.GetOutput()
mem = o.GetActualMemorySize() * 1024.0
print("\n## tornado, defaults (DOPRI5 1e-6, refinement on), %d steps" % fv.GetNumberOfSteps())
print("%d tets, %d points in %.4f s (%.3g tets/s); output %.1f bytes/tet; %d splits, "
      "%d velocity evaluations" % (tets, o.GetNumberOfPoints(), t, tets / t, mem / tets,
                                   o.GetFieldData().GetArray("Splits").GetValue(0),
                                   o.GetFieldData().GetArray("VelocityEvaluations").GetValue(0)))


def peak_bytes_per_tet():
    # In a fresh process: the peak resident memory the 6.3M-tet rotation run
    # adds (scratch included), per output tet.
    import subprocess
    code = r'''
import sys
from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter
rot = vtkAnalyticFlowSource(); rot.SetFlowTypeToRotation(); rot.SetModelBounds(-1, 1, -1, 1, -1, 1)
rot.SetDimensions(%d, %d, %d); rot.Update()
fv = vtkFlowVolumeFilter(); fv.SetInputData(rot.GetOutput()); fv.SetSeedCenter(0.5, 0, 0)
fv.SetSeedRadius(0.3); fv.SetNumberOfSides(%d); fv.SetTimeStep(0.01); fv.SetNumberOfSteps(1)
fv.SetIntegrator(0); fv.SetNumberOfSubSteps(1); fv.SetRefinement(0); fv.SetMaximumNumberOfTets(0); fv.Update()
def hwm():
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1])
base = hwm()
fv.SetNumberOfSteps(%d); fv.Update()
peak = hwm()
print((peak - base) * 1024.0 / fv.GetOutput().GetNumberOfCells(), fv.GetOutput().GetNumberOfCells())
''' % (n, n, n, sides, steps)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    b, t = out.stdout.split()
    return float(b), int(t)


peak, ptets = peak_bytes_per_tet()
print("peak memory of a %d-tet run: %.1f bytes/tet (output and scratch)" % (ptets, peak))
print("\nsummary: point-steps/s against vtkStreamTracer's best: image data %.1fx (1 RK4 step "
      "per layer: mesh-bound), %.1fx (10 per layer), %.1fx (50 per layer); unstructured %.1fx, "
      "%.1fx; %d-tet flow volume in %.3f s; output %.0f bytes/tet, peak %.0f bytes/tet" % (
          r_img, r_img10, r_img50, r_ug, r_ug10, tets, t, mem / tets, peak))
curvilinear_cases()
print("wall time of the benchmark: %.1f s" % (time.perf_counter() - start))
