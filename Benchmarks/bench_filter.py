"""FlowVolumes filter benchmark: advection speed against vtkStreamTracer,
tets/s, a 100k-tet flow volume, memory per tet.

    PYTHONPATH=build/lib/python3/dist-packages python3 Benchmarks/bench_filter.py [--quick]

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
    return fv


def tracer_run(field, seeds, steps, step_length, backend):
    vtkSMPTools.SetBackend(backend)
    st = vtkStreamTracer()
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

    t, n = best(go, 2)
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


print("# FlowVolumes filter benchmark")
print("machine: %s, VTK SMP backends Sequential/STDThread" % machine())
start = time.perf_counter()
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
fv.SetIntegrator(0); fv.SetNumberOfSubSteps(1); fv.SetRefinement(0); fv.Update()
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
print("wall time of the benchmark: %.1f s" % (time.perf_counter() - start))
