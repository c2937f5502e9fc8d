"""Renders the pictures of the user guide (pvbatch, under an X server):

    xvfb-run -a pvbatch docs/make_images.py --plugin <FlowVolumes.so> [--data ../shared/data]

Writes docs/images/*.png.
"""
import argparse
import os

from paraview.simple import *

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "data"))
args = parser.parse_args()
LoadPlugin(args.plugin, ns=globals())
here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "images")
os.makedirs(here, exist_ok=True)


def view():
    v = CreateView("RenderView")
    v.ViewSize = [800, 500]
    v.UseColorPaletteForBackground = 0
    v.Background = [1, 1, 1]
    v.OrientationAxesVisibility = 0
    return v


# 1. Adaptive refinement in a shearing, divergent flow (the paper's Figure 4
#    situation): wireframe of the flow volume's surfaces, coloured by layer.
lin = AnalyticFlow(FlowType="Linear", ModelBounds=[-3, 3, -3, 3, -3, 3], Dimensions=[5, 5, 5],
                   Matrix=[0.3, 1.2, 0, 0, -0.1, 0, 0, 0, 0.2])
lin.UpdatePipeline()
fv = FlowVolume(Input=lin, SeedCenter=[0.3, 0.4, 0.0], SeedRadius=0.25, NumberOfSides=16,
                TimeStep=0.1, NumberOfSteps=16, Vectors=["POINTS", "Velocity"])
v = view()
surf = ExtractSurface(Input=fv)
d = Show(surf, v)
d.SetRepresentationType("Wireframe")
ColorBy(d, ("POINTS", "StepIndex"))
d.LookupTable.ApplyPreset("Viridis (matplotlib)", True)
d.LineWidth = 1.0
v.ResetCamera()
v.CameraPosition = [0.6, -3.5, 3.0]
v.CameraFocalPoint = [1.2, 0.9, 0.1]
v.CameraViewUp = [0, 0, 1]
v.ResetCamera(False)
SaveScreenshot(os.path.join(here, "refinement-wireframe.png"), v, ImageResolution=[800, 500])
Delete(d)

# 2. Compressible flow: the same volume coloured by DensityScale
#    (pre-image volume / volume), what compressible opacity will use.
d = Show(fv, v)
ColorBy(d, ("CELLS", "DensityScale"))
d.LookupTable.ApplyPreset("Inferno (matplotlib)", True)
d.SetScalarBarVisibility(v, True)
SaveScreenshot(os.path.join(here, "density-scale.png"), v, ImageResolution=[800, 500])

# 3. disk_out_ref (real data, when present): surfaces of the flow volume
#    from a seed above the rotating disk, in the reactor's outline.
exo = os.path.join(args.data, "disk_out_ref", "disk_out_ref.ex2")
if os.path.exists(exo):
    r = ExodusIIReader(FileName=[exo])
    r.PointVariables = ["V"]
    r.UpdatePipeline()
    fv2 = FlowVolume(Input=r, SeedCenter=[0, 0, 3], SeedRadius=0.5, TimeStep=0.02,
                     NumberOfSteps=60, Vectors=["POINTS", "V"])
    v2 = view()
    o = Show(Outline(Input=r), v2)
    o.DiffuseColor = [0.3, 0.3, 0.3]
    d2 = Show(fv2, v2)
    ColorBy(d2, ("CELLS", "StepIndex"))
    d2.LookupTable.ApplyPreset("Cool to Warm", True)
    d2.Opacity = 0.6
    v2.CameraPosition = [17, -17, 10]
    v2.CameraFocalPoint = [0, 0, 2]
    v2.CameraViewUp = [0, 0, 1]
    SaveScreenshot(os.path.join(here, "disk-out-ref.png"), v2, ImageResolution=[800, 500])
print("images in", here)
