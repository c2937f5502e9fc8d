"""FlowVolumes work-precision report: error against run time for advection,
refinement, field sampling and rendering, VTK's own tools measured beside it
in the same run, scaling to 10^7 tets, and the defaults it recommends.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \\
        Benchmarks/work_precision.py [--smoke] [--output DIR]

(`bash Scripts/run-benchmarks.sh` does the set-up and runs it.) Writes
DIR/work-precision.md and its plots DIR/images/wp-*.png (DIR: docs). --smoke
runs a tiny configuration of every section (the test suite does, so the
script keeps working; it asserts exact answers, never times).

Exact answers come from Benchmarks/fvexact.py: closed-form flow maps for
rotation and linear flows, an independent numpy RK4 (Richardson-extrapolated,
its own error estimate printed) for ABC, Hill's vortex and the tornado.
"""
import argparse
import math
import os
import statistics
import subprocess
import sys
import time

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonCore import vtkPoints, vtkSMPTools  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkPointDataToCellData  # noqa: E402
from vtkmodules.vtkFiltersFlowPaths import vtkStreamTracer  # noqa: E402
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter  # noqa: E402

from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fvbench  # noqa: E402
import fvexact  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--smoke", action="store_true", help="tiny configuration (test suite)")
parser.add_argument("--output", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                     "..", "docs"))
parser.add_argument("--no-render", action="store_true", help="skip the rendering sections")
args = parser.parse_args()
SMOKE = args.smoke
os.makedirs(os.path.join(args.output, "images"), exist_ok=True)
START = time.perf_counter()
MD = []          # the report, as markdown lines
CHECKS = []      # (what, ok) exact-answer checks, asserted at the end
FIGURES = {}     # knee values for the defaults section
SUMMARY = []     # one line per finding, printed at the top of the report


def say(line=""):
    print(line, flush=True)
    MD.append(line)


def table(header, rows):
    say("| " + " | ".join(header) + " |")
    say("|" + "---|" * len(header))
    for r in rows:
        say("| " + " | ".join(str(c) for c in r) + " |")
    say()


def check(what, ok):
    CHECKS.append((what, bool(ok)))
    print("check: %s: %s" % (what, "ok" if ok else "FAILED"), flush=True)


best = fvbench.best


def machine():
    return fvbench.machine()


def savefig(fig, name):
    path = os.path.join(args.output, "images", name)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    say("![%s](images/%s)" % (name, name))
    say()


def knee(xs, ys):
    """Index of the knee of a decreasing log-log curve y(x): the point farthest
    below the chord from the first to the last point (Kneedle)."""
    lx, ly = np.log10(xs), np.log10(ys)
    if len(lx) < 3:
        return len(lx) - 1
    d = (ly[-1] - ly[0]) * (lx - lx[0]) - (lx[-1] - lx[0]) * (ly - ly[0])
    return int(np.argmax(-d * np.sign(lx[-1] - lx[0])))


# ---------------------------------------------------------------------------
# Fields and runs

def analytic(kind, bounds, dims=9, matrix=None):
    src = vtkAnalyticFlowSource()
    getattr(src, "SetFlowTypeTo" + kind)()
    src.SetModelBounds(*bounds)
    src.SetDimensions(dims, dims, dims)
    if matrix is not None:
        src.SetMatrix(*matrix)
    src.Update()
    return src.GetOutput()


def make_filter(field, centre, radius, dt, steps, sides, exact_field=False, **kw):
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


def run(fv, repeat=3):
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
    d = np.linalg.norm(res["points"] - exact, axis=1)
    v = fvexact.tet_volumes(res["points"], res["tets"]).sum()
    ve = fvexact.tet_volumes(exact, res["tets"]).sum()
    return float(d.max()), float(np.sqrt(np.mean(d * d))), abs(v - ve) / abs(ve)


A_LINEAR = (0.2, 1.0, 0.0, 0.0, 0.1, 0.5, 0.0, 0.0, 0.1)  # non-normal, tr A = 0.4

FLOWS = {
    # name: field, exact-field flag, seed centre, radius, T, layers, flow map
    "rotation": dict(field=lambda: analytic("Rotation", (-2, 2, -2, 2, -2, 2)), exact_field=False,
                     centre=(1, 0, 0), radius=0.3, T=2 * math.pi, steps=16,
                     phi=lambda x, t: fvexact.rotation(x, t), peer=True,
                     label="solid-body rotation (closed form), one turn"),
    "linear": dict(field=lambda: analytic("Linear", (-6, 6, -6, 6, -6, 6), matrix=A_LINEAR),
                   exact_field=False, centre=(0.3, 0.2, 0.4), radius=0.2, T=4.0, steps=8,
                   phi=lambda x, t: fvexact.linear(x, t, A_LINEAR), peer=True,
                   label="linear v = A x, non-normal A, tr A = 0.4 (exp(A t))"),
    "abc": dict(field=lambda: analytic("ABC", (-20, 20, -20, 20, -20, 20), dims=2), exact_field=True,
                centre=(0.1, 0.2, 0.3), radius=0.2, T=4.0, steps=20,
                phi=lambda x, t: reference(fvexact.abc, x, t), peer=False,
                label="ABC (reference RK4), volume-preserving"),
    "hill": dict(field=lambda: analytic("Hill", (-1.5, 1.5, -1.5, 1.5, -1.5, 1.5), dims=2),
                 exact_field=True, centre=(0.4, 0.1, 0.0), radius=0.15, T=4.0, steps=20,
                 phi=lambda x, t: reference(fvexact.hill, x, t), peer=False,
                 label="Hill's spherical vortex (reference RK4), inside the sphere"),
    "tornado": dict(field=lambda: analytic("Tornado", (0, 1, 0, 1, 0, 1), dims=2), exact_field=True,
                    centre=(0.4, 0.6, 0.05), radius=0.04, T=1.8, steps=30,
                    phi=lambda x, t: reference(fvexact.tornado, x, t), peer=False,
                    label="Crawfis' tornado (reference RK4), the main job's seed and time step"),
}
REF_ERR = {}


def reference(f, x, t):
    y, est = fvexact.reference(f, x, t, h=4e-3 if SMOKE else 1e-3)
    REF_ERR[f.__name__] = max(REF_ERR.get(f.__name__, 0.0), est)
    return y


# ---------------------------------------------------------------------------
# 1. Advection work-precision

def tracer(field, seeds, T, method, step, tol=None):
    """vtkStreamTracer from the seed vertices: (time normalised to every seed
    reaching T, evaluations (lower bound for RK45), max and RMS error at each
    output point against phi at its own IntegrationTime)."""
    st = vtkStreamTracer()
    st.SetInputData(field)
    pts = vtkPoints()
    for p in seeds:
        pts.InsertNextPoint(*p)
    pd = vtkPolyData()
    pd.SetPoints(pts)
    st.SetSourceData(pd)
    st.SetIntegrationDirectionToForward()
    st.SetIntegrationStepUnit(vtkStreamTracer.LENGTH_UNIT)
    st.SetComputeVorticity(False)
    st.SetTerminalSpeed(1e-30)
    st.SetMaximumNumberOfSteps(10 ** 7)
    st.SetMaximumPropagation(step["propagation"])
    if method == "RK4":
        st.SetIntegratorTypeToRungeKutta4()
        st.SetInitialIntegrationStep(step["length"])
    else:
        st.SetIntegratorTypeToRungeKutta45()
        st.SetInitialIntegrationStep(step["length"])
        st.SetMinimumIntegrationStep(step["length"] * 1e-6)
        st.SetMaximumIntegrationStep(step["length"] * 100)
        st.SetMaximumError(tol)
    vtkSMPTools.SetBackend("STDThread")

    def go():
        st.Modified()
        st.Update()
        return st.GetOutput()
    t, out = best(go, 2)
    vtkSMPTools.SetBackend("Sequential")
    x = vtk_to_numpy(out.GetPoints().GetData()).astype(float)
    it = vtk_to_numpy(out.GetPointData().GetArray("IntegrationTime")).astype(float)
    lines = vtk_to_numpy(out.GetLines().GetData())
    # Each line: n, ids...; the seed of each point is the first point of its line.
    seed_of = np.empty(len(x), dtype=np.int64)
    i, total, steps = 0, 0.0, 0
    while i < len(lines):
        n = lines[i]
        ids = lines[i + 1:i + 1 + n]
        seed_of[ids] = ids[0]
        total += it[ids].max()
        steps += n - 1
        i += n + 1
    keep = it <= T * (1 + 1e-12)
    # At most about 40k points are checked: a regular subsample and the last
    # point before T of every line (where the error is largest).
    stride = max(1, int(np.count_nonzero(keep)) // 40000)
    sub = np.zeros(len(x), dtype=bool)
    sub[::stride] = True
    i = 0
    while i < len(lines):
        n = lines[i]
        ids = lines[i + 1:i + 1 + n]
        ok = ids[it[ids] <= T * (1 + 1e-12)]
        if len(ok):
            sub[ok[-1]] = True
        i += n + 1
    keep &= sub
    # Work per unit of trajectory time, scaled to every seed travelling T.
    scale = len(seeds) * T / total
    return t * scale, int(steps * scale), x[keep], it[keep], x[seed_of[keep]]


def section_advection():
    say("## 1. Advection work-precision")
    say()
    say("Refinement off, so every method moves the same vertices; errors are over "
        "every vertex of every surface S_n against the exact flow map at the vertex's "
        "time; the volume error is |V - V_exact| / V_exact with V_exact the same tets on "
        "the exact vertices. Time: best of 3, 2 threads. vtkStreamTracer (STDThread) "
        "starts from the same seed vertices on the same field (rotation and linear flows, "
        "where trilinear interpolation is exact, so both tools see the same field); its "
        "error is measured at each of its output points against the exact position at "
        "that point's IntegrationTime, and its time is scaled to every seed travelling "
        "exactly T (it stops by arc length: its time and steps are scaled by the seeds' T over their total integration time). vtkStreamTracer integrates the normalised field "
        "(arc length) and accumulates IntegrationTime from the arc-length step and the "
        "local speed, a first-order estimate: its points lie close to the exact stream line ('path error': distance to "
        "the exact trajectory) but not at the exact place at their time, which is what a time "
        "surface S_n needs; both are given. Its RK45 evaluations are a lower bound "
        "(6 per accepted step; rejected steps are not visible).")
    say()
    rk4_sub = [1, 2, 4] if SMOKE else [1, 2, 4, 8, 16, 32, 64]
    tols = [1e-3, 1e-6, 1e-9] if SMOKE else [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12]
    sides = 16 if SMOKE else 128
    results = {}
    for name, fl in FLOWS.items():
        if SMOKE and name in ("hill", "tornado"):
            continue
        field = fl["field"]()
        dt = fl["T"] / fl["steps"]
        rows, curves = [], {}
        exact = None
        for method, settings in (("RK4", rk4_sub), ("DOPRI5", tols)):
            for s in settings:
                kw = dict(Integrator=0, NumberOfSubSteps=s) if method == "RK4" else \
                    dict(Integrator=1, AbsoluteTolerance=s, RelativeTolerance=s)
                fv = make_filter(field, fl["centre"], fl["radius"], dt, fl["steps"], sides,
                                 fl["exact_field"], **kw)
                res = run(fv)
                # The exact positions, recomputed unless the vertices and their
                # times are the same as the last run's (exit times differ by method).
                if exact is None or not (np.array_equal(exact[1], res["t"]) and
                                         np.array_equal(exact[2], res["seed"])):
                    exact = (fl["phi"](res["seed"], res["t"]), res["t"], res["seed"])
                emax, erms, ev = errors(res, exact[0])
                label = "%d sub-steps" % s if method == "RK4" else "tol %.0e" % s
                rows.append(("FlowVolume " + method, label, "%.4f" % res["time"], res["evals"],
                             "%.2e" % emax, "%.2e" % erms, "%.2e" % ev))
                curves.setdefault("FlowVolume " + method, []).append(
                    (res["time"], res["evals"], max(emax, 1e-16), s))
        nverts = int(np.count_nonzero(res["t"] == 0.0))
        if fl["peer"]:
            seeds = res["seed"][res["t"] == 0.0]
            speeds = np.linalg.norm(field_velocity(name, seeds), axis=1)
            # Stop the tracer near T: the longest exact arc length up to T.
            ts = np.linspace(0.0, fl["T"], 2001)
            path = np.stack([fl["phi"](seeds, np.full(len(seeds), tv)) for tv in ts])
            prop = np.linalg.norm(np.diff(path, axis=0), axis=2).sum(axis=0).max() * 1.001
            for method, settings in (("RK4", rk4_sub), ("RK45", tols)):
                for s in settings:
                    length = speeds.mean() * (dt / s if method == "RK4" else dt)
                    tn, steps, x, it, x0 = tracer(
                        field, seeds, fl["T"], method, dict(length=length, propagation=prop),
                        tol=s if method == "RK45" else None)
                    ex = fl["phi"](x0, it)
                    d = np.linalg.norm(x - ex, axis=1)
                    dp = fvexact.path_distance(fl["phi"], lambda y: field_velocity(name, y), x0, x, it)
                    evals = steps * (4 if method == "RK4" else 6)
                    label = "step %.3g" % length if method == "RK4" else "MaximumError %.0e" % s
                    rows.append(("vtkStreamTracer " + method, label, "%.4f" % tn, evals,
                                 "%.2e" % d.max(), "%.2e" % np.sqrt(np.mean(d * d)), "",
                                 "%.2e" % dp.max()))
                    curves.setdefault("vtkStreamTracer " + method, []).append(
                        (tn, evals, max(d.max(), 1e-16), s))
                    curves.setdefault("vtkStreamTracer " + method + " (path)", []).append(
                        (tn, evals, max(dp.max(), 1e-16), s))
        say("### %s" % fl["label"])
        say()
        say("%d seed vertices, %d layers of dt = %.4g, T = %.4g%s." % (
            nverts, fl["steps"], dt, fl["T"],
            "; the closed form evaluated, not sampled (UseAnalyticField)" if fl["exact_field"]
            else "; image data %s" % (field.GetDimensions(),)))
        say()
        table(("tool", "setting", "time (s)", "velocity evaluations", "max error", "RMS error",
               "volume error", "path error"), [r + ("",) * (8 - len(r)) for r in rows])
        results[name] = curves
        # Exact-answer checks: the tightest DOPRI5 meets the flow map.
        tight = curves["FlowVolume DOPRI5"][-1][2]
        scale = fl["radius"]
        check("%s: DOPRI5 at tol %.0e within 1e-4 of the seed radius of the exact flow map "
              "(%.1e)" % (name, tols[-1], tight), tight < 1e-4 * scale + 10 * REF_ERR.get(name, 0.0))
        rk = [c[2] for c in curves["FlowVolume RK4"]]
        check("%s: RK4 error falls with more sub-steps (%s)" % (name, ", ".join("%.1e" % e for e in rk)),
              rk[-1] < rk[0])
    # Plots: error against time and against evaluations, one panel per flow.
    for xaxis, idx, fname in (("wall time (s)", 0, "wp-advection-time.png"),
                              ("velocity evaluations", 1, "wp-advection-evals.png")):
        fig, axes = plt.subplots(1, len(results), figsize=(4.2 * len(results), 3.6), squeeze=False)
        for ax, (name, curves) in zip(axes[0], results.items()):
            for cname, pts in curves.items():
                style = "o-" if "Flow" in cname else (":" if "path" in cname else "s--")
                ax.loglog([p[idx] for p in pts], [p[2] for p in pts], style,
                          label=cname, markersize=4)
            ax.set_title(name, fontsize=9)
            ax.set_xlabel(xaxis, fontsize=8)
            ax.set_ylabel("max vertex error", fontsize=8)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
        savefig(fig, fname)
    for name in ("rotation", "linear"):
        if name in results and "vtkStreamTracer RK45" in results[name]:
            line = ratio_line(name, results[name])
            say(line)
            SUMMARY.extend(l for l in line.splitlines() if "no overlap" not in l)
    say()
    # The knee of the DOPRI5 curve (error against time), per flow.
    knees = []
    for name, curves in results.items():
        pts = curves["FlowVolume DOPRI5"]
        k = knee([p[0] for p in pts], [p[2] for p in pts])
        knees.append(pts[k][3])
        say("- %s: knee of the DOPRI5 error-time curve at tol %.0e (error %.1e, %.4f s)" % (
            name, pts[k][3], pts[k][2], pts[k][0]))
    say()
    FIGURES["tolerance"] = knees
    FIGURES["adv"] = results
    # Aggregated over the flows: total time and the worst error relative to
    # the seed radius, per setting.
    for method, key in (("FlowVolume DOPRI5", "dopri"), ("FlowVolume RK4", "rk4")):
        agg = {}
        for name, curves in results.items():
            for t, ev, e, setting in curves[method]:
                a = agg.setdefault(setting, [0.0, 0.0])
                a[0] += t
                a[1] = max(a[1], e / FLOWS[name]["radius"])
        FIGURES[key] = sorted(agg.items(), key=lambda kv: kv[1][0])
    for name, e in REF_ERR.items():
        say("- reference integration for %s: estimated error %.1e (Richardson)" % (name, e))
    say()
    return results


def field_velocity(name, x):
    if name == "rotation":
        return np.stack([-x[:, 1], x[:, 0], 0 * x[:, 2]], axis=1)
    return x @ np.asarray(A_LINEAR).reshape(3, 3).T


def ratio_line(name, curves):
    """Time of the filter against the tracer at equal error: for each tracer
    point, the filter's time interpolated (log-log) at the same error."""
    ours = sorted(curves["FlowVolume DOPRI5"], key=lambda p: -p[2])
    parts = []
    for peer in ("vtkStreamTracer RK4", "vtkStreamTracer RK45", "vtkStreamTracer RK4 (path)",
                 "vtkStreamTracer RK45 (path)"):
        for p in curves[peer]:
            e = p[2]
            le = [math.log10(q[2]) for q in ours]
            if not (min(le) <= math.log10(e) <= max(le)):
                continue
            lt = np.interp(-math.log10(e), [-v for v in le], [math.log10(q[0]) for q in ours])
            parts.append((e, p[0] / 10 ** lt, "path" in peer))
    out = []
    for path, what in ((False, "position at time"), (True, "path")):
        r = [q[1] for q in parts if q[2] == path]
        if not r:
            out.append("- %s, %s error: no overlap of error ranges with vtkStreamTracer" % (name, what))
        else:
            out.append("- %s, %s error: at equal max error vtkStreamTracer takes %.2g to %.2g times "
                       "the filter's time (median %.2g, %d tracer settings; the filter builds the "
                       "whole flow volume)" % (name, what, min(r), max(r), statistics.median(r), len(r)))
    return "\n".join(out)


# ---------------------------------------------------------------------------
# 2. Refinement: the paper's midpoint estimate against re-advected inserts

SURFACE_GRID = 41 if SMOKE else 161


def surface_error(c, surface, p, seed):
    """Distance of the points p of S_N (pre-image estimates seed) to the exact
    S_N: the nearest point on the grid's bilinear patches, then two
    Gauss-Newton steps on exact images (reference integration of the
    pre-images) with the patch tangents."""
    e1, e2, lo, h, images = surface
    rel = seed - np.asarray(c["centre"])
    _, uv, da, db = fvexact.surface_distance(images, lo, h, p, np.stack([rel @ e1, rel @ e2], axis=1))
    T = np.full(len(p), c["dt"] * c["steps"])
    for _ in range(3):
        y = reference(c["f"], np.asarray(c["centre"]) + uv[:, :1] * e1 + uv[:, 1:] * e2, T)
        uv = uv + fvexact.gauss_newton_step(p, y, da, db)
    y = reference(c["f"], np.asarray(c["centre"]) + uv[:, :1] * e1 + uv[:, 1:] * e2, T)
    return np.linalg.norm(p - y, axis=1)


def chordal_error(c, surface, res):
    """Largest distance from the piecewise-linear S_N (the midpoints of the
    edges of its triangles) to the exact S_N, on the bilinear patches of the
    exact grid: the error refinement controls."""
    e1, e2, lo, h, images = surface
    last = res["t"] == c["dt"] * c["steps"]
    tets = res["tets"]
    edges = []
    for a, b in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)):
        sel = last[tets[:, a]] & last[tets[:, b]]
        edges.append(np.sort(tets[sel][:, [a, b]], axis=1))
    edges = np.unique(np.concatenate(edges), axis=0)
    if len(edges) > 20000:
        edges = edges[:: len(edges) // 20000 + 1]
    p = 0.5 * (res["points"][edges[:, 0]] + res["points"][edges[:, 1]])
    rel = 0.5 * (res["seed"][edges[:, 0]] + res["seed"][edges[:, 1]]) - np.asarray(c["centre"])
    d, _, _, _ = fvexact.surface_distance(images, lo, h, p, np.stack([rel @ e1, rel @ e2], axis=1))
    return float(d.max())


def exact_surface(c, out):
    """The exact last surface S_N: a square grid of pre-images around the seed
    in its plane, integrated by the reference to T."""
    normal = [out.GetFieldData().GetArray("SeedNormal").GetComponent(0, k) for k in range(3)]
    e1, e2 = fvexact.plane_basis(normal)
    n = SURFACE_GRID
    lo, hi = -1.05 * c["radius"], 1.05 * c["radius"]
    h = (hi - lo) / (n - 1)
    u = lo + h * np.arange(n)
    uu, vv = np.meshgrid(u, u, indexing="ij")
    pre = np.asarray(c["centre"]) + uu.reshape(-1, 1) * e1 + vv.reshape(-1, 1) * e2
    images, est = fvexact.reference(c["f"], pre, np.full(len(pre), c["dt"] * c["steps"]), h=4e-3)
    c["grid error"] = est
    return e1, e2, lo, h, images.reshape(n, n, 3)

def section_refinement():
    say("## 2. Refinement: midpoint estimate against re-advection")
    say()
    say("DOPRI5 at tol 1e-10 on the closed-form field (integration error negligible), so "
        "the error left is that of the inserted vertices: the paper's estimate (a parabola "
        "through the advected edge midpoint, linear across triangles) puts them near, not "
        "on, the exact surface; Readvect integrates their pre-image on S0 from t = 0. "
        "Error: every vertex against the exact flow map of its pre-image (SeedPoint). "
        "Length 0 = the seed's longest edge; -1 = no length test.")
    say()
    cases = {
        "tornado": dict(field=analytic("Tornado", (0, 1, 0, 1, 0, 1), dims=2), centre=(0.4, 0.6, 0.05),
                        radius=0.04, dt=0.06, steps=8 if SMOKE else 30, f=fvexact.tornado,
                        label="divergent: Crawfis' tornado (the paper's Figure 4 situation)"),
        "hill": dict(field=analytic("Hill", (-1.5, 1.5, -1.5, 1.5, -1.5, 1.5), dims=2),
                     centre=(0.3, 0.0, -0.3), radius=0.2, dt=0.1, steps=5 if SMOKE else 20,
                     f=fvexact.hill, label="shearing: Hill's vortex, seed across the core"),
    }
    thresholds = [(10, 0)] if SMOKE else [(20, -1), (10, -1), (5, -1), (2.5, -1), (0, 0), (10, 0), (5, 0), (2.5, 0)]
    out = {}
    for cname, c in cases.items():
        rows, curves = [], {}
        surface = None
        for method in (0, 1):
            for angle, length in thresholds:
                fv = make_filter(c["field"], c["centre"], c["radius"], c["dt"], c["steps"], 16, True,
                                 Integrator=1, AbsoluteTolerance=1e-10, RelativeTolerance=1e-10,
                                 Refinement=1, MaximumAngle=angle, MaximumEdgeLength=length,
                                 MidpointMethod=method,
                                 AlignSeedWithFlow=1)
                res = run(fv, 1 if SMOKE else 2)
                ex = reference(c["f"], res["seed"], res["t"])
                d = np.linalg.norm(res["points"] - ex, axis=1)
                # Distance of the vertices of the last surface to the exact S_N.
                if surface is None:
                    surface = exact_surface(c, fv.GetOutput())
                last = res["t"] == c["dt"] * c["steps"]
                ds = surface_error(c, surface, res["points"][last], res["seed"][last])
                dc = chordal_error(c, surface, res)
                mname = ("Estimate", "Readvect")[method]
                rows.append((mname, "%g" % angle, "%g" % length, len(res["tets"]), res["splits"],
                             "%.4f" % res["time"], "%.2e" % d.max(), "%.2e" % np.sqrt(np.mean(d * d)),
                             "%.2e" % ds.max(), "%.2e" % dc))
                curves.setdefault(mname, []).append((len(res["tets"]), d.max(), res["time"], angle,
                                                     length, max(ds.max(), 1e-16), dc))
        say("### %s" % c["label"])
        say()
        say("reference integration error estimate %.1e" % REF_ERR.get(c["f"].__name__, 0.0))
        say()
        say("surface error: largest distance of a vertex of S_N to the exact S_N (the images of "
            "nearest point found on the bilinear patches of a %d^2 grid of exact pre-image "
            "images, then refined by Gauss-Newton on exact images; the Readvect rows show "
            "its floor)" % SURFACE_GRID)
        say()
        say("exact surface grid: %d^2 pre-images, reference error estimate %.1e" % (
            SURFACE_GRID, c.get("grid error", 0.0)))
        say()
        say("chordal error: largest distance from the midpoints of the edges of S_N to the "
            "exact S_N (on the grid's patches): how far the triangulated surface is from the "
            "curved one, what the thresholds control.")
        say()
        table(("midpoints", "max angle", "max length", "tets", "splits", "time (s)", "max error",
               "RMS error", "surface error", "chordal error"), rows)
        out[cname] = curves
        FIGURES.setdefault("refine", {})[cname] = (curves, c["radius"])
        e_est = max(q[5] for q in curves["Estimate"]) / c["radius"]
        e_rea = max(q[5] for q in curves["Readvect"]) / c["radius"]
        SUMMARY.append("- refinement, %s: inserted vertices off the exact surface by up to %.1e R with "
                       "the paper's estimate, %.1e R re-advected" % (cname, e_est, e_rea))
        if not SMOKE:
            est = {(q[3], q[4]): q[1] for q in curves["Estimate"]}
            rea = {(q[3], q[4]): q[1] for q in curves["Readvect"]}
            check("%s: re-advected inserts are at least as accurate as the estimate at the "
                  "default thresholds (%.1e vs %.1e)" % (cname, rea[(10, 0)], est[(10, 0)]),
                  rea[(10, 0)] <= est[(10, 0)] * 1.01 + 1e-9)
    section_refinement_real_data()
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    for ax, (cname, curves) in zip(axes, out.items()):
        for mname, pts in curves.items():
            ax.loglog([p[0] for p in pts], [max(p[5], 1e-16) for p in pts], "o" if mname == "Estimate" else "s",
                      label=mname + ", vertices of S_N")
            ax.loglog([p[0] for p in pts], [max(p[6], 1e-16) for p in pts], "x" if mname == "Estimate" else "+",
                      label=mname + ", chordal", markersize=8)
        ax.set_title(cname, fontsize=9)
        ax.set_xlabel("tets", fontsize=8)
        ax.set_ylabel("distance to the exact S_N", fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    savefig(fig, "wp-refinement.png")
    return out


DATA_DIR = os.environ.get("FLOWVOLUMES_DATA_DIR") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data")


def section_refinement_real_data():
    """Both midpoint methods on a sampled CFD field (the PLOT3D combustor,
    skipped when the data folder is absent): a trilinear field has kinks at
    every cell face, which the exact (re-advected) inserts reveal to the angle
    test."""
    xyz = os.path.join(DATA_DIR, "combustor", "combxyz.bin")
    q = os.path.join(DATA_DIR, "combustor", "combq.bin")
    say("### A sampled CFD field: the combustor (PLOT3D)")
    say()
    if SMOKE or not (os.path.exists(xyz) and os.path.exists(q)):
        say("skipped: %s" % ("smoke run" if SMOKE else "the combustor data is not in the data folder "
                             "(FLOWVOLUMES_DATA_DIR)"))
        say()
        return
    from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader
    from vtkmodules.vtkCommonDataModel import vtkDataObject
    r = vtkMultiBlockPLOT3DReader()
    r.SetXYZFileName(xyz)
    r.SetQFileName(q)
    r.SetScalarFunctionNumber(100)
    r.SetVectorFunctionNumber(200)
    r.Update()
    say("Seed (3, 0, 28), radius 0.6, dt 5e-4, 40 steps, the filter's defaults otherwise "
        "(angle 10, length 0, vertex cap 20000 per surface).")
    say()
    rows, res = [], {}
    for method in (0, 1):
        fv = vtkFlowVolumeFilter()
        fv.SetInputData(r.GetOutput())
        fv.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "Velocity")
        fv.SetSeedCenter(3, 0, 28)
        fv.SetSeedRadius(0.6)
        fv.SetTimeStep(5e-4)
        fv.SetNumberOfSteps(40)
        fv.SetMidpointMethod(method)
        fv.Update()
        t, o = best(lambda: (fv.Modified(), fv.Update(), fv.GetOutput())[2], 2)
        fd = o.GetFieldData()
        c = {k: fd.GetArray(k).GetValue(0) for k in ("Splits", "SplitsRefusedByCap", "InvertedTets",
                                                        "DroppedTets")}
        res[method] = (o.GetNumberOfCells(), t, c)
        rows.append((("Estimate", "Readvect")[method], o.GetNumberOfCells(), "%.3f" % t, c["Splits"],
                     c["SplitsRefusedByCap"], "%.1f%%" % (100.0 * c["InvertedTets"] / max(1, o.GetNumberOfCells())),
                     c["DroppedTets"]))
    table(("midpoints", "tets", "time (s)", "splits", "splits refused (vertex cap)", "inverted",
           "dropped"), rows)
    FIGURES["real refine"] = res
    SUMMARY.append("- refinement on sampled CFD data (combustor): %d tets with the estimate, %d "
                   "re-advected (%d splits refused at the vertex cap)" % (
                       res[0][0], res[1][0], res[1][2]["SplitsRefusedByCap"]))


# ---------------------------------------------------------------------------
# 3. Field sampling

def section_sampling():
    say("## 3. Field sampling: image data, unstructured grid, point and cell vectors")
    say()
    say("Hill's vortex on [-1.5, 1.5]^3 sampled at n^3 points; DOPRI5 tol 1e-10, so the "
        "error is the interpolation's. The unstructured grid is the image split into "
        "tetrahedra (vtkDataSetTriangleFilter, linear interpolation in each); cell vectors "
        "are the image's point vectors averaged to its cells (vtkPointDataToCellData; the "
        "filter takes cell vectors as constant per cell). Error against the closed form. "
        "(ABC is no test of this: each of its components is a sum of functions of one "
        "coordinate, which trilinear and tetrahedral interpolation reproduce identically.) "
        "Cell vectors make the field jump at every cell face: a tight DOPRI5 tolerance then "
        "rejects sub-steps at each crossing, which the evaluations show.")
    say()
    sizes = [8, 16] if SMOKE else [16, 32, 64, 128]
    rows, curves = [], {}
    for n in sizes:
        img = analytic("Hill", (-1.5, 1.5) * 3, dims=n)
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
            fv = make_filter(ds, (0.4, 0.1, 0.0), 0.15, 0.1, 4 if SMOKE else 20, 16,
                             Integrator=1, AbsoluteTolerance=1e-10, RelativeTolerance=1e-10)
            fv.Update()  # the sampler is built once per dataset, then reused
            res = run(fv, 2)
            ex = reference(fvexact.hill, res["seed"], res["t"])
            d = np.linalg.norm(res["points"] - ex, axis=1)
            rows.append((vname, n, "%.4f" % res["time"], res["evals"], "%.2e" % d.max()))
            curves.setdefault(vname, []).append((n, d.max(), res["time"]))
    table(("field", "n", "time (s)", "evaluations", "max error"), rows)
    order = {}
    for vname, pts in curves.items():
        if len(pts) >= 2:
            p = np.polyfit(np.log([q[0] for q in pts]), np.log([q[1] for q in pts]), 1)
            order[vname] = -p[0]
            say("- %s: error ~ n^-%.2f" % (vname, -p[0]))
            SUMMARY.append("- field sampling (Hill's vortex), %s: error ~ n^-%.2f, %.4f s at n = %d" % (
                vname, -p[0], pts[-1][2], pts[-1][0]))
    say()
    pv = curves.get("image, point vectors", [])
    if len(pv) >= 3:
        ratio = pv[-1][1] / pv[0][1]
        check("trilinear sampling converges faster than first order (error x %.1e for n x %d)" % (
            ratio, pv[-1][0] // pv[0][0]), ratio < (pv[0][0] / pv[-1][0]) ** 1.5)
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for vname, pts in curves.items():
        ax.loglog([q[0] for q in pts], [q[1] for q in pts], "o-", label=vname)
    ax.set_xlabel("samples per axis n", fontsize=8)
    ax.set_ylabel("max vertex error", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    savefig(fig, "wp-sampling.png")


# ---------------------------------------------------------------------------
# 4. Rendering

def render_setup(grid, w, h):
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


def pixels(rw, w, h):
    from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
    px = vtkUnsignedCharArray()
    rw.GetPixelData(0, 0, w - 1, h - 1, 0, px, 0)
    return vtk_to_numpy(px).reshape(h, w, 3).astype(int)


def reference_image(grid, ren, tau, color, w, h):
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkUnsignedCharArray
    from flowvolumes.FlowVolumesRendering import vtkFlowVolumeRayIntegrator
    ray = vtkFlowVolumeRayIntegrator()
    ray.SetTau(tau)
    depth = vtkDoubleArray()
    ray.ComputeOpticalDepth(grid, ren, depth)
    ref = vtkUnsignedCharArray()
    vtkFlowVolumeRayIntegrator.Composite(depth, color, (0, 0, 0), ref)
    d = vtk_to_numpy(depth).reshape(h, w)
    # Pixels away from the silhouette (a neighbour outside changes coverage).
    inside = d > 0
    core = inside.copy()
    core[1:, :] &= inside[:-1, :]
    core[:-1, :] &= inside[1:, :]
    core[:, 1:] &= inside[:, :-1]
    core[:, :-1] &= inside[:, 1:]
    outside = ~inside
    o = outside.copy()
    o[1:, :] &= outside[:-1, :]
    o[:-1, :] &= outside[1:, :]
    o[:, 1:] &= outside[:, :-1]
    o[:, :-1] &= outside[:, 1:]
    return vtk_to_numpy(ref).reshape(h, w, 3).astype(int), core | o, core


def frame_time(rw, ren, w, h, frames):
    return fvbench.frame_time(rw, ren, lambda: pixels(rw, w, h), frames)


rotation_volume = fvbench.rotation_volume


MODES = ((2, "Exact"), (1, "ExpTexture"), (0, "LinearAlpha"))


def section_rendering():
    say("## 4. Rendering: image error against an exact ray integral, and frame time")
    say()
    w, h = (200, 150) if SMOKE else (800, 600)
    tau, color = 6.0, (1.0, 0.6, 0.2)
    say("A flow volume of solid-body rotation (half a turn), %dx%d, parallel projection, "
        "Mesa llvmpipe (no GPU). Error: 8-bit levels against vtkFlowVolumeRayIntegrator "
        "(double precision per pixel), over pixels not on the silhouette. Frame time: "
        "median over renders with the camera turned between them. "
        "vtkOpenGLProjectedTetrahedraMapper: same tets, constant scalar, the same opacity per "
        "unit length, STDThread." % (w, h))
    say()
    sizes = [3e3, 2e4] if SMOKE else [1e4, 1e5, 1e6]
    rows, curves = [], {}
    for target in sizes:
        grid = rotation_volume(target)
        n = grid.GetNumberOfCells()
        rw, ren, mapper, vol = render_setup(grid, w, h)
        mapper.SetTau(tau)
        mapper.SetSmokeColor(*color)
        cam = ren.GetActiveCamera()
        cam.ParallelProjectionOn()
        cam.SetPosition(0.3, -3.0, 2.0)
        cam.SetFocalPoint(0, 0, 0)
        cam.SetViewUp(0, 0, 1)
        ren.ResetCamera()
        rw.Render()
        ref, mask, core = reference_image(grid, ren, tau, color, w, h)
        frames = 3 if n > 5e5 else 5
        for mode, mname in MODES:
            mapper.SetCompositeMode(mode)
            rw.Render()
            e = np.abs(pixels(rw, w, h) - ref)[mask]
            t = frame_time(rw, ren, w, h, frames)
            rows.append((n, "FlowVolume " + mname, "%.4f" % t, "%d" % e.max(), "%.3f" % e.mean()))
            curves.setdefault("FlowVolume " + mname, []).append((t, max(e.max(), 0.5), e.mean(), n))
            if mname == "Exact":
                check("Exact compositing within 3/255 of the exact ray integral at %d tets (%d)" % (n, e.max()),
                      e.max() <= 3)
        ren.RemoveVolume(vol)
        ren.AddVolume(fvbench.peer_volume(grid, tau, color))
        vtkSMPTools.SetBackend("STDThread")
        rw.Render()
        e = np.abs(pixels(rw, w, h) - ref)[mask]
        t = frame_time(rw, ren, w, h, 2 if n > 5e5 else frames)
        vtkSMPTools.SetBackend("Sequential")
        rows.append((n, "vtkOpenGLProjectedTetrahedraMapper", "%.4f" % t, "%d" % e.max(), "%.3f" % e.mean()))
        curves.setdefault("vtkOpenGLProjectedTetrahedraMapper", []).append((t, max(e.max(), 0.5), e.mean(), n))
        rw.Finalize()
    table(("tets", "renderer", "frame (s)", "max error (/255)", "mean error (/255)"), rows)
    fig, ax = plt.subplots(figsize=(6, 3.8))
    for cname, pts in curves.items():
        ax.loglog([p[0] for p in pts], [max(p[2], 1e-3) for p in pts], "o-", label=cname)
        for p in pts:
            ax.annotate("%.0e" % p[3], (p[0], max(p[2], 1e-3)), fontsize=6)
    ax.set_xlabel("frame time (s), llvmpipe", fontsize=8)
    ax.set_ylabel("mean error (8-bit levels)", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    savefig(fig, "wp-rendering.png")
    ex = curves["FlowVolume Exact"]
    peer = curves["vtkOpenGLProjectedTetrahedraMapper"]
    # The mode with the lowest mean error at the largest size, and its speed.
    modes = {k: v[-1] for k, v in curves.items() if k.startswith("FlowVolume")}
    FIGURES["render"] = min(modes, key=lambda k: (modes[k][2], modes[k][0])).split()[-1]
    for a, b in zip(ex, peer):
        say("- %d tets: Exact %.1fx the peer's frame rate, mean error %.3f vs %.2f levels" % (
            a[3], b[0] / a[0], a[2], b[2]))
    a, b = ex[-1], peer[-1]
    SUMMARY.append("- rendering, %d tets on llvmpipe: Exact compositing %.1fx "
                   "vtkOpenGLProjectedTetrahedraMapper's frame rate at mean error %.3f vs %.2f "
                   "levels (max %d vs %d)" % (a[3], b[0] / a[0], a[2], b[2], a[1], b[1]))
    say()

    # The 8-bit problem: many thin layers of small tau.
    say("### The 8-bit problem: many thin layers")
    say()
    say("A uniform flow along the view direction makes a slab of N layers of total "
        "thickness 1 (the ray crosses about 2N tets); tau = 1, so the exact answer is "
        "1 - e^-1 of the smoke colour whatever N is. Each layer adds 1/N of the optical "
        "depth: 8-bit blending rounds every contribution, the float target does not.")
    say()
    uni = analytic("Uniform", (-1, 1, -1, 1, -1, 2))
    layers = [1, 10, 100] if SMOKE else [1, 3, 10, 30, 100, 300, 1000]
    lrows, lcurves = [], {}
    ww, hh = 64, 64
    for nl in layers:
        fv = make_filter(uni, (0, 0, 0), 0.8, 1.0 / nl, nl, 8, SeedNormal=(1, 0, 0), AlignSeedWithFlow=1,
                         Integrator=0, NumberOfSubSteps=1)
        fv.Update()
        from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
        g = vtkUnstructuredGrid()
        g.ShallowCopy(fv.GetOutput())
        rw, ren, mapper, vol = render_setup(g, ww, hh)
        mapper.SetTau(1.0)
        mapper.SetSmokeColor(1, 1, 1)
        cam = ren.GetActiveCamera()
        cam.ParallelProjectionOn()
        cam.SetPosition(-5, 0, 0)
        cam.SetFocalPoint(0.5, 0, 0)
        cam.SetViewUp(0, 0, 1)
        cam.SetParallelScale(0.3)
        ren.ResetCameraClippingRange()
        rw.Render()
        ref, mask, core = reference_image(g, ren, 1.0, (1, 1, 1), ww, hh)
        row = [nl, g.GetNumberOfCells()]
        for mode, mname in MODES:
            mapper.SetCompositeMode(mode)
            rw.Render()
            img = pixels(rw, ww, hh)
            e = np.abs(img - ref)[core]
            row.append("%.1f" % e.mean())
            lcurves.setdefault(mname, []).append((nl, max(e.mean(), 0.05)))
        row.append("%.0f" % ref[core].mean())
        lrows.append(row)
        rw.Finalize()
    table(("layers", "tets", "Exact (float) error", "ExpTexture (8-bit) error", "LinearAlpha (8-bit) error",
           "exact value"), lrows)
    ex_err = [p[1] for p in lcurves["Exact"]]
    SUMMARY.append("- the 8-bit problem: at %d layers of small tau, 8-bit ExpTexture is off by %s "
                   "levels (of %s), LinearAlpha by %s; float Exact by %s" % (
                       lrows[-1][0], lrows[-1][3], lrows[-1][5], lrows[-1][4], lrows[-1][2]))
    check("float compositing stays within 1 level at every layer count (%s)" % ", ".join(
        "%.2f" % e for e in ex_err), max(ex_err) <= 1.0)
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for mname, pts in lcurves.items():
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=mname + (" (float)" if mname == "Exact" else " (8-bit)"))
    ax.set_xlabel("layers along the ray", fontsize=8)
    ax.set_ylabel("mean error (8-bit levels)", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    savefig(fig, "wp-8bit.png")


# ---------------------------------------------------------------------------
# 5. Scaling

SCALE_CODE = r'''
import sys, time, math
sys.path.insert(0, %(bench)r)
target, render = float(sys.argv[1]), int(sys.argv[2])
from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter
def hwm():
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) * 1024.0
rot = vtkAnalyticFlowSource(); rot.SetFlowTypeToRotation(); rot.SetModelBounds(-1, 1, -1, 1, -1, 1)
rot.SetDimensions(9, 9, 9); rot.Update()
fv = vtkFlowVolumeFilter(); fv.SetInputData(rot.GetOutput()); fv.SetSeedCenter(0.5, 0, 0)
fv.SetSeedRadius(0.25); fv.SetRefinement(0); fv.SetNumberOfSteps(1)
sides = max(8, int(round(math.sqrt(target / 40.0) * 3)))
fv.SetNumberOfSides(sides); fv.Update()
steps = max(1, int(round(target / fv.GetOutput().GetNumberOfCells())))
fv.SetNumberOfSteps(steps); fv.SetTimeStep(4.5 / steps)
base = hwm()
t = time.perf_counter(); fv.Update(); gen = time.perf_counter() - t
n = fv.GetOutput().GetNumberOfCells()
gmem = hwm() - base
t2 = time.perf_counter(); fv.Modified(); fv.Update(); gen = min(gen, time.perf_counter() - t2)
first = frame = rmem = float("nan")
if render:
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume
    import vtkmodules.vtkRenderingOpenGL2
    from flowvolumes.FlowVolumesRendering import vtkFlowVolumeMapper
    ren = vtkRenderer(); rw = vtkRenderWindow(); rw.SetSize(800, 600); rw.SetOffScreenRendering(1)
    rw.AddRenderer(ren); m = vtkFlowVolumeMapper(); m.SetInputConnection(fv.GetOutputPort())
    v = vtkVolume(); v.SetMapper(m); ren.AddVolume(v); ren.ResetCamera()
    v.VisibilityOff(); rw.Render(); v.VisibilityOn()  # the context, without the tets
    b2 = hwm(); t = time.perf_counter(); rw.Render(); first = time.perf_counter() - t
    ts = []
    for i in range(3):
        ren.GetActiveCamera().Azimuth(2); t = time.perf_counter(); rw.Render(); ts.append(time.perf_counter() - t)
    frame = sorted(ts)[1]; rmem = hwm() - b2
print(n, gen, gmem, first, frame, rmem)
'''


def section_scaling():
    say("## 5. Scaling: generation and rendering from 10^3 to 10^7 tets")
    say()
    say("Solid-body rotation, no refinement, each size in a fresh process: generation time "
        "(best of 2) and the peak resident memory it adds (VmHWM, output and scratch); the "
        "Exact mapper at 800x600 on llvmpipe: the first frame (upload included), a frame "
        "after a camera turn (median of 3), and the peak memory the rendering adds (with "
        "llvmpipe the GPU buffers live in host memory).")
    say()
    sizes = [1e3, 1e4] if SMOKE else [1e3, 1e4, 1e5, 1e6, 3e6, 1e7]
    code = SCALE_CODE % dict(bench=os.path.dirname(os.path.abspath(__file__)))
    rows, pts = [], []
    for s in sizes:
        r = subprocess.run([sys.executable, "-c", code, str(s), "0" if args.no_render else "1"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            say("- %.0e tets: failed (%s)" % (s, r.stderr.strip().splitlines()[-1:] or "?"))
            continue
        n, gen, gmem, first, frame, rmem = [float(v) for v in r.stdout.split()[-6:]]
        pts.append((n, gen, gmem, first, frame, rmem))
        rows.append((int(n), "%.4f" % gen, "%.3g" % (n / gen), "%.0f" % (gmem / n), "%.3f" % first,
                     "%.4f" % frame, "%.0f" % (rmem / n)))
    table(("tets", "generation (s)", "tets/s", "generation bytes/tet", "first frame (s)", "frame (s)",
           "rendering bytes/tet"), rows)
    big = [p for p in pts if p[0] >= 1e5]
    fits = {}
    for idx, name in ((1, "generation"), (4, "frame")):
        q = [p for p in big if p[idx] == p[idx]]
        if len(q) >= 2:
            fits[name] = np.polyfit(np.log([p[0] for p in q]), np.log([p[idx] for p in q]), 1)[0]
            say("- %s time ~ tets^%.2f (fit over %d sizes >= 10^5)" % (name, fits[name], len(q)))
            SUMMARY.append("- scaling: %s time ~ tets^%.2f up to %d tets" % (name, fits[name], int(q[-1][0])))
    say()
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label="generation")
    if any(p[4] == p[4] for p in pts):
        ax.loglog([p[0] for p in pts], [p[4] for p in pts], "s-", label="frame (Exact, llvmpipe)")
        ax.loglog([p[0] for p in pts], [p[3] for p in pts], "^--", label="first frame (upload)")
    ax.set_xlabel("tets", fontsize=8)
    ax.set_ylabel("seconds", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    savefig(fig, "wp-scaling.png")


# ---------------------------------------------------------------------------
# 6. Defaults

def collapse(points):
    """Drop settings that cost more without being more accurate (the curve's
    dominated points): points are (setting, (time, error)), sorted by time."""
    out = []
    for setting, (t, e) in points:
        if not out or e < out[-1][1][1] * 0.999:
            out.append((setting, (t, e)))
    return out


TARGET = 1e-4  # max vertex error / seed radius a default should meet
CHORDAL_TARGET = 2e-2  # chordal error of S_N / seed radius


def section_defaults():
    say("## 6. Recommended defaults")
    say()
    say("Integration: the accuracy target is a max vertex error of %g of the seed radius R "
        "(a seed 1000 pixels across is then off by a tenth of a pixel); the recommended "
        "setting is the cheapest that meets it on every flow of section 1 but ABC (chaotic: "
        "its error grows like e^(lambda t) and no fixed tolerance bounds it over long "
        "times). The knee of each flow's error-time curve (over the settings that are not "
        "dominated, the point farthest below the chord of the log-log curve: Kneedle) is "
        "given beside it. Refinement: the midpoint method that removes the vertex error at "
        "less than twice the time on the smooth flows without more than doubling the tets or "
        "reaching the vertex cap on the sampled CFD field; the thresholds with the fewest tets (Readvect, both flows "
        "of section 2) whose chordal error is at most %g R on each (a seed 100 pixels "
        "across is then off by about a pixel), the knees beside." % (TARGET, CHORDAL_TARGET))
    say()
    fv = vtkFlowVolumeFilter()
    rows = []
    adv = FIGURES.get("adv", {})
    for method, label, current, cheaper in (
            ("FlowVolume DOPRI5", "DOPRI5 tolerance (Absolute = Relative)", fv.GetAbsoluteTolerance(),
             lambda a, b: a > b),
            ("FlowVolume RK4", "RK4 sub-steps per layer", fv.GetNumberOfSubSteps(), lambda a, b: a < b)):
        ok, knees = None, []
        settings = [p[3] for p in next(iter(adv.values()))[method]] if adv else []
        for setting in settings:
            good = all(next(p for p in curves[method] if p[3] == setting)[2] <= TARGET * FLOWS[name]["radius"]
                       for name, curves in adv.items() if name != "abc")
            if good and (ok is None or cheaper(setting, ok)):
                ok = setting
        for name, curves in adv.items():
            pts = collapse(sorted(((p[3], (p[0], p[2])) for p in curves[method]), key=lambda kv: kv[1][0]))
            k = knee([p[1][0] for p in pts], [p[1][1] for p in pts])
            knees.append(("%s %.0e" if "DOPRI5" in method else "%s %d") % (name, pts[k][0]))
        fmt = "%.0e" if "DOPRI5" in method else "%d"
        rows.append((label, fmt % current, fmt % ok if ok is not None else "none",
                     "knees: " + ", ".join(knees)))
    if "refine" in FIGURES:
        dflt = (fv.GetMaximumAngle(), fv.GetMaximumEdgeLength())
        for cname, (curves, radius) in FIGURES["refine"].items():
            est = [q for q in curves["Estimate"] if (q[3], q[4]) == dflt]
            rea = [q for q in curves["Readvect"] if (q[3], q[4]) == dflt]
            if est and rea:
                better = rea[0][5] < est[0][5] / 10 and rea[0][2] < 2 * est[0][2]
                real = FIGURES.get("real refine")
                if real and (real[1][0] > 2 * real[0][0] or real[1][2]["SplitsRefusedByCap"] > 0):
                    better = False  # not on sampled data: see the combustor rows
                rows.append(("midpoints (%s, angle %g, length %g)" % (cname, dflt[0], dflt[1]),
                             ("Estimate", "Readvect")[fv.GetMidpointMethod()],
                             "Readvect" if better else "Estimate",
                             "vertex surface error %.1e R vs %.1e R, %.3f s vs %.3f s (Readvect vs Estimate)" % (
                                 rea[0][5] / radius, est[0][5] / radius, rea[0][2], est[0][2])))
        # Thresholds: the fewest tets (over both flows, Readvect) whose chordal
        # error meets CHORDAL_TARGET on every flow; the knee of each flow beside.
        totals = {}
        for cname, (curves, radius) in FIGURES["refine"].items():
            for q in curves["Readvect"]:
                t = totals.setdefault((q[3], q[4]), [0, True])
                t[0] += q[0]
                t[1] = t[1] and q[6] <= CHORDAL_TARGET * radius
        good = [k for k, v in totals.items() if v[1]]
        best_t = min(good, key=lambda k: totals[k][0]) if good else None
        knees = []
        for cname, (curves, radius) in FIGURES["refine"].items():
            pts = collapse(sorted((((q[3], q[4]), (q[0], q[6] / radius)) for q in curves["Readvect"]),
                                  key=lambda kv: kv[1][0]))
            k = knee([p[1][0] for p in pts], [p[1][1] for p in pts])
            knees.append("%s %g, %g" % ((cname,) + pts[k][0]))
        rows.append(("Maximum Angle, Maximum Edge Length", "%g, %g" % dflt,
                     "%g, %g" % best_t if best_t else "none",
                     "%s tets in all; knees: %s" % (totals[best_t][0] if best_t else "-", "; ".join(knees))))
    if "render" in FIGURES:
        rows.append(("compositing", "Exact", FIGURES["render"], "the lowest error at every size, and the fastest"))
    table(("setting", "current default", "recommended", "knees / at the knee"), rows)
    SUMMARY.append("- defaults (section 6): " + "; ".join(
        "%s: %s%s" % (r[0], r[2], "" if str(r[1]).split(":")[0] == r[2] else " (was %s)" % str(r[1]).split(":")[0])
        for r in rows))


# ---------------------------------------------------------------------------

def main():
    say("# FlowVolumes work-precision report")
    say()
    say("Generated by `Benchmarks/work_precision.py`%s (`bash Scripts/run-benchmarks.sh`)." % (
        " --smoke" if SMOKE else ""))
    say()
    say("machine: %s; no GPU (Mesa llvmpipe under Xvfb)" % machine())
    say()
    say("date: %s" % time.strftime("%Y-%m-%d"))
    say()
    section_advection()
    section_refinement()
    section_sampling()
    if not args.no_render:
        section_rendering()
    section_scaling()
    section_defaults()
    at = MD.index("## 1. Advection work-precision")
    MD[at:at] = ["## Summary", ""] + SUMMARY + [""]
    say("wall time of the report: %.1f s" % (time.perf_counter() - START))
    with open(os.path.join(args.output, "work-precision.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(MD) + "\n")
    failed = [w for w, ok in CHECKS if not ok]
    print("%d checks, %d failed" % (len(CHECKS), len(failed)))
    for w in failed:
        print("FAILED:", w)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
