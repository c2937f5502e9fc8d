"""Interactive loop in pvpython: move the seed origin and re-render a flow
volume, as a user dragging the plane widget does, with the Flow Volume
representation and, in the same run on the same filter output, ParaView's
own Volume representation (vtkProjectedTetrahedraMapper, "Projected tetra")
as the peer.

    xvfb-run -a pvpython Benchmarks/bench_interactive.py --plugin <FlowVolumes.so> [--quick]
        [--rounds N] [--steps 16 64] [--screenshots DIR]

Each update re-executes the filter and renders (800x600). The two
representations are timed in alternating rounds of the same seed moves;
prints updates per second per representation and the ratio of each round,
min / median / max over the rounds, with the machine and its load. The peer
draws the same smoke: a constant colour, its scalar opacity 1 (an
attenuation) over ScalarOpacityUnitDistance 1 / tau, so its optical depth
per unit length is the Flow Volume representation's tau (see
Benchmarks/fvbench.py peer_volume for the peer's convention). The paper: about
1 update/s for 1 000 tets on an Indigo 2.
"""
import argparse
import os
import platform
import statistics
import time

from paraview import servermanager
from paraview.simple import *

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--quick", action="store_true")
parser.add_argument("--rounds", type=int, default=0, help="default 3, 1 with --quick")
parser.add_argument("--steps", type=int, nargs="+", default=None,
                    help="NumberOfSteps of the flow volumes (default 16 64, 16 with --quick)")
parser.add_argument("--screenshots", default="",
                    help="a folder: save both representations' last frames there, to compare")
args = parser.parse_args()
LoadPlugin(args.plugin, ns=globals())
ROUNDS = args.rounds or (1 if args.quick else 3)
FRAMES = 10 if args.quick else 40
TAU = 20.0


def machine():
    cpu = platform.machine()
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    return "%s, %d cores, %s" % (cpu, os.cpu_count(), platform.platform(terse=True))


def spread(v, fmt="%.1f"):
    return " / ".join(fmt % x for x in (min(v), statistics.median(v), max(v)))


def loop(fv, view):
    """Updates per second of FRAMES seed moves, each a filter run and a render."""
    start = time.perf_counter()
    for i in range(FRAMES):
        fv.SeedCenter = [0.40 + 0.002 * (i % 20), 0.60, 0.05]
        Render(view)  # updates the filter, then draws
    return FRAMES / (time.perf_counter() - start)


print("# Interactive updates: Flow Volume representation against ParaView's Volume representation")
print("machine: %s; Mesa llvmpipe under Xvfb; load average %.2f %.2f %.2f at the start" % (
    (machine(),) + os.getloadavg()))
print("%d rounds of %d updates each, alternating, 800x600, tau %g" % (ROUNDS, FRAMES, TAU))
print()
print("| tets | Flow Volume (updates/s) | Volume, projected tetra (updates/s) | "
      "ratio Flow Volume / Volume | load after |")
print("|---|---|---|---|---|")
field = AnalyticFlow(FlowType="Tornado", Dimensions=[64, 64, 64])
field.UpdatePipeline()
summary = []
for steps in args.steps or ([16] if args.quick else [16, 64]):
    fv = FlowVolume(Input=field, Vectors=["POINTS", "Velocity"], SeedCenter=[0.40, 0.60, 0.05],
                    SeedRadius=0.04, TimeStep=0.06, NumberOfSteps=steps)
    view = CreateView("RenderView")
    view.ViewSize = [800, 600]
    view.OrientationAxesVisibility = 0
    display = Show(fv, view)
    display.Tau = TAU
    view.CameraPosition = [1.9, -0.9, 1.2]
    view.CameraFocalPoint = [0.55, 0.6, 0.1]
    view.CameraViewUp = [0, 0, 1]
    # The peer: the same display as ParaView's Volume representation, one
    # colour (the smoke's) and the same optical depth per unit length.
    ColorBy(display, ("POINTS", "Time"))
    lut = GetColorTransferFunction("Time")
    lut.RGBPoints = [0.0, 1.0, 0.6, 0.2, 1.0, 1.0, 0.6, 0.2]
    lut.AutomaticRescaleRangeMode = "Never"
    pwf = GetOpacityTransferFunction("Time")
    pwf.Points = [0.0, 1.0, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0]
    display.ScalarOpacityFunction = pwf
    display.ScalarOpacityUnitDistance = 1.0 / TAU
    display.SetScalarBarVisibility(view, False)
    fast, peer = [], []
    for kind in ("Flow Volume", "Volume"):  # first frames (the peer's first misses tets)
        display.SetRepresentationType(kind)
        Render(view)
        Render(view)
    tets = servermanager.Fetch(fv).GetNumberOfCells()
    for _ in range(ROUNDS):
        display.SetRepresentationType("Flow Volume")
        Render(view)
        fast.append(loop(fv, view))
        display.SetRepresentationType("Volume")
        Render(view)
        peer.append(loop(fv, view))
    if args.screenshots:
        for kind in ("Flow Volume", "Volume"):
            display.SetRepresentationType(kind)
            Render(view)
            SaveScreenshot(os.path.join(args.screenshots, "interactive-%d-%s.png" % (
                tets, kind.replace(" ", ""))), view, ImageResolution=[800, 600])
    ratio = [a / b for a, b in zip(fast, peer)]
    print("| %d | %s | %s | %s | %.2f %.2f %.2f |" % ((tets, spread(fast), spread(peer), spread(ratio, "%.2f"))
                                                   + os.getloadavg()))
    summary.append((tets, fast, peer, ratio))
    Delete(display)
    Delete(view)
    Delete(fv)
print()
for tets, fast, peer, ratio in summary:
    print("%d tets (tornado, DOPRI5, refinement): Flow Volume %s updates/s, Volume %s updates/s, "
          "ratio %s (min / median / max of %d rounds, same run)" % (
              tets, spread(fast), spread(peer), spread(ratio, "%.2f"), len(ratio)))
