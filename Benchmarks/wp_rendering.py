"""Section 4 of the work-precision report: rendering. The mapper's three
composite modes and vtkOpenGLProjectedTetrahedraMapper against an exact ray
integral (vtkFlowVolumeRayIntegrator), with frame times; then the 8-bit
problem of many thin layers."""
import matplotlib.pyplot as plt
import numpy as np

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkSMPTools
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid

import fvbench


def pixels(rw, w, h):
    """The window's RGB pixels, an (h, w, 3) int array."""
    return vtk_to_numpy(fvbench.pixel_data(rw, w, h)).reshape(h, w, 3).astype(int)


def reference_image(grid, ren, tau, color, w, h):
    """The exact image of grid as ren shows it (vtkFlowVolumeRayIntegrator):
    (RGB (h, w, 3), pixels away from the silhouette, those inside the smoke)."""
    depth, ref = fvbench.exact_smoke(grid, ren, tau, color)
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
    """fvbench.frame_time, each frame read back."""
    return fvbench.frame_time(rw, ren, lambda: pixels(rw, w, h), frames)


def frame_times(rw, ren, w, h, frames):
    """fvbench.frame_times, each frame read back."""
    return fvbench.frame_times(rw, ren, lambda: pixels(rw, w, h), frames)


MODES = ((2, "Exact"), (1, "ExpTexture"), (0, "LinearAlpha"))
PEER = "vtkOpenGLProjectedTetrahedraMapper"
OLD = PEER + ", set-up before issue 16, first frame"


def run(report, smoke):
    """Section 4: returns the composite mode with the lowest mean error at the
    largest size ("Exact", ...)."""
    report.say("## 4. Rendering: image error against an exact ray integral, and frame time")
    report.say()
    w, h = (200, 150) if smoke else (800, 600)
    tau, color = 6.0, (1.0, 0.6, 0.2)
    rounds = 1 if smoke else 3
    report.say("A flow volume of solid-body rotation (half a turn), %dx%d, parallel projection, "
               "Mesa llvmpipe (no GPU). Error: 8-bit levels against vtkFlowVolumeRayIntegrator "
               "(double precision per pixel), over pixels not on the silhouette. Frame time: renders "
               "with the camera turned between them, min / median / max. %s: same tets, constant "
               "scalar, the same optical depth per unit length by its own convention (scalar opacity "
               "1, an attenuation, over ScalarOpacityUnitDistance 1/tau: see Benchmarks/fvbench.py "
               "peer_volume and Benchmarks/peer_convention.py), STDThread, float framebuffer (its "
               "default), its error measured on its second frame (its first frame misses its first "
               "batch of 1000 tets). Exact and the peer are timed in %d alternating rounds in the "
               "same window (the other hidden; one untimed frame after each switch), each round "
               "the median of 5 frames (2 for the peer at 10^6 tets, 3 for Exact); the ratio peer / "
               "Exact of each round's medians is given as min / median / max over the rounds. The "
               "rows 'set-up before issue 16' are the peer as this report set it up before (scalar "
               "opacity 1 - exp(-tau) over unit distance 1, which the peer reads as 1 - exp(-tau) "
               "per unit length instead of tau), on its first frame, as it was measured: its error "
               "only." % (w, h, PEER, rounds))
    report.say()
    sizes = [3e3, 2e4] if smoke else [1e4, 1e5, 1e6]
    rows, curves, ratios = [], {}, {}
    for target in sizes:
        grid = fvbench.rotation_volume(target)
        n = grid.GetNumberOfCells()
        rw, ren, mapper, vol = fvbench.offscreen_render(grid, w, h)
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
        errors, times = {}, {}
        for mode, mname in MODES:
            mapper.SetCompositeMode(mode)
            rw.Render()
            e = np.abs(pixels(rw, w, h) - ref)[mask]
            errors[mname] = e
            if mname != "Exact":
                times[mname] = frame_times(rw, ren, w, h, frames)
            if mname == "Exact":
                report.check("Exact compositing within 3/255 of the exact ray integral at %d tets (%d)" % (n, e.max()),
                      e.max() <= 3)
        mapper.SetCompositeMode(2)
        peer = fvbench.peer_volume(grid, tau, color)
        ren.AddVolume(peer)
        vol.VisibilityOff()
        vtkSMPTools.SetBackend("STDThread")
        old = fvbench.peer_volume(grid, tau, color, legacy=True)
        ren.AddVolume(old)
        peer.VisibilityOff()
        rw.Render()
        errors[OLD] = np.abs(pixels(rw, w, h) - ref)[mask]
        ren.RemoveVolume(old)
        peer.VisibilityOn()
        rw.Render()
        rw.Render()  # the peer's first frame misses its first batch of tets
        errors[PEER] = np.abs(pixels(rw, w, h) - ref)[mask]
        times["Exact"], times[PEER], ratio = [], [], []
        for _ in range(rounds):
            vol.VisibilityOn()
            peer.VisibilityOff()
            rw.Render()  # untimed: the frame after the switch
            t_ex = frame_times(rw, ren, w, h, frames)
            vol.VisibilityOff()
            peer.VisibilityOn()
            rw.Render()
            t_pe = frame_times(rw, ren, w, h, 2 if n > 5e5 else frames)
            times["Exact"] += t_ex
            times[PEER] += t_pe
            ratio.append(np.median(t_pe) / np.median(t_ex))
        vtkSMPTools.SetBackend("Sequential")
        ratios[n] = ratio
        for mname in [m for _, m in MODES] + [PEER, OLD]:
            e = errors[mname]
            if mname == OLD:
                rows.append((n, OLD, "", "%d" % e.max(), "%.3f" % e.mean(), ""))
                continue
            t = times[mname]
            label = mname if mname == PEER else "FlowVolume " + mname
            rows.append((n, label, fvbench.spread(t, "%.4f"), "%d" % e.max(), "%.3f" % e.mean(),
                         fvbench.spread(ratio, "%.1f") if mname == "Exact" else ""))
            curves.setdefault(label, []).append((float(np.median(t)), max(e.max(), 0.5), e.mean(), n))
        report.say("- %d tets measured at %s" % (n, fvbench.load()))
        rw.Finalize()
    report.say()
    report.table(("tets", "renderer", "frame (s), min / median / max", "max error (/255)",
                  "mean error (/255)", "peer frame / Exact frame, min / median / max"), rows)
    fig, ax = plt.subplots(figsize=(6, 3.8))
    for cname, pts in curves.items():
        ax.loglog([p[0] for p in pts], [max(p[2], 1e-3) for p in pts], "o-", label=cname)
        for p in pts:
            ax.annotate("%.0e" % p[3], (p[0], max(p[2], 1e-3)), fontsize=6)
    ax.set_xlabel("frame time (s, median), llvmpipe", fontsize=8)
    ax.set_ylabel("mean error (8-bit levels; below 1e-3 drawn at 1e-3)", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    report.figure(fig, "wp-rendering.png")
    ex = curves["FlowVolume Exact"]
    pe = curves[PEER]
    # The mode with the lowest mean error at the largest size, and its speed.
    modes = {k: v[-1] for k, v in curves.items() if k.startswith("FlowVolume")}
    best_mode = min(modes, key=lambda k: (modes[k][2], modes[k][0])).split()[-1]
    for a, b in zip(ex, pe):
        report.say("- %d tets: Exact %s x the peer's frame rate (min / median / max of %d rounds), "
                   "mean error %.3f vs %.3f levels, max %d vs %d" % (
                       a[3], fvbench.spread(ratios[a[3]], "%.1f"), rounds, a[2], b[2], a[1], b[1]))
    report.say("- the set-up before issue 16 (first frame): mean error %s levels, max %s at the "
               "three sizes: the peer drawn with 1 - exp(-tau) instead of tau per unit length" % (
                   ", ".join(r[4] for r in rows if r[1] == OLD),
                   ", ".join(r[3] for r in rows if r[1] == OLD)))
    a, b = ex[-1], pe[-1]
    report.note("- rendering, %d tets on llvmpipe, measured in the same run: Exact compositing %s x "
                "(min / median / max of %d rounds) %s's frame rate (%s at %d tets) at mean error "
                "%.3f vs %.3f levels (max %d vs %d), the peer set to the same optical depth" % (
                    a[3], fvbench.spread(ratios[a[3]], "%.1f"), rounds, PEER,
                    fvbench.spread(ratios[ex[0][3]], "%.1f"), ex[0][3], a[2], b[2], a[1], b[1]))
    report.say()
    eight_bit(report, smoke)
    return best_mode


def eight_bit(report, smoke):
    """The 8-bit problem: many thin layers of small tau."""
    report.say("### The 8-bit problem: many thin layers")
    report.say()
    report.say("A uniform flow along the view direction makes a slab of N layers of total "
               "thickness 1 (the ray crosses about 2N tets); tau = 1, so the exact answer is "
               "1 - e^-1 of the smoke colour whatever N is. Each layer adds 1/N of the optical "
               "depth: 8-bit blending rounds every contribution, the float target does not.")
    report.say()
    uni = fvbench.analytic("Uniform", (-1, 1, -1, 1, -1, 2))
    layers = [1, 10, 100] if smoke else [1, 3, 10, 30, 100, 300, 1000]
    lrows, lcurves = [], {}
    ww, hh = 64, 64
    for nl in layers:
        fv = fvbench.make_filter(uni, (0, 0, 0), 0.8, 1.0 / nl, nl, 8, SeedNormal=(1, 0, 0),
                                 AlignSeedWithFlow=1, Integrator=0, NumberOfSubSteps=1)
        fv.Update()
        g = vtkUnstructuredGrid()
        g.ShallowCopy(fv.GetOutput())
        rw, ren, mapper, vol = fvbench.offscreen_render(g, ww, hh)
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
    report.table(("layers", "tets", "Exact (float) error", "ExpTexture (8-bit) error",
                  "LinearAlpha (8-bit) error", "exact value"), lrows)
    ex_err = [p[1] for p in lcurves["Exact"]]
    report.note("- the 8-bit problem: at %d layers of small tau, 8-bit ExpTexture is off by %s "
                "levels (of %s), LinearAlpha by %s; float Exact by %s" % (
                    lrows[-1][0], lrows[-1][3], lrows[-1][5], lrows[-1][4], lrows[-1][2]))
    report.check("float compositing stays within 1 level at every layer count (%s)" % ", ".join(
        "%.2f" % e for e in ex_err), max(ex_err) <= 1.0)
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for mname, pts in lcurves.items():
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=mname + (" (float)" if mname == "Exact" else " (8-bit)"))
    ax.set_xlabel("layers along the ray", fontsize=8)
    ax.set_ylabel("mean error (8-bit levels)", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    report.figure(fig, "wp-8bit.png")

