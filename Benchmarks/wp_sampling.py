"""Section 3 of the work-precision report: field sampling. Hill's vortex
sampled at n^3 points as image data, as an unstructured grid of tets and as
cell vectors: the interpolation's error and its order in n."""
import matplotlib.pyplot as plt
import numpy as np

from vtkmodules.vtkFiltersCore import vtkPointDataToCellData
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter

import fvbench
import fvexact


def run(report, smoke, reference):
    """Section 3: the sampled fields' error against n."""
    report.say("## 3. Field sampling: image data, unstructured grid, point and cell vectors")
    report.say()
    report.say("Hill's vortex on [-1.5, 1.5]^3 sampled at n^3 points; DOPRI5 tol 1e-10, so the "
               "error is the interpolation's. The unstructured grid is the image split into "
               "tetrahedra (vtkDataSetTriangleFilter, linear interpolation in each); cell vectors "
               "are the image's point vectors averaged to its cells (vtkPointDataToCellData; the "
               "filter takes cell vectors as constant per cell). Error against the closed form. "
               "(ABC is no test of this: each of its components is a sum of functions of one "
               "coordinate, which trilinear and tetrahedral interpolation reproduce identically.) "
               "Cell vectors make the field jump at every cell face: a tight DOPRI5 tolerance then "
               "rejects sub-steps at each crossing, which the evaluations show.")
    report.say()
    sizes = [8, 16] if smoke else [16, 32, 64, 128]
    rows, curves = [], {}
    for n in sizes:
        img = fvbench.analytic("Hill", (-1.5, 1.5) * 3, dims=n)
        variants = [("image, point vectors", img)]
        if n <= 64:
            tri = vtkDataSetTriangleFilter()
            tri.SetInputData(img)
            tri.Update()
            variants.append(("unstructured tets, point vectors", tri.GetOutput()))
            p2c = vtkPointDataToCellData()
            p2c.SetInputData(img)
            p2c.Update()
            cimg = p2c.GetOutput()
            cimg.GetPointData().Initialize()
            variants.append(("image, cell vectors", cimg))
        for vname, ds in variants:
            fv = fvbench.make_filter(ds, (0.4, 0.1, 0.0), 0.15, 0.1, 4 if smoke else 20, 16,
                                     Integrator=1, AbsoluteTolerance=1e-10, RelativeTolerance=1e-10)
            fv.Update()  # the sampler is built once per dataset, then reused
            res = fvbench.run_filter(fv, 2)
            ex = reference(fvexact.hill, res["seed"], res["t"])
            d = np.linalg.norm(res["points"] - ex, axis=1)
            rows.append((vname, n, "%.4f" % res["time"], res["evals"], "%.2e" % d.max()))
            curves.setdefault(vname, []).append((n, d.max(), res["time"]))
    report.table(("field", "n", "time (s)", "evaluations", "max error"), rows)
    for vname, pts in curves.items():
        if len(pts) >= 2:
            p = np.polyfit(np.log([q[0] for q in pts]), np.log([q[1] for q in pts]), 1)
            report.say("- %s: error ~ n^-%.2f" % (vname, -p[0]))
            report.note("- field sampling (Hill's vortex), %s: error ~ n^-%.2f, %.4f s at n = %d" % (
                vname, -p[0], pts[-1][2], pts[-1][0]))
    report.say()
    pv = curves.get("image, point vectors", [])
    if len(pv) >= 3:
        ratio = pv[-1][1] / pv[0][1]
        report.check("trilinear sampling converges faster than first order (error x %.1e for n x %d)" % (
            ratio, pv[-1][0] // pv[0][0]), ratio < (pv[0][0] / pv[-1][0]) ** 1.5)
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for vname, pts in curves.items():
        ax.loglog([q[0] for q in pts], [q[1] for q in pts], "o-", label=vname)
    ax.set_xlabel("samples per axis n", fontsize=8)
    ax.set_ylabel("max vertex error", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    report.figure(fig, "wp-sampling.png")

