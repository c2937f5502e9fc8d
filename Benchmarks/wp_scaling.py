"""Section 5 of the work-precision report: scaling. Generation and
rendering of solid-body rotation from 10^3 to 10^7 tets, each size in a fresh
process (SCALE_CODE), with the peak memory each adds."""
import os
import subprocess
import sys

import matplotlib.pyplot as plt
import numpy as np

import fvbench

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
fv.SetMaximumNumberOfTets(0); fv.SetMaximumNumberOfVertices(10 ** 8)  # no work budget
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


def run(report, smoke, render):
    """Section 5; render: whether the sizes are also rendered."""
    report.say("## 5. Scaling: generation and rendering from 10^3 to 10^7 tets")
    report.say()
    report.say("Solid-body rotation, no refinement, each size in a fresh process: generation time "
               "(best of 2) and the peak resident memory it adds (VmHWM, output and scratch); the "
               "Exact mapper at 800x600 on llvmpipe: the first frame (upload included), a frame "
               "after a camera turn (median of 3), and the peak memory the rendering adds (with "
               "llvmpipe the GPU buffers live in host memory).")
    report.say()
    sizes = [1e3, 1e4] if smoke else [1e3, 1e4, 1e5, 1e6, 3e6, 1e7]
    code = SCALE_CODE % dict(bench=os.path.dirname(os.path.abspath(__file__)))
    rows, pts = [], []
    for s in sizes:
        r = subprocess.run([sys.executable, "-c", code, str(s), "1" if render else "0"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            report.say("- %.0e tets: failed (%s)" % (s, r.stderr.strip().splitlines()[-1:] or "?"))
            continue
        n, gen, gmem, first, frame, rmem = [float(v) for v in r.stdout.split()[-6:]]
        report.say("- %d tets measured at %s" % (int(n), fvbench.load()))
        pts.append((n, gen, gmem, first, frame, rmem))
        rows.append((int(n), "%.4f" % gen, "%.3g" % (n / gen), "%.0f" % (gmem / n), "%.3f" % first,
                     "%.4f" % frame, "%.0f" % (rmem / n)))
    report.say()
    report.table(("tets", "generation (s)", "tets/s", "generation bytes/tet", "first frame (s)",
                  "frame (s)", "rendering bytes/tet"), rows)
    # Fitted exponents over named ranges of sizes (the actual counts are a
    # little under the round targets: 9870 for 10^4, ...).
    for idx, name in ((1, "generation"), (4, "frame")):
        fitted = []
        for lo, label in ((1e4, "10^4-10^7"), (1e5, "10^5-10^7"), (1e6, "10^6-10^7")):
            q = [p for p in pts if p[0] >= 0.9 * lo and p[idx] == p[idx]]
            if len(q) < 2:
                continue
            k = np.polyfit(np.log([p[0] for p in q]), np.log([p[idx] for p in q]), 1)[0]
            fitted.append("%.2f over %s (%d sizes, %d to %d tets)" % (k, label, len(q), int(q[0][0]),
                                                                     int(q[-1][0])))
        if fitted:
            report.say("- %s time ~ tets^k, least-squares fit of log time on log tets: k = %s" % (
                name, "; ".join(fitted)))
            report.note("- scaling: %s time ~ tets^k with k = %s" % (name, "; ".join(fitted)))
    report.say()
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label="generation")
    if any(p[4] == p[4] for p in pts):
        ax.loglog([p[0] for p in pts], [p[4] for p in pts], "s-", label="frame (Exact, llvmpipe)")
        ax.loglog([p[0] for p in pts], [p[3] for p in pts], "^--", label="first frame (upload)")
    ax.set_xlabel("tets", fontsize=8)
    ax.set_ylabel("seconds", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    report.figure(fig, "wp-scaling.png")

