"""Scenes of issue 13 item 1: the smoke with a translucent plane (opacity 0.5) crossing it, per mode,
with depth peeling off/on, peeling for volumes, FXAA, 8x multisampling; writes <mode>_<case>.png
in the current folder. Not yet a registered test (no reference comparison yet)."""
import sys
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume, vtkActor, vtkPolyDataMapper, vtkWindowToImageFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkIOImage import vtkPNGWriter
import vtkmodules.vtkRenderingOpenGL2, vtkmodules.vtkRenderingVolumeOpenGL2
from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter
from flowvolumes.FlowVolumesRendering import vtkFlowVolumeMapper
src = vtkAnalyticFlowSource(); src.SetDimensions(32,32,32)
fv = vtkFlowVolumeFilter(); fv.SetInputConnection(src.GetOutputPort())
fv.SetSeedCenter(0.4,0.6,0.05); fv.SetSeedRadius(0.04); fv.SetTimeStep(0.06); fv.SetNumberOfSteps(40); fv.Update()
m = vtkFlowVolumeMapper(); m.SetInputConnection(fv.GetOutputPort()); m.SetSmokeColor(1,0.55,0.15); m.SetTau(12)
vol = vtkVolume(); vol.SetMapper(m)
b = fv.GetOutput().GetBounds(); c = [(b[0]+b[1])/2,(b[2]+b[3])/2,(b[4]+b[5])/2]
ps = vtkPlaneSource(); ps.SetOrigin(b[0]-.1,c[1],b[4]-.1); ps.SetPoint1(b[1]+.1,c[1],b[4]-.1); ps.SetPoint2(b[0]-.1,c[1],b[5]+.1)
pm = vtkPolyDataMapper(); pm.SetInputConnection(ps.GetOutputPort()); pa = vtkActor(); pa.SetMapper(pm)
pa.GetProperty().SetColor(0.2,0.4,1.0); pa.GetProperty().SetOpacity(0.5)
def run(name, peel, peelvol, fxaa, ms, mode, plane=True):
    ren = vtkRenderer(); ren.SetBackground(0.1,0.1,0.14); ren.AddVolume(vol)
    if plane: ren.AddActor(pa)
    ren.SetUseDepthPeeling(peel); ren.SetUseDepthPeelingForVolumes(peelvol); ren.SetUseFXAA(fxaa)
    rw = vtkRenderWindow(); rw.SetOffScreenRendering(1); rw.SetMultiSamples(ms); rw.SetSize(400,300); rw.AddRenderer(ren)
    getattr(m, 'SetCompositeModeTo'+mode)()
    cam = ren.GetActiveCamera(); cam.SetFocalPoint(0.6,0.65,0.06); cam.SetPosition(1.0,-0.2,0.7); cam.SetViewUp(0,0,1); ren.ResetCamera()
    rw.Render(); rw.Render()
    w2i = vtkWindowToImageFilter(); w2i.SetInput(rw); w2i.ReadFrontBufferOff(); w2i.Update()
    wr = vtkPNGWriter(); wr.SetFileName('%s.png'%name); wr.SetInputConnection(w2i.GetOutputPort()); wr.Write()
    m.ReleaseGraphicsResources(rw); rw.Finalize()
for mode in ['Exact','ExpTexture','LinearAlpha']:
    run(mode+'_noplane',0,0,0,0,mode,False)
    run(mode+'_plain',0,0,0,0,mode)
    run(mode+'_peel',1,0,0,0,mode)
    run(mode+'_peelvol',1,1,0,0,mode)
    run(mode+'_fxaa',0,0,1,0,mode)
    run(mode+'_ms8',0,0,0,8,mode)
