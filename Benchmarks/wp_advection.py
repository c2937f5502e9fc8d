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


SEED_VERTICES = {}  # flow name -> seed vertices of its runs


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
    report.say("DOPRI5 takes the steps its tolerance allows, across layer times, and gives each "
               "S_n by its dense output (the fourth-order continuous extension of Dormand and "
               "Prince, Hairer-Norsett-Wanner II.6) where the field is smooth: on the closed forms "
               "(ABC, Hill, tornado: UseAnalyticField) by default, and on any field with "
               "MaximumStepSize set. On sampled fields it lands on every layer by default, its "
               "sub-steps below TimeStep (trilinear interpolation has a kink at every cell face, "
               "which the error estimate misses on steps across many cells): 'FlowVolume DOPRI5' "
               "on the rotation and linear flows is that. 'FlowVolume DOPRI5 dense' is DOPRI5 "
               "with MaximumStepSize = T on the same sampled fields, where trilinear interpolation "
               "is exact (no kinks): across layers, as on the closed forms. Dense output is "
               "fourth order, so at a given tolerance its surfaces are about as far off as the "
               "tolerance (the landing steps' fifth-order ends are much closer): compare at equal "
               "error, not at equal tolerance. The last table is the rotation again in 1000 thin "
               "layers (dt = T / 1000), where landing costs at least one step per layer.")
    report.say()
    report.say("Reading the evaluation ratios: the tracer's errors are taken at its own step ends, where a Runge-Kutta step is most accurate, the filter's at every layer time, for DOPRI5 by dense output between its step ends (fourth order); the tracer cannot put points at given times.")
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
    dense = dense_layers(report, reference, flows, results, smoke)
    shown = dict(results, **{"dense layers": dense})
    plots(report, shown)
    for name in shown:
        if "vtkStreamTracer RK45" not in shown[name]:
            continue
        for mine in ("FlowVolume DOPRI5", "FlowVolume DOPRI5 dense"):
            for idx, what in ((0, "time"), (1, "velocity evaluations")):
                if idx == 1 and not mine.endswith("dense"):
                    continue
                line = ratio_line(name, shown[name], mine, idx, what)
                report.say(line)
                # The summary: every overlap of the landing DOPRI5 (as
                # before dense output) and the position-at-time ones of the
                # dense DOPRI5.
                report.summary.extend(
                    l for l in line.splitlines() if "no overlap" not in l and
                    (mine == "FlowVolume DOPRI5" or "position at time" in l))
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


def flow(report, reference, name, fl, rk4_sub, tols, sides, dense_tols=None, repeat=3):
    """One flow: the filter's runs, the tracer's (where fl["peer"]), their
    table and the exact-answer checks; returns the curves. On the sampled
    flows (fl["peer"]) DOPRI5 lands on every layer by default; "DOPRI5
    dense" is DOPRI5 with MaximumStepSize T: across layers, each surface by
    dense output, as on the closed forms by default (dense_tols: its
    tolerances; default: tols)."""
    field = fl["field"]()
    dt = fl["T"] / fl["steps"]
    rows, curves = [], {}
    exact = None
    methods = [("RK4", rk4_sub), ("DOPRI5", tols)]
    if fl["peer"]:
        methods.append(("DOPRI5 dense", tols if dense_tols is None else dense_tols))
    for method, settings in methods:
        for s in settings:
            kw = dict(Integrator=0, NumberOfSubSteps=s) if method == "RK4" else \
                dict(Integrator=1, AbsoluteTolerance=s, RelativeTolerance=s)
            if method == "DOPRI5 dense":
                kw["MaximumStepSize"] = fl["T"]
            fv = fvbench.make_filter(field, fl["centre"], fl["radius"], dt, fl["steps"], sides,
                                     fl["exact_field"], **kw)
            res = fvbench.run_filter(fv, repeat)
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
    SEED_VERTICES[name] = nverts
    if fl["peer"]:
        tracer_rows(name, fl, field, res["seed"][res["t"] == 0.0], dt, rk4_sub, tols, rows, curves)
    report.say("### %s" % fl.get("title", fl["label"]))
    report.say()
    report.say("%d seed vertices, %d layers of dt = %.4g, T = %.4g%s." % (
        nverts, fl["steps"], dt, fl["T"],
        "; the closed form evaluated, not sampled (UseAnalyticField)" if fl["exact_field"]
        else "; image data %s" % (field.GetDimensions(),)))
    report.say()
    report.table(("tool", "setting", "time (s)", "velocity evaluations", "max error", "RMS error",
                  "volume error", "path error"), [r + ("",) * (8 - len(r)) for r in rows])
    # Exact-answer checks: the tightest DOPRI5 meets the flow map; DOPRI5
    # by dense output stays within 1000 x its tolerance (global error).
    for cname in ("FlowVolume DOPRI5", "FlowVolume DOPRI5 dense"):
        if cname in curves and (cname.endswith("dense") or fl["exact_field"]):
            worst = max(p[2] / (p[3] * max(1.0, diagonal(field))) for p in curves[cname])
            report.check("%s: %s error within 1000 x the tolerance (worst ratio %.3g)" % (
                name, cname, worst), worst < 1000.0)
    tight = curves["FlowVolume DOPRI5"][-1][2]
    scale = fl["radius"]
    report.check("%s: DOPRI5 at tol %.0e within 1e-4 of the seed radius of the exact flow map "
                 "(%.1e)" % (name, tols[-1], tight),
                 tight < 1e-4 * scale + 10 * reference.errors.get(name, 0.0))
    rk = [c[2] for c in curves["FlowVolume RK4"]]
    report.check("%s: RK4 error falls with more sub-steps (%s)" % (
        name, ", ".join("%.1e" % e for e in rk)), rk[-1] < rk[0])
    return curves


def dense_layers(report, reference, flows, results, smoke):
    """The rotation again in many thin layers (dt = T / 1000): DOPRI5 landing
    on every layer against DOPRI5 by dense output, RK4 and the tracer (whose
    work does not depend on the layers)."""
    fl = dict(flows["rotation"], steps=100 if smoke else 1000, kind="rotation",
              title="solid-body rotation, one turn in %d thin layers (dense layers)" % (
                  100 if smoke else 1000))
    tols = [1e-4, 1e-8] if smoke else [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10]
    curves = flow(report, reference, "dense layers", fl, [1, 2], tols if smoke else tols[1::2],
                  16, dense_tols=tols, repeat=1 if smoke else 2)
    few = results.get("rotation", {}).get("FlowVolume DOPRI5 dense")
    many = curves["FlowVolume DOPRI5 dense"]
    nv = SEED_VERTICES["dense layers"]
    r = []
    if few:
        # Evaluations per seed vertex: the 16-layer run has another seed.
        n16 = SEED_VERTICES["rotation"]
        n1000 = nv
        pairs = [(f, m) for m in many for f in few if f[3] == m[3]]
        r = [m[1] / n1000 / (f[1] / n16) for f, m in pairs]
    if few and r:
        report.say("- dense layers: DOPRI5 by dense output takes %.2f to %.2f times the velocity "
                   "evaluations per seed vertex of the 16-layer run at the same tolerance (%s)" % (
                       min(r), max(r), ", ".join("%.0e: %.3g" % (m[3], q) for (f, m), q in
                                                 zip(pairs, r))))
        report.summary.append("- dense layers (rotation, 1000 layers): DOPRI5 by dense output "
                              "takes %.2f to %.2f times the evaluations per vertex of 16 layers "
                              "at the same tolerance" % (min(r), max(r)))
    land = curves["FlowVolume DOPRI5"]
    report.say("- dense layers: DOPRI5 landing on every layer: %s evaluations per seed vertex "
               "(at least 6 x %d); by dense output %s" % (
                   ", ".join("%.0f" % (p[1] / nv) for p in land), fl["steps"],
                   ", ".join("%.0f" % (p[1] / nv) for p in many)))
    report.say()
    return curves


def diagonal(field):
    """The length the filter scales AbsoluteTolerance by: the field's
    bounding-box diagonal."""
    b = field.GetBounds()
    return math.sqrt(sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3)))


def tracer_rows(name, fl, field, seeds, dt, rk4_sub, tols, rows, curves):
    """vtkStreamTracer RK4 and RK45 from the seed vertices: rows of the table
    and curves (position at time, and path error) added."""
    speeds = np.linalg.norm(wp_flows.field_velocity(fl.get("kind", name), seeds), axis=1)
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
            dp = fvexact.path_distance(fl["phi"], lambda y: wp_flows.field_velocity(fl.get("kind", name), y), x0, x, it)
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
        cols = min(3, len(results))
        rows = (len(results) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.8 * rows), squeeze=False)
        for ax in axes.flat[len(results):]:
            ax.set_visible(False)
        for ax, (name, curves) in zip(axes.flat, results.items()):
            for cname, pts in curves.items():
                style = "^-" if "dense" in cname else \
                    "o-" if "Flow" in cname else (":" if "path" in cname else "s--")
                ax.loglog([p[idx] for p in pts], [p[2] for p in pts], style,
                          label=cname, markersize=4)
            ax.set_title(name, fontsize=9)
            ax.set_xlabel(xaxis, fontsize=8)
            ax.set_ylabel("max vertex error", fontsize=8)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
        report.figure(fig, fname)


def ratio_line(name, curves, mine="FlowVolume DOPRI5", idx=0, what="time"):
    """Time (idx 0; 1: evaluations) of the filter's `mine` curve against the
    tracer at equal error: for each tracer point, the filter's interpolated
    (log-log) at the same error."""
    ours = sorted(curves[mine], key=lambda p: -p[2])
    parts = []
    for peer in ("vtkStreamTracer RK4", "vtkStreamTracer RK45", "vtkStreamTracer RK4 (path)",
                 "vtkStreamTracer RK45 (path)"):
        for p in curves[peer]:
            e = p[2]
            le = [math.log10(q[2]) for q in ours]
            if not (min(le) <= math.log10(e) <= max(le)):
                continue
            lt = np.interp(-math.log10(e), [-v for v in le], [math.log10(q[idx]) for q in ours])
            parts.append((e, p[idx] / 10 ** lt, "path" in peer, peer))
    out = []
    label = "" if mine == "FlowVolume DOPRI5" else " (%s)" % mine[len("FlowVolume "):]
    for path, kind in ((False, "position at time"), (True, "path")):
        r = [q[1] for q in parts if q[2] == path]
        r45 = [q[1] for q in parts if q[2] == path and "RK45" in q[3]]
        if not r:
            out.append("- %s%s, %s error: no overlap of error ranges with vtkStreamTracer" % (
                name, label, kind))
        else:
            out.append("- %s%s, %s error: at equal max error vtkStreamTracer takes %.2g to %.2g times "
                       "the filter's %s (median %.2g, %d tracer settings%s; the filter builds the "
                       "whole flow volume)" % (
                           name, label, kind, min(r), max(r), what, statistics.median(r), len(r),
                           "; RK45 alone %.2g to %.2g" % (min(r45), max(r45)) if r45 else ""))
    return "\n".join(out)


def splice(path, report):
    """Put section 1 of `report` (and its summary lines) into the report at
    path in place of its section 1, leaving the other sections as they are."""
    with open(path, encoding="utf-8") as f:
        old = f.read().split("\n")
    start = old.index("## 1. Advection work-precision")
    end = next(i for i in range(start + 1, len(old)) if old[i].startswith("## 2."))
    lines = old[:start] + report.lines + old[end:]
    # The summary: section 1's lines (those naming vtkStreamTracer or dense
    # layers) replaced by the new ones.
    s0 = lines.index("## Summary")
    s1 = lines.index("## 1. Advection work-precision")
    keep = [l for l in lines[s0 + 2:s1]
            if l and "vtkStreamTracer" not in l and not l.startswith("- dense layers")]
    at = next((i for i, l in enumerate(keep) if l.startswith("- refinement")), 0)
    summary = keep[:at] + report.summary + keep[at:]
    lines[s0:s1] = ["## Summary", ""] + summary + [""]
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    # Section 1 alone: python3 wp_advection.py [--smoke] [--splice docs/work-precision.md]
    import argparse
    import os
    import sys
    import time

    import wp_report
    ap = argparse.ArgumentParser()
    ap.add_argument("--smoke", action="store_true")
    ap.add_argument("--splice", help="the report whose section 1 (and summary lines) to replace")
    args = ap.parse_args()
    out = os.path.dirname(os.path.abspath(args.splice)) if args.splice else \
        os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs")
    rep = wp_report.Report(out)
    start = time.perf_counter()
    run(rep, args.smoke, wp_flows.Reference(h=4e-3 if args.smoke else 1e-3))
    rep.say("Section 1 regenerated alone (`python3 Benchmarks/wp_advection.py --splice "
            "docs/work-precision.md`) on %s, %s; load average before %s; %.0f s." % (
                fvbench.machine(), time.strftime("%Y-%m-%d"),
                " ".join("%.2f" % v for v in os.getloadavg()), time.perf_counter() - start))
    rep.say()
    if args.splice:
        splice(args.splice, rep)
    failed = rep.failed()
    print("%d checks, %d failed" % (len(rep.checks), len(failed)))
    for w in failed:
        print("FAILED:", w)
    sys.exit(1 if failed else 0)
