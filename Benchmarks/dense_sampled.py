"""DOPRI5 on a sampled field: landing on every layer (Maximum Step Size 0,
the default on sampled data) against stepping across layers with dense
output under a step cap (Maximum Step Size > 0), on the 64^3 sampled tornado.

For each layer time step dt and cap: the largest vertex error against RK4
with 256 sub-steps per layer on the same sampled field (refinement off, so
the vertices correspond), the velocity evaluations, and with refinement on
(the defaults) the tets and folded prisms.

    PYTHONPATH=build/lib/python3/dist-packages python3 Benchmarks/dense_sampled.py [--n 64] [--dt 0.06 0.01]
"""
import argparse
import os
import platform
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import flowvolumes  # noqa: F401
from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter

parser = argparse.ArgumentParser()
parser.add_argument("--n", type=int, default=64, help="points per axis of the sampled tornado")
parser.add_argument("--dt", type=float, nargs="+", default=[0.06, 0.01], help="layer time steps")
parser.add_argument("--caps", type=float, nargs="+", default=[0, 0.005, 0.01, 0.02, 0.05, 1.0],
                    help="Maximum Step Size values (0: landing on every layer)")
args = parser.parse_args()

src = vtkAnalyticFlowSource()
src.SetFlowTypeToTornado()
src.SetDimensions(args.n, args.n, args.n)
src.Update()
DURATION = 1.2


def run(dt, cap, refine, integrator=1, substeps=4):
    fv = vtkFlowVolumeFilter()
    fv.SetInputConnection(src.GetOutputPort())
    fv.SetSeedCenter(0.4, 0.6, 0.45)
    fv.SetSeedRadius(0.04)
    fv.SetTimeStep(dt)
    fv.SetNumberOfSteps(int(round(DURATION / dt)))
    fv.SetRefinement(refine)
    fv.SetIntegrator(integrator)
    fv.SetNumberOfSubSteps(substeps)
    fv.SetMaximumStepSize(cap)
    t = time.perf_counter()
    fv.Update()
    t = time.perf_counter() - t
    out = fv.GetOutput()
    fd = out.GetFieldData()

    def count(name):
        a = fd.GetArray(name)
        return int(a.GetTuple1(0)) if a is not None else 0

    return out, t, count("VelocityEvaluations"), count("FoldedPrisms")


print("machine: %s, %d cores, Python %s; load average %s" % (
    platform.processor() or platform.machine(), os.cpu_count(), platform.python_version(),
    " ".join("%.2f" % x for x in os.getloadavg())))
print("%d^3 sampled tornado, seed (0.4, 0.6, 0.45) r 0.04, %g time units, DOPRI5 tolerance 1e-6" % (
    args.n, DURATION))
print("| dt | Maximum Step Size | max vertex error | evaluations | time (s) | tets (refined) | folded prisms |")
print("|---|---|---|---|---|---|---|")
for dt in args.dt:
    ref = vtk_to_numpy(run(dt, 0, False, integrator=0, substeps=256)[0].GetPoints().GetData())
    for cap in args.caps:
        out, t, evals, _ = run(dt, cap, False)
        pts = vtk_to_numpy(out.GetPoints().GetData())
        err = np.abs(pts - ref).max() if pts.shape == ref.shape else float("nan")
        refined, _, _, folds = run(dt, cap, True)
        print("| %g | %s | %.2e | %d | %.3f | %d | %d |" % (
            dt, "0 (landing)" if cap == 0 else "%g" % cap, err, evals, t,
            refined.GetNumberOfCells(), folds), flush=True)
