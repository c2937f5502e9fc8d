"""Section 2 of the work-precision report: refinement. The paper's midpoint
estimate against re-advected inserts, on the closed-form tornado and Hill's
vortex (integration error negligible), by the vertices' error, their distance
to the exact last surface S_N and the chordal error of S_N; then the sampled
CFD field (wp_refinement_real_data)."""
import matplotlib.pyplot as plt
import numpy as np

import fvbench
import fvexact
import wp_refinement_real_data


def surface_error(reference, c, surface, p, seed):
    """Distance of the points p of S_N (pre-image estimates seed) to the exact
    S_N: the nearest point on the grid's bilinear patches, then three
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


def exact_surface(c, out, n):
    """The exact last surface S_N: a square grid of pre-images around the seed
    in its plane (n x n), integrated by the reference to T."""
    normal = [out.GetFieldData().GetArray("SeedNormal").GetComponent(0, k) for k in range(3)]
    e1, e2 = fvexact.plane_basis(normal)
    lo, hi = -1.05 * c["radius"], 1.05 * c["radius"]
    h = (hi - lo) / (n - 1)
    u = lo + h * np.arange(n)
    uu, vv = np.meshgrid(u, u, indexing="ij")
    pre = np.asarray(c["centre"]) + uu.reshape(-1, 1) * e1 + vv.reshape(-1, 1) * e2
    images, est = fvexact.reference(c["f"], pre, np.full(len(pre), c["dt"] * c["steps"]), h=4e-3)
    c["grid error"] = est
    return e1, e2, lo, h, images.reshape(n, n, 3)


def run(report, smoke, reference):
    """Section 2 (with the sampled CFD field of wp_refinement_real_data):
    returns ({case: (curves, seed radius)}, the real-data result). Curves:
    method -> [(tets, max error, time, angle, length, surface error, chordal
    error)]."""
    report.say("## 2. Refinement: midpoint estimate against re-advection")
    report.say()
    report.say("DOPRI5 at tol 1e-10 on the closed-form field (integration error negligible), so "
               "the error left is that of the inserted vertices: the paper's estimate (a parabola "
               "through the advected edge midpoint, linear across triangles) puts them near, not "
               "on, the exact surface; Readvect integrates their pre-image on S0 from t = 0. "
               "Error: every vertex against the exact flow map of its pre-image (SeedPoint). "
               "Length 0 = the seed's longest edge; -1 = no length test.")
    report.say()
    cases = {
        "tornado": dict(field=fvbench.analytic("Tornado", (0, 1, 0, 1, 0, 1), dims=2),
                        centre=(0.4, 0.6, 0.05), radius=0.04, dt=0.06, steps=8 if smoke else 30,
                        f=fvexact.tornado,
                        label="divergent: Crawfis' tornado (the paper's Figure 4 situation)"),
        "hill": dict(field=fvbench.analytic("Hill", (-1.5, 1.5, -1.5, 1.5, -1.5, 1.5), dims=2),
                     centre=(0.3, 0.0, -0.3), radius=0.2, dt=0.1, steps=5 if smoke else 20,
                     f=fvexact.hill, label="shearing: Hill's vortex, seed across the core"),
    }
    thresholds = [(10, 0)] if smoke else [(20, -1), (10, -1), (5, -1), (2.5, -1), (0, 0), (10, 0),
                                          (5, 0), (2.5, 0)]
    grid = 41 if smoke else 161  # pre-images per axis of the exact S_N
    out = {}
    for cname, c in cases.items():
        out[cname] = case(report, smoke, reference, cname, c, thresholds, grid)
    real = wp_refinement_real_data.run(report, smoke)
    plot(report, out)
    return {cname: (curves, cases[cname]["radius"]) for cname, curves in out.items()}, real


def case(report, smoke, reference, cname, c, thresholds, grid):
    """Both midpoint methods at every threshold on one flow: its table, the
    summary line, the check; returns the curves."""
    rows, curves = [], {}
    surface = None
    for method in (0, 1):
        for angle, length in thresholds:
            fv = fvbench.make_filter(c["field"], c["centre"], c["radius"], c["dt"], c["steps"], 16,
                                     True, Integrator=1, AbsoluteTolerance=1e-10,
                                     RelativeTolerance=1e-10, Refinement=1, MaximumAngle=angle,
                                     MaximumEdgeLength=length, MidpointMethod=method,
                                     AlignSeedWithFlow=1)
            res = fvbench.run_filter(fv, 1 if smoke else 2)
            ex = reference(c["f"], res["seed"], res["t"])
            d = np.linalg.norm(res["points"] - ex, axis=1)
            # Distance of the vertices of the last surface to the exact S_N.
            if surface is None:
                surface = exact_surface(c, fv.GetOutput(), grid)
            last = res["t"] == c["dt"] * c["steps"]
            ds = surface_error(reference, c, surface, res["points"][last], res["seed"][last])
            dc = chordal_error(c, surface, res)
            mname = ("Estimate", "Readvect")[method]
            rows.append((mname, "%g" % angle, "%g" % length, len(res["tets"]), res["splits"],
                         "%.4f" % res["time"], "%.2e" % d.max(), "%.2e" % np.sqrt(np.mean(d * d)),
                         "%.2e" % ds.max(), "%.2e" % dc))
            curves.setdefault(mname, []).append((len(res["tets"]), d.max(), res["time"], angle,
                                                 length, max(ds.max(), 1e-16), dc))
    report.say("### %s" % c["label"])
    report.say()
    report.say("reference integration error estimate %.1e" % reference.errors.get(c["f"].__name__, 0.0))
    report.say()
    report.say("surface error: largest distance of a vertex of S_N to the exact S_N (the images of "
               "nearest point found on the bilinear patches of a %d^2 grid of exact pre-image "
               "images, then refined by Gauss-Newton on exact images; the Readvect rows show "
               "its floor)" % grid)
    report.say()
    report.say("exact surface grid: %d^2 pre-images, reference error estimate %.1e" % (
        grid, c.get("grid error", 0.0)))
    report.say()
    report.say("chordal error: largest distance from the midpoints of the edges of S_N to the "
               "exact S_N (on the grid's patches): how far the triangulated surface is from the "
               "curved one, what the thresholds control.")
    report.say()
    report.table(("midpoints", "max angle", "max length", "tets", "splits", "time (s)", "max error",
                  "RMS error", "surface error", "chordal error"), rows)
    e_est = max(q[5] for q in curves["Estimate"]) / c["radius"]
    e_rea = max(q[5] for q in curves["Readvect"]) / c["radius"]
    report.note("- refinement, %s: inserted vertices off the exact surface by up to %.1e R with "
                "the paper's estimate, %.1e R re-advected" % (cname, e_est, e_rea))
    if not smoke:
        est = {(q[3], q[4]): q[1] for q in curves["Estimate"]}
        rea = {(q[3], q[4]): q[1] for q in curves["Readvect"]}
        report.check("%s: re-advected inserts are at least as accurate as the estimate at the "
                     "default thresholds (%.1e vs %.1e)" % (cname, rea[(10, 0)], est[(10, 0)]),
                     rea[(10, 0)] <= est[(10, 0)] * 1.01 + 1e-9)
    return curves


def plot(report, out):
    """Distance to the exact S_N against tets, vertices and chordal, per flow."""
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    for ax, (cname, curves) in zip(axes, out.items()):
        for mname, pts in curves.items():
            ax.loglog([p[0] for p in pts], [max(p[5], 1e-16) for p in pts],
                      "o" if mname == "Estimate" else "s", label=mname + ", vertices of S_N")
            ax.loglog([p[0] for p in pts], [max(p[6], 1e-16) for p in pts],
                      "x" if mname == "Estimate" else "+", label=mname + ", chordal", markersize=8)
        ax.set_title(cname, fontsize=9)
        ax.set_xlabel("tets", fontsize=8)
        ax.set_ylabel("distance to the exact S_N", fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    report.figure(fig, "wp-refinement.png")
