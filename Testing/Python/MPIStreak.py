"""pvbatch script (serial or under mpirun) of TestMPIStreak.py: the streak
volume of the .pvd time series in <dir> played over a few frames forward,
each rank writing its share of the tets of frame f as <prefix>-<f>-<rank>.vtu
(none when empty)
and a line "RANK r FRAME f LocalSamples n StreakAction a".

    pvbatch MPIStreak.py <FlowVolumes.so> <dir> <prefix>
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403

plugin, folder, prefix = sys.argv[1:4]
LoadPlugin(plugin, ns=globals())
reader = PVDReader(FileName=os.path.join(folder, "field.pvd"))
fv = FlowVolume(Input=reader, Vectors=["POINTS", "velocity"], VolumeType="STREAK_VOLUME",
                StartTime=0.3, TimeStep=0.1, NumberOfSteps=8, SeedType="Polygon")
fv.SeedCenter = [0.0, 0.5, -0.1]  # the smoke rises across the ranks' pieces
fv.SeedNormal = [1, 0, 0]
fv.SeedRadius = 0.15
fv.AlignSeedWithFlow = 0
FRAMES = [0.3, 0.45, 0.6, 0.75, 0.9, 1.05, 1.2]
dump = ProgrammableFilter(Input=fv)
dump.Script = """
from paraview.vtk import vtkMultiProcessController as C
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
c = C.GetGlobalController()
rank = c.GetLocalProcessId() if c else 0
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
fd = out.GetFieldData()
t = out.GetInformation().Get(out.DATA_TIME_STEP())
frame = [abs(f - t) < 1e-9 for f in %r].index(True)
value = lambda n: fd.GetArray(n).GetValue(0) if fd.GetArray(n) else -1
print("RANK %%d FRAME %%d LocalSamples %%d StreakAction %%d Cells %%d" %% (rank, frame,
      value("LocalSamples"), value("StreakAction"), out.GetNumberOfCells()))
if out.GetNumberOfPoints():  # an empty share (no points object) is not written
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName("%s-%%d-%%d.vtu" %% (frame, rank))
    w.SetInputData(out)
    w.SetDataModeToBinary()
    w.Write()
""" % (FRAMES, prefix)
for t in FRAMES:
    dump.UpdatePipeline(t)
