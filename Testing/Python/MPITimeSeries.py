"""pvbatch script (serial or under mpirun) of TestMPITimeSeries.py: the path
volume of the .pvd time series in <dir>, each rank writing its share of the
tets as <prefix>-<rank>.vtu and its traffic as a line "RANK r LocalSamples n".

    pvbatch MPITimeSeries.py <FlowVolumes.so> <dir> <prefix> [<series .pvd in dir>]
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403

plugin, folder, prefix = sys.argv[1:4]
series = sys.argv[4] if len(sys.argv) > 4 else "field.pvd"
LoadPlugin(plugin, ns=globals())
reader = PVDReader(FileName=os.path.join(folder, series))
fv = FlowVolume(Input=reader, Vectors=["POINTS", "velocity"], VolumeType="PATH_VOLUME",
                StartTime=0.7, TimeStep=0.1, NumberOfSteps=12, SeedType="Polygon")
fv.SeedCenter = [0.0, 0.5, 0.0]
fv.SeedNormal = [1, 0, 0]
fv.SeedRadius = 0.15
fv.AlignSeedWithFlow = 0
dump = ProgrammableFilter(Input=fv)
dump.Script = """
from paraview.vtk import vtkMultiProcessController as C
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
c = C.GetGlobalController()
rank = c.GetLocalProcessId() if c else 0
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
fd = out.GetFieldData()
local = fd.GetArray("LocalSamples")
print("RANK %%d LocalSamples %%d TimeStepsRead %%d Cells %%d" %% (rank,
      local.GetValue(0) if local else -1, fd.GetArray("TimeStepsRead").GetValue(0)
      if fd.GetArray("TimeStepsRead") else -1, out.GetNumberOfCells()))
w = vtkXMLUnstructuredGridWriter()
w.SetFileName("%s-%%d.vtu" %% rank)
w.SetInputData(out)
w.SetDataModeToBinary()
w.Write()
""" % prefix
dump.UpdatePipeline(0.0)
