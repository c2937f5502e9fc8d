"""vtkFlowVolumeMapper benchmark: frame time and error against an exact ray
integral, for each composite mode and for VTK's
vtkOpenGLProjectedTetrahedraMapper on the same tets, same 800x600 window,
same run, at about 1e4, 1e5 and 1e6 tets.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a python3 Benchmarks/bench_mapper.py [--quick]

Frame time: the median of several renders, the camera turned between them
(so the peer re-sorts and re-classifies, and ours re-classifies on the GPU).
Error: 8-bit RGB levels against vtkFlowVolumeRayIntegrator (double
precision), parallel projection, max and mean over pixels away from the
silhouette. The peer runs on VTK's best SMP backend of the two (STDThread).
"""
import argparse
import os
import sys
import time

from vtkmodules.vtkCommonCore import vtkSMPTools

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fvbench  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--quick", action="store_true")
args = parser.parse_args()
W, H = (320, 240) if args.quick else (800, 600)
TAU = 6.0
COLOR = (1.0, 0.6, 0.2)


def tets_of(target):
    """A flow volume of solid-body rotation with about `target` tets."""
    return fvbench.rotation_volume(target)


def pixels(rw):
    return fvbench.pixel_data(rw, W, H)


def error(px, ref, depth):
    worst, total, n = 0, 0, 0
    for j in range(1, H - 1):
        for i in range(1, W - 1):
            p = j * W + i
            inside = [depth.GetValue(q) > 0 for q in (p - 1, p + 1, p - W, p + W)]
            if any(inside) and not all(inside):
                continue
            for k in range(3):
                d = abs(px.GetValue(3 * p + k) - ref.GetValue(3 * p + k))
                worst = max(worst, d)
                total += d
            n += 1
    return worst, total / max(1, 3 * n)


def frame_time(rw, ren, frames):
    return fvbench.frame_time(rw, ren, lambda: pixels(rw).GetValue(0), frames)


print("# vtkFlowVolumeMapper benchmark (%dx%d)" % (W, H))
print("machine: %s, Mesa llvmpipe under Xvfb" % fvbench.machine())
start = time.perf_counter()
sizes = [1e4, 1e5] if args.quick else [1e4, 1e5, 1e6]
print("\n| tets | renderer | frame (s) | tets/s | max error | mean error |")
print("|---|---|---|---|---|---|")
summary = []
for target in sizes:
    grid = tets_of(target)
    n = grid.GetNumberOfCells()
    rw, ren, mapper, vol = fvbench.offscreen_render(grid, W, H)
    cam = ren.GetActiveCamera()
    cam.ParallelProjectionOn()
    cam.SetPosition(0.3, -3.0, 2.0)
    cam.SetFocalPoint(0, 0, 0)
    cam.SetViewUp(0, 0, 1)
    mapper.SetTau(TAU)
    mapper.SetSmokeColor(*COLOR)
    ren.ResetCamera()
    rw.Render()
    depth, ref = fvbench.exact_smoke(grid, ren, TAU, COLOR)
    frames = 5 if n < 5e5 else 3
    rows = {}
    for mode, name in ((2, "Exact"), (1, "ExpTexture"), (0, "LinearAlpha")):
        mapper.SetCompositeMode(mode)
        rw.Render()
        e = error(pixels(rw), ref, depth) if n <= 2e5 or not args.quick else (float("nan"),) * 2
        t = frame_time(rw, ren, frames)
        rows[name] = t
        print("| %d | vtkFlowVolumeMapper %s | %.4f | %.3g | %d/255 | %.3f/255 |" % (n, name, t, n / t, e[0], e[1]))
    # The peer: same tets, constant scalar, opacity per unit length TAU.
    ren.RemoveVolume(vol)
    ren.AddVolume(fvbench.peer_volume(grid, TAU, COLOR))
    best = None
    for backend in ("Sequential", "STDThread"):
        vtkSMPTools.SetBackend(backend)
        rw.Render()
        t = frame_time(rw, ren, 2 if n > 5e5 else frames)
        best = t if best is None else min(best, t)
        e = error(pixels(rw), ref, depth) if backend == "STDThread" else None
        print("| %d | vtkOpenGLProjectedTetrahedraMapper (%s) | %.4f | %.3g | %s | %s |" % (
            n, backend, t, n / t, "%d/255" % e[0] if e else "", "%.3f/255" % e[1] if e else ""))
    vtkSMPTools.SetBackend("Sequential")
    summary.append((n, best / rows["Exact"]))
    rw.Finalize()
print()
for n, r in summary:
    print("%d tets: Exact mode %.1fx faster than vtkOpenGLProjectedTetrahedraMapper's best" % (n, r))
print("wall time of the benchmark: %.1f s" % (time.perf_counter() - start))
