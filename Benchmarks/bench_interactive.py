"""Interactive loop in pvpython: move the seed origin and re-render a flow
volume of about 10 k tets, as a user dragging the plane widget does.

    xvfb-run -a pvpython Benchmarks/bench_interactive.py --plugin <FlowVolumes.so> [--quick]

Prints updates per second (re-execute the filter + render with the Flow
Volume representation, 800x600); the issue's target is >= 10 updates/s on
this 2-core machine (the paper: about 1 update/s for 1 000 tets on an
Indigo 2).
"""
import argparse
import time

from paraview import servermanager
from paraview.simple import *

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--quick", action="store_true")
args = parser.parse_args()
LoadPlugin(args.plugin, ns=globals())

field = AnalyticFlow(FlowType="Tornado", Dimensions=[64, 64, 64])
field.UpdatePipeline()
fv = FlowVolume(Input=field, Vectors=["POINTS", "Velocity"], SeedCenter=[0.40, 0.60, 0.05],
                SeedRadius=0.04, TimeStep=0.06, NumberOfSteps=16)
view = CreateView("RenderView")
view.ViewSize = [800, 600]
display = Show(fv, view)
display.Tau = 20.0
view.CameraPosition = [1.9, -0.9, 1.2]
view.CameraFocalPoint = [0.55, 0.6, 0.1]
view.CameraViewUp = [0, 0, 1]
Render(view)
tets = servermanager.Fetch(fv).GetNumberOfCells()
frames = 10 if args.quick else 60
start = time.perf_counter()
for i in range(frames):
    x = 0.40 + 0.002 * (i % 20)
    fv.SeedCenter = [x, 0.60, 0.05]
    Render(view)  # updates the filter, then draws
elapsed = time.perf_counter() - start
print("interactive loop: %d updates of a %d-tet flow volume (tornado, DOPRI5, refinement) in "
      "%.2f s: %.1f updates/s (target >= 10/s)" % (frames, tets, elapsed, frames / elapsed))
