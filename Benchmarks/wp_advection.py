"""Section 1 of the work-precision report: advection. Error against run
time and against velocity evaluations of the filter's RK4 and DOPRI5 on five
flows with exact answers, vtkStreamTracer beside it on the two whose sampled
field is exact."""
import math
import statistics

import matplotlib.pyplot as plt
import numpy as np

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints, vtkSMPTools
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersFlowPaths import vtkStreamTracer

import fvbench
import fvexact
import wp_flows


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
    t, out = fvbench.best(go, 2)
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


def run(report, smoke, reference):
    """Section 1: returns (the curves per flow: method -> [(time, evaluations,
    max error, setting)], the flows table of wp_flows)."""
    report.say("## 1. Advection work-precision")
    report.say()
    report.say("Refinement off, so every method moves the same vertices; errors are over "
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
    report.say()
    rk4_sub = [1, 2, 4] if smoke else [1, 2, 4, 8, 16, 32, 64]
    tols = [1e-3, 1e-6, 1e-9] if smoke else [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12]
    sides = 16 if smoke else 128
    flows = wp_flows.flows(reference)
    results = {}
    for name, fl in flows.items():
        if smoke and name in ("hill", "tornado"):
            continue
        results[name] = flow(report, reference, name, fl, rk4_sub, tols, sides)
    plots(report, results)
    for name in ("rotation", "linear"):
        if name in results and "vtkStreamTracer RK45" in results[name]:
            line = ratio_line(name, results[name])
            report.say(line)
            report.summary.extend(l for l in line.splitlines() if "no overlap" not in l)
    report.say()
    # The knee of the DOPRI5 curve (error against time), per flow.
    for name, curves in results.items():
        pts = curves["FlowVolume DOPRI5"]
        k = fvbench.knee([p[0] for p in pts], [p[2] for p in pts])
        report.say("- %s: knee of the DOPRI5 error-time curve at tol %.0e (error %.1e, %.4f s)" % (
            name, pts[k][3], pts[k][2], pts[k][0]))
    report.say()
    for name, e in reference.errors.items():
        report.say("- reference integration for %s: estimated error %.1e (Richardson)" % (name, e))
    report.say()
    return results, flows


def flow(report, reference, name, fl, rk4_sub, tols, sides):
    """One flow: the filter's runs, the tracer's (where fl["peer"]), their
    table and the exact-answer checks; returns the curves."""
    field = fl["field"]()
    dt = fl["T"] / fl["steps"]
    rows, curves = [], {}
    exact = None
    for method, settings in (("RK4", rk4_sub), ("DOPRI5", tols)):
        for s in settings:
            kw = dict(Integrator=0, NumberOfSubSteps=s) if method == "RK4" else \
                dict(Integrator=1, AbsoluteTolerance=s, RelativeTolerance=s)
            fv = fvbench.make_filter(field, fl["centre"], fl["radius"], dt, fl["steps"], sides,
                                     fl["exact_field"], **kw)
            res = fvbench.run_filter(fv)
            # The exact positions, recomputed unless the vertices and their
            # times are the same as the last run's (exit times differ by method).
            if exact is None or not (np.array_equal(exact[1], res["t"]) and
                                     np.array_equal(exact[2], res["seed"])):
                exact = (fl["phi"](res["seed"], res["t"]), res["t"], res["seed"])
            emax, erms, ev = fvbench.errors(res, exact[0])
            label = "%d sub-steps" % s if method == "RK4" else "tol %.0e" % s
            rows.append(("FlowVolume " + method, label, "%.4f" % res["time"], res["evals"],
                         "%.2e" % emax, "%.2e" % erms, "%.2e" % ev))
            curves.setdefault("FlowVolume " + method, []).append(
                (res["time"], res["evals"], max(emax, 1e-16), s))
    nverts = int(np.count_nonzero(res["t"] == 0.0))
    if fl["peer"]:
        tracer_rows(name, fl, field, res["seed"][res["t"] == 0.0], dt, rk4_sub, tols, rows, curves)
    report.say("### %s" % fl["label"])
    report.say()
    report.say("%d seed vertices, %d layers of dt = %.4g, T = %.4g%s." % (
        nverts, fl["steps"], dt, fl["T"],
        "; the closed form evaluated, not sampled (UseAnalyticField)" if fl["exact_field"]
        else "; image data %s" % (field.GetDimensions(),)))
    report.say()
    report.table(("tool", "setting", "time (s)", "velocity evaluations", "max error", "RMS error",
                  "volume error", "path error"), [r + ("",) * (8 - len(r)) for r in rows])
    # Exact-answer checks: the tightest DOPRI5 meets the flow map.
    tight = curves["FlowVolume DOPRI5"][-1][2]
    scale = fl["radius"]
    report.check("%s: DOPRI5 at tol %.0e within 1e-4 of the seed radius of the exact flow map "
                 "(%.1e)" % (name, tols[-1], tight),
                 tight < 1e-4 * scale + 10 * reference.errors.get(name, 0.0))
    rk = [c[2] for c in curves["FlowVolume RK4"]]
    report.check("%s: RK4 error falls with more sub-steps (%s)" % (
        name, ", ".join("%.1e" % e for e in rk)), rk[-1] < rk[0])
    return curves


def tracer_rows(name, fl, field, seeds, dt, rk4_sub, tols, rows, curves):
    """vtkStreamTracer RK4 and RK45 from the seed vertices: rows of the table
    and curves (position at time, and path error) added."""
    speeds = np.linalg.norm(wp_flows.field_velocity(name, seeds), axis=1)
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
            dp = fvexact.path_distance(fl["phi"], lambda y: wp_flows.field_velocity(name, y), x0, x, it)
            evals = steps * (4 if method == "RK4" else 6)
            label = "step %.3g" % length if method == "RK4" else "MaximumError %.0e" % s
            rows.append(("vtkStreamTracer " + method, label, "%.4f" % tn, evals,
                         "%.2e" % d.max(), "%.2e" % np.sqrt(np.mean(d * d)), "",
                         "%.2e" % dp.max()))
            curves.setdefault("vtkStreamTracer " + method, []).append(
                (tn, evals, max(d.max(), 1e-16), s))
            curves.setdefault("vtkStreamTracer " + method + " (path)", []).append(
                (tn, evals, max(dp.max(), 1e-16), s))


def plots(report, results):
    """Error against time and against evaluations, one panel per flow."""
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
        report.figure(fig, fname)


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
