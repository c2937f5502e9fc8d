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


MODES = ((2, "Exact"), (1, "ExpTexture"), (0, "LinearAlpha"))


def run(report, smoke):
    """Section 4: returns the composite mode with the lowest mean error at the
    largest size ("Exact", ...)."""
    report.say("## 4. Rendering: image error against an exact ray integral, and frame time")
    report.say()
    w, h = (200, 150) if smoke else (800, 600)
    tau, color = 6.0, (1.0, 0.6, 0.2)
    report.say("A flow volume of solid-body rotation (half a turn), %dx%d, parallel projection, "
               "Mesa llvmpipe (no GPU). Error: 8-bit levels against vtkFlowVolumeRayIntegrator "
               "(double precision per pixel), over pixels not on the silhouette. Frame time: "
               "median over renders with the camera turned between them. "
               "vtkOpenGLProjectedTetrahedraMapper: same tets, constant scalar, the same opacity per "
               "unit length, STDThread." % (w, h))
    report.say()
    sizes = [3e3, 2e4] if smoke else [1e4, 1e5, 1e6]
    rows, curves = [], {}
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
        for mode, mname in MODES:
            mapper.SetCompositeMode(mode)
            rw.Render()
            e = np.abs(pixels(rw, w, h) - ref)[mask]
            t = frame_time(rw, ren, w, h, frames)
            rows.append((n, "FlowVolume " + mname, "%.4f" % t, "%d" % e.max(), "%.3f" % e.mean()))
            curves.setdefault("FlowVolume " + mname, []).append((t, max(e.max(), 0.5), e.mean(), n))
            if mname == "Exact":
                report.check("Exact compositing within 3/255 of the exact ray integral at %d tets (%d)" % (n, e.max()),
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
    report.table(("tets", "renderer", "frame (s)", "max error (/255)", "mean error (/255)"), rows)
    fig, ax = plt.subplots(figsize=(6, 3.8))
    for cname, pts in curves.items():
        ax.loglog([p[0] for p in pts], [max(p[2], 1e-3) for p in pts], "o-", label=cname)
        for p in pts:
            ax.annotate("%.0e" % p[3], (p[0], max(p[2], 1e-3)), fontsize=6)
    ax.set_xlabel("frame time (s), llvmpipe", fontsize=8)
    ax.set_ylabel("mean error (8-bit levels)", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    report.figure(fig, "wp-rendering.png")
    ex = curves["FlowVolume Exact"]
    peer = curves["vtkOpenGLProjectedTetrahedraMapper"]
    # The mode with the lowest mean error at the largest size, and its speed.
    modes = {k: v[-1] for k, v in curves.items() if k.startswith("FlowVolume")}
    best_mode = min(modes, key=lambda k: (modes[k][2], modes[k][0])).split()[-1]
    for a, b in zip(ex, peer):
        report.say("- %d tets: Exact %.1fx the peer's frame rate, mean error %.3f vs %.2f levels" % (
            a[3], b[0] / a[0], a[2], b[2]))
    a, b = ex[-1], peer[-1]
    report.note("- rendering, %d tets on llvmpipe: Exact compositing %.1fx "
                "vtkOpenGLProjectedTetrahedraMapper's frame rate at mean error %.3f vs %.2f "
                "levels (max %d vs %d)" % (a[3], b[0] / a[0], a[2], b[2], a[1], b[1]))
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

