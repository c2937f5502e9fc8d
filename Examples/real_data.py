"""Flow volumes of real CFD data (VTK's test data): the PLOT3D combustor and
ParaView's disk_out_ref, shown with the Flow Volume representation.

    pvbatch Examples/real_data.py --plugin <FlowVolumes.so> --data <folder> --output <dir>

<folder> holds combustor/ and disk_out_ref/ as in pyvista/vtk-data's Data/
(this project reads them from ../shared/data by default).
"""
import argparse
import os

from paraview.simple import *

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "data"))
parser.add_argument("--output", default="flowvolumes-output")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)
LoadPlugin(args.plugin, ns=globals())


def render(name, reader, vectors, centre, radius, dt, steps, tau, camera):
    reader.UpdatePipeline()
    fv = FlowVolume(Input=reader, Vectors=vectors, SeedCenter=centre, SeedRadius=radius,
                    TimeStep=dt, NumberOfSteps=steps)
    view = CreateView("RenderView")
    view.ViewSize = [800, 600]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.08, 0.09, 0.12]
    Show(Outline(Input=reader), view)
    smoke = Show(fv, view)  # the Flow Volume representation by default
    smoke.Tau = tau
    smoke.SmokeColor = [1.0, 0.62, 0.25]
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = camera
    view.ResetCamera(False)
    png = os.path.join(args.output, name + ".png")
    SaveScreenshot(png, view, ImageResolution=[800, 600])
    data = servermanager.Fetch(fv)
    print("%s: %d tets -> %s" % (name, data.GetNumberOfCells(), png))


comb = os.path.join(args.data, "combustor")
if os.path.exists(os.path.join(comb, "combxyz.bin")):
    r = PLOT3DReader(FileName=os.path.join(comb, "combxyz.bin"),
                     QFileName=[os.path.join(comb, "combq.bin")], Functions=[200, 110])
    render("combustor", r, ["POINTS", "Velocity"], [3.0, 0.0, 28.0], 0.6, 0.0005, 40, 4.0,
           ([-6.0, -22.0, 40.0], [7.0, 0.0, 30.0], [0.0, 0.0, 1.0]))
else:
    print("combustor not found in", comb)

disk = os.path.join(args.data, "disk_out_ref", "disk_out_ref.ex2")
if os.path.exists(disk):
    r = ExodusIIReader(FileName=[disk])
    r.PointVariables = ["V"]
    render("disk_out_ref", r, ["POINTS", "V"], [0.0, 0.0, 3.0], 0.5, 0.02, 60, 3.0,
           ([17.0, -17.0, 10.0], [0.0, 0.0, 2.0], [0.0, 0.0, 1.0]))
else:
    print("disk_out_ref not found:", disk)
