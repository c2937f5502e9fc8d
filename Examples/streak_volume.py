"""A streak volume played by ParaView's animation: smoke released continuously
into the unsteady 3D double gyre, written as PNG frames (and an animated GIF
when ImageMagick's `convert` is installed).

    pvbatch Examples/streak_volume.py --plugin <FlowVolumes.so> --output <dir>
        [--frames N] [--gif <file.gif>] [--small]

The field is the Analytic Flow source's Double Gyre 3D (Shadden's gyre in
x-y with a second one in x-z a quarter period behind; period 10), evaluated
exactly (Use Analytic Field). The Flow Volume filter's Volume Type
STREAK_VOLUME releases the seed disk every Time Step from Start Time on; at
each animation time the output is the smoke released so far carried to that
time, and playing forward advances it frame by frame. The Flow Volume
representation draws it as smoke of one colour. Each frame's work (particle
advances, one release interval each) is printed: it stays flat once the
streak volume is full (28 releases, 7 time units of smoke; the gyre
stretches older smoke so fast that a longer life exhausts the refinement's
budgets).
"""
import argparse
import os
import shutil
import subprocess
import sys
import time

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--plugin", required=True, help="path of the FlowVolumes plugin library")
parser.add_argument("--output", default="streak-volume-output", help="folder for the frames")
parser.add_argument("--frames", type=int, default=40, help="animation frames")
parser.add_argument("--end", type=float, default=20.0, help="the last frame's time")
parser.add_argument("--gif", default="", help="also write this animated GIF (needs convert)")
parser.add_argument("--size", type=int, nargs=2, default=[640, 360], help="frame size")
parser.add_argument("--small", action="store_true", help="a quick, coarse run (for the tests)")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)
LoadPlugin(args.plugin, ns=globals())
if args.small:
    args.frames, args.size = 6, [320, 180]

gyre = AnalyticFlow(FlowType="Double Gyre 3D", Dimensions=[33, 17, 17])
gyre.ModelBounds = [0, 2, 0, 1, 0, 1]
gyre.Frequency = 2 * 3.141592653589793 / 10  # Shadden's period 10
gyre.TimeInterval = [0.0, args.end]
gyre.NumberOfTimeSteps = args.frames + 1

fv = FlowVolume(Input=gyre, VolumeType="STREAK_VOLUME", UseAnalyticField=1)
fv.Vectors = ["POINTS", "Velocity"]
fv.SeedCenter = [0.55, 0.5, 0.5]
fv.SeedNormal = [0, 1, 0]
fv.SeedRadius = 0.07
fv.AlignSeedWithFlow = 1
fv.StartTime = 0.0
fv.TimeStep = 0.25
fv.NumberOfSteps = 12 if args.small else 28  # the smoke lives 7 time units

view = CreateView("RenderView")
view.ViewSize = args.size
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.06, 0.07, 0.1]
box = Show(Outline(Input=gyre), view)
box.AmbientColor = box.DiffuseColor = [0.5, 0.55, 0.6]
smoke = Show(fv, view)
smoke.SmokeColor = [1.0, 0.62, 0.25]
smoke.Tau = 14.0
Render(view)  # the first render places the camera; then ours
view.CameraPosition = [0.85, -1.75, 1.35]  # the left gyre, where the smoke lives
view.CameraFocalPoint = [0.8, 0.5, 0.4]
view.CameraViewUp = [0, 0, 1]
view.CameraViewAngle = 30

scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
times = list(gyre.TimestepValues)
names = []
for k, t in enumerate(times):
    start = time.perf_counter()
    scene.AnimationTime = t
    Render(view)
    name = os.path.join(args.output, "streak-%03d.png" % k)
    SaveScreenshot(name, view, ImageResolution=args.size)
    names.append(name)
    info = fv.GetDataInformation()
    fd = fv.FieldData
    work = fd["FrameParticleAdvances"].GetRange()[0] if "FrameParticleAdvances" in fd.keys() else 0
    print("t = %5.2f: %7d tets, %7d particle advances, %.3f s (frame and render)" % (
        t, info.GetNumberOfCells(), work, time.perf_counter() - start))
print("wrote %d frames to %s" % (len(names), args.output))

if args.gif:
    convert = shutil.which("convert")
    if not convert:
        print("no ImageMagick convert: the GIF is skipped (apt-get install imagemagick)")
    else:
        subprocess.run([convert, "-delay", "12", "-loop", "0", "-layers", "Optimize"] + names +
                       [args.gif], check=True)
        print("wrote", args.gif)
sys.exit(0)
