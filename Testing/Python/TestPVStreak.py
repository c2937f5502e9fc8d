"""Streak volumes in ParaView (pvpython): a time series on disk (issue 15
items 4 and 7).

The Analytic Flow source's Unsteady Rotation is sampled at its 41 time steps
and written as VTK XML images with a .pvd index; ParaView's PVD reader reads
it back. The streak volume (Volume Type STREAK_VOLUME) played over 12
frames through ParaView's animation (the animation scene's time, a render
of the representation) must be:
 - on every frame the streak volume of the same series in memory (the
   source itself, not UseAnalyticField) bit for bit: the files hold the
   source's doubles;
 - advanced, not rebuilt (StreakAction 1 after the first frame: the reader
   re-reading steps does not count as a change), reading at most 3 steps a
   frame, none sampled outside the held steps;
 - within the time-interpolation error of the closed form (the
   UseAnalyticField streak volume of the same frame: under 2e-3, the a
   priori bound of linear interpolation in time, spacing^2 / 8 max |v_tt|
   over the oldest age, being 1.7e-3).
A frame's output is recorded by a Programmable Filter downstream, as the
view asks for it.

Arguments: the plugin, a scratch directory.
"""
import os
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager as sm
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

plugin, scratch = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, ns=globals())
os.makedirs(scratch, exist_ok=True)
failures = []


def fail(msg):
    print("FAILED:", msg)
    failures.append(msg)


def flow():
    src = AnalyticFlow(FlowType="Unsteady Rotation")
    src.ModelBounds = [-1, 1, -1, 1, -1, 1]
    src.Dimensions = [9, 9, 9]
    src.TimeInterval = [0.0, 2.0]
    src.NumberOfTimeSteps = 41
    return src


src = flow()
src.UpdatePipelineInformation()
times = list(src.TimestepValues)
with open(os.path.join(scratch, "rotation.pvd"), "w") as f:
    f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n')
    for k, t in enumerate(times):
        src.UpdatePipeline(t)
        w = vtkXMLImageDataWriter()
        w.SetFileName(os.path.join(scratch, "rotation_%02d.vti" % k))
        w.SetInputData(sm.Fetch(src))
        w.SetDataModeToBinary()
        w.Write()
        f.write('<DataSet timestep="%r" part="0" file="rotation_%02d.vti"/>\n' % (t, k))
    f.write("</Collection>\n</VTKFile>\n")

RECORD = """
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
inp = self.GetInput()
out = self.GetOutput()
out.ShallowCopy(inp)
t = inp.GetInformation().Get(inp.DATA_TIME_STEP())
fd = inp.GetFieldData()
keep = {k: fd.GetArray(k).GetValue(0) for k in ("StreakAction", "TimeStepsRead",
        "OutsideTimeSamples", "ViewTime") if fd.GetArray(k)}
if inp.GetNumberOfPoints():
    keep["points"] = vtk_to_numpy(inp.GetPoints().GetData())
    keep["age"] = vtk_to_numpy(inp.GetPointData().GetArray("Time"))
np.savez("%s-%%.6f.npz" %% t, **keep)
"""


def streak(inp, label, analytic=0):
    fv = FlowVolume(Input=inp, VolumeType="STREAK_VOLUME", StartTime=0.2, TimeStep=0.05,
                    NumberOfSteps=10, SeedType="Polygon", UseAnalyticField=analytic)
    fv.Vectors = ["POINTS", "Velocity"]
    fv.SeedCenter = [0.5, 0.0, -0.8]
    fv.SeedNormal = [0, 1, 0]
    fv.SeedRadius = 0.12
    fv.AlignSeedWithFlow = 0
    # No split by length: the rotation is rigid, every edge stays at the
    # default split length (the seed's longest edge), and whether one
    # splits is decided by round-off (none does in the series); the closed
    # form's vertices, by DOPRI5's dense output, are off by the order of the
    # tolerance, enough to split some, so its tets would not match.
    fv.MaximumEdgeLength = -1
    rec = ProgrammableFilter(Input=fv)
    rec.Script = RECORD % os.path.join(scratch, label)
    return rec


reader = PVDReader(FileName=os.path.join(scratch, "rotation.pvd"))
reader.UpdatePipelineInformation()
if list(reader.TimestepValues) != times:
    fail("the .pvd's time steps are not the source's")
recorders = {"disk": streak(reader, "disk"), "memory": streak(flow(), "memory"),
             "analytic": streak(flow(), "analytic", analytic=1)}
view = CreateRenderView()
view.ViewSize = [200, 150]
for rec in recorders.values():
    Show(rec, view)
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
frames = [0.2 + 0.04 * i for i in range(12)]
for i, t in enumerate(frames):
    scene.AnimationTime = t
    Render(view)
    got = {}
    for label in recorders:
        name = os.path.join(scratch, "%s-%.6f.npz" % (label, t))
        if not os.path.exists(name):
            fail("t %g: %s did not run at the view time" % (t, label))
            continue
        got[label] = np.load(name)
    if len(got) < 3:
        continue
    d, m, a = got["disk"], got["memory"], got["analytic"]
    action = d["StreakAction"]
    err = np.abs(d["points"] - a["points"]).max() if "points" in d else 0.0
    same = ("points" in d) == ("points" in m) and (
        "points" not in d or (np.array_equal(d["points"], m["points"]) and
                              np.array_equal(d["age"], m["age"])))
    print("t %.2f: disk %s points, action %d, read %d; = memory: %s; analytic gap %.2g" % (
        t, len(d["points"]) if "points" in d else 0, action, d["TimeStepsRead"], same, err))
    if not same:
        fail("t %g: the .pvd streak volume differs from the in-memory series" % t)
    if action != (2 if i == 0 else 1) or m["StreakAction"] != action:
        fail("t %g: StreakAction disk %s, memory %s" % (t, action, m["StreakAction"]))
    if d["TimeStepsRead"] > 3 or d["OutsideTimeSamples"] != 0:
        fail("t %g: read %s, outside %s" % (t, d["TimeStepsRead"], d["OutsideTimeSamples"]))
    if not err < 2e-3:  # the a priori bound of TestStreakVolume.py: 1.7e-3
        fail("t %g: the series is %g from the closed form" % (t, err))
if failures:
    sys.exit(1)
print("OK")
