"""The projected-tetrahedra peer's optical depth, checked on scenes whose
answer is known: is vtkOpenGLProjectedTetrahedraMapper set up (fvbench.
peer_volume) to draw the same optical depth per unit length tau as the smoke?

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \\
        Benchmarks/peer_convention.py [--quick] [--check]

Scenes (parallel projection, black background, smoke colour (1, 0.6, 0.2)):
  - slab: a box of thickness L = 0.25 cut into 6 tets, seen 7 degrees off
    its normal, so every ray through both large faces crosses L / cos(7 deg)
    of smoke: the closed form is C (1 - exp(-tau L / cos(7 deg))) per pixel (rounded
    to 8 bits);
    the pixels whose ray does (not those through a side face);
  - tet: one tetrahedron, every pixel of the window;
  - rotation: the flow volume of the work-precision report (section 4),
    about 10^4 tets, every pixel of the window.
For each tau, the mean pixel (over the pixels and the three channels, 8-bit
levels) of the closed form (slab), of the exact ray integral
(vtkFlowVolumeRayIntegrator, double precision), of vtkFlowVolumeMapper
(Exact), of the peer set up as before (scalar opacity 1 - exp(-tau) over
unit distance 1: fvbench.peer_volume(legacy=True)) and of the peer set up by
its own convention (scalar opacity 1 over unit distance 1 / tau), and the
mean and max |pixel - exact ray integral|. The peer is measured on its
second frame: the first frame of a fresh vtkOpenGLProjectedTetrahedraMapper
misses its first batch of tets (VisibilitySort's 1000 cells: the vertex
attributes are bound only once the index buffer has been filled), which the
column "first frame" shows. --check: exit 1 unless the peer
(its convention) is within 1 level of the ray integral on average on every
scene and tau, and unless the set-up used before is more than 5 levels off
at tau >= 8 (so the scenes tell the two apart): a figure checked against an
independent answer, not a time.
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fvbench  # noqa: E402
import wp_rendering  # noqa: E402

COLOR = (1.0, 0.6, 0.2)
L = 0.25
TILT = 7.0


def slab():
    """The box [-0.5, 0.5]^2 x [0, L], 6 tets around its diagonal."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkUnstructuredGrid
    pts = vtkPoints()
    for k in range(2):
        for j in range(2):
            for i in range(2):
                pts.InsertNextPoint(i - 0.5, j - 0.5, k * L)
    g = vtkUnstructuredGrid()
    g.SetPoints(pts)
    # Kuhn's 6 tets of the cube, each around the diagonal 0-7.
    for t in ((0, 1, 3, 7), (0, 1, 5, 7), (0, 2, 3, 7), (0, 2, 6, 7), (0, 4, 5, 7), (0, 4, 6, 7)):
        g.InsertNextCell(VTK_TETRA, 4, t)
    return g


def tet():
    """One tetrahedron of edge about 1."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkUnstructuredGrid
    pts = vtkPoints()
    for p in ((0.0, 0.0, 0.0), (1.0, 0.1, 0.0), (0.4, 0.9, 0.1), (0.45, 0.35, 0.8)):
        pts.InsertNextPoint(*p)
    g = vtkUnstructuredGrid()
    g.SetPoints(pts)
    g.InsertNextCell(VTK_TETRA, 4, (0, 1, 2, 3))
    return g


def place_camera(ren, name):
    cam = ren.GetActiveCamera()
    cam.ParallelProjectionOn()
    if name == "slab":
        a = math.radians(TILT)
        cam.SetFocalPoint(0, 0, L / 2)
        cam.SetPosition(3 * math.sin(a), 0, L / 2 + 3 * math.cos(a))
        cam.SetViewUp(0, 1, 0)
    elif name == "tet":
        cam.SetFocalPoint(0.45, 0.35, 0.2)
        cam.SetPosition(0.45 + 0.6, 0.35 - 2.0, 0.2 + 1.5)
        cam.SetViewUp(0, 0, 1)
    else:
        cam.SetPosition(0.3, -3.0, 2.0)
        cam.SetFocalPoint(0, 0, 0)
        cam.SetViewUp(0, 0, 1)
    ren.ResetCamera()


def measure(name, grid, taus, w, h):
    """Rows (scene, tau, means..., errors...) of one scene."""
    rows, worst, sensitive = [], 0.0, True
    rw, ren, mapper, vol = fvbench.offscreen_render(grid, w, h)
    mapper.SetSmokeColor(*COLOR)
    place_camera(ren, name)
    for tau in taus:
        mapper.SetTau(tau)
        ren.RemoveAllViewProps()
        ren.AddVolume(vol)
        rw.Render()
        ref, _, core = wp_rendering.reference_image(grid, ren, tau, COLOR, w, h)
        region = np.ones((h, w), bool)
        if name == "slab":
            # The rays that cross the whole thickness (not a side face):
            # optical depth tau L / cos(tilt) by the ray integral.
            depth, _ = fvbench.exact_smoke(grid, ren, tau, COLOR)
            g = wp_rendering.vtk_to_numpy(depth).reshape(h, w)
            region = core & (np.abs(g - tau * L / math.cos(math.radians(TILT))) < 1e-6 * tau)
        images = {"mapper": wp_rendering.pixels(rw, w, h)}
        for label, legacy in (("legacy", True), ("peer", False)):
            ren.RemoveAllViewProps()
            ren.AddVolume(fvbench.peer_volume(grid, tau, COLOR, legacy=legacy))
            rw.Render()
            images[label + " first"] = wp_rendering.pixels(rw, w, h)
            rw.Render()  # the first frame of a fresh peer misses its first batch of tets
            images[label] = wp_rendering.pixels(rw, w, h)
        opacity = 1 - math.exp(-tau * L / math.cos(math.radians(TILT)))
        closed = "%.1f" % np.mean([round(255 * c * opacity) for c in COLOR]) if name == "slab" else ""
        err = np.abs(images["peer"] - ref)[region]
        lerr = np.abs(images["legacy"] - ref)[region]
        worst = max(worst, abs(images["peer"][region].mean() - ref[region].mean()))
        if tau >= 8:
            sensitive &= abs(images["legacy"][region].mean() - ref[region].mean()) > 5
        rows.append((name, tau, int(region.sum()), closed, "%.1f" % ref[region].mean(),
                     "%.1f" % images["mapper"][region].mean(), "%.1f" % images["legacy"][region].mean(),
                     "%.1f" % images["peer"][region].mean(), "%.1f" % images["peer first"][region].mean(), "%.2f / %d" % (lerr.mean(), lerr.max()),
                     "%.2f / %d" % (err.mean(), err.max())))
    rw.Finalize()
    return rows, worst, sensitive


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="smaller windows, fewer tau")
    ap.add_argument("--check", action="store_true", help="exit 1 unless the peer matches the ray integral")
    args = ap.parse_args()
    w, h = (160, 120) if args.quick else (400, 300)
    taus = (1.0, 8.0, 25.0)
    print("# The peer's optical depth against the exact ray integral (%dx%d)" % (w, h))
    print()
    print("machine: %s; %s; Mesa llvmpipe under Xvfb" % (fvbench.machine(), fvbench.load()))
    print()
    print("| scene | tau | pixels | closed form | ray integral | vtkFlowVolumeMapper Exact | "
          "peer, opacity 1-exp(-tau) per unit 1 (before) | peer, attenuation 1 per unit 1/tau (now) | "
          "now, first frame of a fresh peer | before: mean / max error | now: mean / max error |")
    print("|" + "---|" * 11)
    worst, sensitive = 0.0, True
    scenes = [("slab", slab()), ("tet", tet())]
    scenes.append(("rotation", fvbench.rotation_volume(3e3 if args.quick else 1e4)))
    for name, grid in scenes:
        rows, wst, sens = measure(name, grid, taus, w, h)
        worst, sensitive = max(worst, wst), sensitive and sens
        for r in rows:
            print("| " + " | ".join(str(c) for c in r) + " |")
    print()
    print("largest |mean pixel of the peer - mean pixel of the ray integral|: %.2f levels" % worst)
    if args.check and worst > 1.0:
        print("FAILED: the peer's optical depth is not the smoke's")
        return 1
    if args.check and not sensitive:
        print("FAILED: the scenes do not tell the two set-ups apart (before within 5 levels at tau >= 8)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
