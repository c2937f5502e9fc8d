"""The user guide's before/after picture of a first Apply on real data: the
office air flow (pyvista/vtk-data's office.binary.vtk) with the earlier
defaults (Time Step 0.05, 20 steps, tau 1, the seed where it was asked for)
and with today's (every setting at its default).

    pvbatch docs/make_defaults_images.py --plugin <FlowVolumes.so> [--data <folder>]

writes docs/images/defaults-before.png, docs/images/defaults-after.png and the two
side by side, docs/images/defaults-before-after.png (needs PIL).
"""
import argparse
import os

from paraview.simple import *
from paraview import servermanager

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", default=os.path.join(here, "..", "..", "shared", "data"))
args = parser.parse_args()
LoadPlugin(args.plugin, ns=globals())

office = LegacyVTKReader(FileNames=[os.path.join(args.data, "office", "office.binary.vtk")])
office.UpdatePipeline()


def shoot(name, fv, tau=None):
    view = CreateView("RenderView")
    view.ViewSize = [640, 480]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.08, 0.09, 0.12]
    outline = Show(office, view)
    outline.SetRepresentationType("Outline")
    smoke = Show(fv, view)
    if tau is not None:
        smoke.Tau = tau
    Show(OutputPort(fv, 1), view)
    view.CameraPosition = [-3.0, -6.0, 5.0]
    view.CameraFocalPoint = [2.25, 2.0, 1.2]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera(False)
    out = os.path.join(here, "images", name)
    SaveScreenshot(out, view, ImageResolution=[640, 480])
    d = servermanager.Fetch(fv)
    a = d.GetFieldData().GetArray("TimeStepUsed")
    print(name, d.GetNumberOfCells(), "tets, dt", a.GetTuple1(0) if a else "?")


before = FlowVolume(Input=office, TimeStep=0.05, NumberOfSteps=20, MoveSeedIntoFlow=0)
shoot("defaults-before.png", before, tau=1.0)
after = FlowVolume(Input=office)
shoot("defaults-after.png", after)

# Side by side for the README and the user guide.
from PIL import Image  # noqa: E402

left, right = (Image.open(os.path.join(here, "images", n)) for n in
               ("defaults-before.png", "defaults-after.png"))
both = Image.new("RGB", (left.width + right.width + 8, left.height), (255, 255, 255))
both.paste(left, (0, 0))
both.paste(right, (left.width + 8, 0))
both.save(os.path.join(here, "images", "defaults-before-after.png"))
