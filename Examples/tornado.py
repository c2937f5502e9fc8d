"""The FlowVolumes main job: a flow volume of Crawfis' tornado (built in, no
downloads), written as a .vtu and rendered to PNGs.

    pvbatch Examples/tornado.py --plugin <FlowVolumes.so> --output <dir> [--small]

tornado-smoke.png is drawn by FlowVolumes' own mapper (vtkFlowVolumeMapper,
exact float compositing) through VTK's Python API inside pvbatch;
tornado.png by ParaView's stock volume representation (VTK's projected
tetrahedra, coloured by layer). The ParaView "Flow Volume" representation
comes with the ParaView integration.
"""
import argparse
import os
import sys
import time

from paraview import servermanager
from paraview.simple import *

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--plugin", required=True, help="path of the FlowVolumes plugin library")
parser.add_argument("--output", default="flowvolumes-output", help="folder for the results")
parser.add_argument("--seed", type=float, nargs=4, default=[0.4, 0.6, 0.05, 0.04],
                    help="seed centre x y z and radius")
parser.add_argument("--time", type=float, default=6.0, help="total advection time")
parser.add_argument("--small", action="store_true", help="a quick, coarse run (for the tests)")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)
LoadPlugin(args.plugin, ns=globals())

n = 32 if args.small else 64
field = AnalyticFlow(FlowType="Tornado", Dimensions=[n, n, n])
field.UpdatePipeline()

fv = FlowVolume(Input=field)
fv.SeedCenter = args.seed[:3]
fv.SeedRadius = args.seed[3]
fv.NumberOfSteps = 25 if args.small else 100
fv.TimeStep = args.time / fv.NumberOfSteps
fv.Vectors = ["POINTS", "Velocity"]
start = time.perf_counter()
fv.UpdatePipeline()
elapsed = time.perf_counter() - start

data = servermanager.Fetch(fv)
fd = data.GetFieldData()
count = lambda name: int(fd.GetArray(name).GetValue(0))
vtu = os.path.join(args.output, "tornado-flowvolume.vtu")
SaveData(vtu, proxy=fv)
print("flow volume: %d tets, %d points in %.3f s; %d velocity evaluations, %d splits, "
      "%d vertices stopped, %d inverted tets" % (
          data.GetNumberOfCells(), data.GetNumberOfPoints(), elapsed,
          count("VelocityEvaluations"), count("Splits"), count("FrozenVertices"),
          count("InvertedTets")))
print("wrote", vtu)

view = CreateView("RenderView")
view.ViewSize = [800, 600]
view.UseColorPaletteForBackground = 0
view.Background = [0.08, 0.09, 0.12]
view.OrientationAxesVisibility = 0
outline = Show(Outline(Input=field), view)
outline.DiffuseColor = [0.6, 0.6, 0.65]
smoke = Show(fv, view)
smoke.SetRepresentationType("Volume")
ColorBy(smoke, ("CELLS", "StepIndex"))
lut = GetColorTransferFunction("StepIndex")
lut.ApplyPreset("Cool to Warm", True)
pwf = GetOpacityTransferFunction("StepIndex")
steps = fv.NumberOfSteps
pwf.Points = [0.0, 0.6, 0.5, 0.0, float(steps), 0.25, 0.5, 0.0]
smoke.ScalarOpacityUnitDistance = 0.02
b = data.GetBounds()
centre = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
view.CameraFocalPoint = centre
view.CameraPosition = [centre[0] + 1.5, centre[1] - 1.3, centre[2] + 0.8]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 22
png = os.path.join(args.output, "tornado.png")
SaveScreenshot(png, view, ImageResolution=[800, 600])
print("wrote", png)

# The same flow volume as smoke, drawn by vtkFlowVolumeMapper. Its Python
# module sits in the build tree beside the plugin.
build_lib = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(args.plugin)), "..", "..", ".."))
sys.path.insert(0, os.path.join(build_lib, "python3", "dist-packages"))
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume, vtkActor, vtkPolyDataMapper, vtkWindowToImageFilter
from vtkmodules.vtkFiltersModeling import vtkOutlineFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from flowvolumes.FlowVolumesRendering import vtkFlowVolumeMapper

ren = vtkRenderer()
ren.SetBackground(0.08, 0.09, 0.12)
mapper = vtkFlowVolumeMapper()
mapper.SetInputData(data)
mapper.SetSmokeColor(1.0, 0.62, 0.25)
mapper.SetTau(25.0)
smoke_volume = vtkVolume()
smoke_volume.SetMapper(mapper)
ren.AddVolume(smoke_volume)
outline_filter = vtkOutlineFilter()
outline_filter.SetInputData(servermanager.Fetch(field))
outline_mapper = vtkPolyDataMapper()
outline_mapper.SetInputConnection(outline_filter.GetOutputPort())
outline_actor = vtkActor()
outline_actor.SetMapper(outline_mapper)
outline_actor.GetProperty().SetColor(0.6, 0.6, 0.65)
ren.AddActor(outline_actor)
rw = vtkRenderWindow()
rw.SetOffScreenRendering(1)
rw.SetSize(800, 600)
rw.AddRenderer(ren)
cam = ren.GetActiveCamera()
cam.SetFocalPoint(centre)
cam.SetPosition(centre[0] + 1.5, centre[1] - 1.3, centre[2] + 0.8)
cam.SetViewUp(0.0, 0.0, 1.0)
cam.SetViewAngle(22)
ren.ResetCameraClippingRange()
start = time.perf_counter()
rw.Render()
print("smoke: %d tets drawn in %.3f s (first frame, upload included)" % (
    mapper.GetNumberOfUploadedTets(), time.perf_counter() - start))
grab = vtkWindowToImageFilter()
grab.SetInput(rw)
grab.Update()
writer = vtkPNGWriter()
smoke_png = os.path.join(args.output, "tornado-smoke.png")
writer.SetFileName(smoke_png)
writer.SetInputConnection(grab.GetOutputPort())
writer.Write()
print("wrote", smoke_png)
