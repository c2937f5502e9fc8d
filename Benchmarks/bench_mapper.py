"""vtkFlowVolumeMapper benchmark: frame time and error against an exact ray
integral, for each composite mode and for VTK's
vtkOpenGLProjectedTetrahedraMapper on the same tets, same 800x600 window,
same run, at about 1e4, 1e5 and 1e6 tets.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a python3 Benchmarks/bench_mapper.py [--quick]

Frame time: renders with the camera turned between them (so the peer
re-sorts and re-classifies, and ours re-classifies on the GPU), min / median
/ max. Exact and the peer (on each SMP backend, Sequential and STDThread)
are timed in alternating rounds in the same window (the others hidden); the
ratio of each round is the peer's best backend's median over Exact's
median, given as min / median / max over the rounds, with the machine and
its load. Error: 8-bit RGB levels against vtkFlowVolumeRayIntegrator
(double precision), parallel projection, max and mean over pixels away from
the silhouette. The peer is set to the smoke's optical depth by its own
convention (fvbench.peer_volume), its float framebuffer on (its default),
its error read on its second frame (its first frame misses its first batch
of tets).
"""
import argparse
import os
import statistics
import sys
import time

from vtkmodules.vtkCommonCore import vtkSMPTools

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fvbench  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--quick", action="store_true")
parser.add_argument("--rounds", type=int, default=0, help="rounds of Exact against the peer "
                    "(default 3, 1 with --quick)")
args = parser.parse_args()
ROUNDS = args.rounds or (1 if args.quick else 3)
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


def frame_times(rw, ren, frames):
    return fvbench.frame_times(rw, ren, lambda: pixels(rw).GetValue(0), frames)


def spread(v, fmt="%.4f"):
    return fvbench.spread(v, fmt)


print("# vtkFlowVolumeMapper benchmark (%dx%d)" % (W, H))
print("machine: %s, Mesa llvmpipe under Xvfb; %s at the start" % (fvbench.machine(), fvbench.load()))
start = time.perf_counter()
sizes = [1e4, 1e5] if args.quick else [1e4, 1e5, 1e6]
print("\n| tets | renderer | frame (s), min / median / max | tets/s (median) | max error | mean error |")
print("|---|---|---|---|---|---|")
summary = []
PEER = "vtkOpenGLProjectedTetrahedraMapper"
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
    measure = n <= 2e5 or not args.quick
    times, errors = {}, {}
    for mode, name in ((2, "Exact"), (1, "ExpTexture"), (0, "LinearAlpha")):
        mapper.SetCompositeMode(mode)
        rw.Render()
        errors[name] = error(pixels(rw), ref, depth) if measure else (float("nan"),) * 2
        if name != "Exact":
            times[name] = frame_times(rw, ren, frames)
    mapper.SetCompositeMode(2)
    # The peer: same tets, constant scalar, the same optical depth per unit length.
    peer = fvbench.peer_volume(grid, TAU, COLOR)
    ren.AddVolume(peer)
    vol.VisibilityOff()
    rw.Render()
    rw.Render()  # its first frame misses its first batch of tets
    errors[PEER] = error(pixels(rw), ref, depth) if measure else (float("nan"),) * 2
    backends = ("Sequential", "STDThread")
    ratios = []
    times["Exact"] = []
    for b in backends:
        times[b] = []
    for _ in range(ROUNDS):
        vol.VisibilityOn()
        peer.VisibilityOff()
        rw.Render()  # untimed: the frame after the switch
        t_ex = frame_times(rw, ren, frames)
        vol.VisibilityOff()
        peer.VisibilityOn()
        rw.Render()
        best = None
        for b in backends:
            vtkSMPTools.SetBackend(b)
            t_pe = frame_times(rw, ren, 2 if n > 5e5 else frames)
            times[b] += t_pe
            best = statistics.median(t_pe) if best is None else min(best, statistics.median(t_pe))
        vtkSMPTools.SetBackend("Sequential")
        times["Exact"] += t_ex
        ratios.append(best / statistics.median(t_ex))
    for name in ("Exact", "ExpTexture", "LinearAlpha"):
        t, e = times[name], errors[name]
        print("| %d | vtkFlowVolumeMapper %s | %s | %.3g | %d/255 | %.3f/255 |" % (
            n, name, spread(t), n / statistics.median(t), e[0], e[1]))
    for b in backends:
        t, e = times[b], errors[PEER]
        print("| %d | %s (%s) | %s | %.3g | %d/255 | %.3f/255 |" % (
            n, PEER, b, spread(t), n / statistics.median(t), e[0], e[1]))
    summary.append((n, ratios, fvbench.load()))
    rw.Finalize()
print()
for n, r, load in summary:
    print("%d tets: Exact mode %s times faster than %s's best backend (min / median / max of %d "
          "rounds, same run; %s after the size)" % (n, spread(r, "%.1f"), PEER, len(r), load))
print("wall time of the benchmark: %.1f s" % (time.perf_counter() - start))
