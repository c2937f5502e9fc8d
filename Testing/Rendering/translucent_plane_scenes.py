"""Scenes of issue 13 item 1: the smoke with a translucent plane (opacity 0.5) crossing it, per mode,
with depth peeling off/on, peeling for volumes, FXAA, 8x multisampling, the plane as the translucent
plane of a vtkImplicitPlaneRepresentation (a widget representation), and a second translucent plane
(green, z = const) crossing the first; writes <mode>_<case>.png in the current folder. For looking
at; the comparison with the exact reference is TestFlowVolumeMapperTranslucent."""
import sys
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume, vtkActor, vtkPolyDataMapper, vtkWindowToImageFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkInteractionWidgets import vtkImplicitPlaneRepresentation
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
ps2 = vtkPlaneSource(); ps2.SetOrigin(b[0]-.1,b[2]-.1,c[2]); ps2.SetPoint1(b[1]+.1,b[2]-.1,c[2]); ps2.SetPoint2(b[0]-.1,b[3]+.1,c[2])
pm2 = vtkPolyDataMapper(); pm2.SetInputConnection(ps2.GetOutputPort()); pa2 = vtkActor(); pa2.SetMapper(pm2)
pa2.GetProperty().SetColor(0.2,1.0,0.3); pa2.GetProperty().SetOpacity(0.5)
def run(name, peel, peelvol, fxaa, ms, mode, plane=True, widget=False, second=False):
    ren = vtkRenderer(); ren.SetBackground(0.1,0.1,0.14); ren.AddVolume(vol)
    if plane and not widget: ren.AddActor(pa)
    if second: ren.AddActor(pa2)
    if widget:
        rep = vtkImplicitPlaneRepresentation(); rep.SetRenderer(ren); rep.SetPlaceFactor(1.0)
        rep.PlaceWidget([b[0]-.1,b[1]+.1,b[2]-.1,b[3]+.1,b[4]-.1,b[5]+.1])
        rep.SetOrigin(c); rep.SetNormal(0,1,0); rep.DrawOutlineOff()
        rep.GetPlaneProperty().SetColor(0.2,0.4,1.0); rep.GetPlaneProperty().SetOpacity(0.5)
        ren.AddViewProp(rep)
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
    run(mode+'_widget_plain',0,0,0,0,mode,widget=True)
    run(mode+'_widget_peelvol',1,1,0,0,mode,widget=True)
    for case, peel, peelvol in (('plain',0,0),('peel',1,0),('peelvol',1,1)):
        run(mode+'_two_'+case,peel,peelvol,0,0,mode,second=True)
