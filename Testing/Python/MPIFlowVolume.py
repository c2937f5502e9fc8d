"""pvbatch script for TestMPI.py: one flow volume, serial or on several MPI
ranks, written out for comparison.

    [mpirun -np N] pvbatch MPIFlowVolume.py <FlowVolumes.so> <case> <output prefix>
        [data folder (combustor) | extents (gap, serial)]

Cases (every field is distributed over the ranks by ParaView itself):
- tornado: the Analytic Flow source (split by extent); also renders the
  Flow Volume representation to <prefix>.png;
- combustor: the PLOT3D combustor in the data folder (the reader splits the
  curvilinear grid, with overlapping layers);
- tetra: tetrahedra made on the first rank, spread over the ranks by
  RedistributeDataSet (each cell on one rank);
- gap: an ABC flow whose last rank's piece is dropped (with 3 ranks), so that
  rank holds nothing; the seed is centred on the boundary plane between the
  first two pieces. Serially, the extents (6 ints per piece, as the parallel
  run printed them) give the same pieces as blocks of one dataset.

With FLOWVOLUMES_CONNECT=host:port set (under pvpython), the script is the
client of that pvserver instead. Each rank writes its share of the flow volume to <prefix>-<rank>.vtu; the
script prints "RESULT cells points" (summed over the ranks) and, for gap, each
rank's piece of the field.
"""
import os
import sys

from paraview.simple import *

if os.environ.get("FLOWVOLUMES_CONNECT"):
    # A client of a (parallel) pvserver: the plugin on both sides.
    host, port = os.environ["FLOWVOLUMES_CONNECT"].split(":")
    Connect(host, int(port))
    LoadPlugin(sys.argv[1], remote=True, ns=globals())
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
else:
    LoadPlugin(sys.argv[1], ns=globals())
case, prefix = sys.argv[2], sys.argv[3]
# combustor: the data folder; gap, serially: the pieces kept by the parallel
# run (6 ints each).
data = sys.argv[4] if case == "combustor" else None
ext = [int(v) for v in sys.argv[4:]] if case == "gap" else []
pieces = [ext[i:i + 6] for i in range(0, len(ext), 6)]

if case == "tornado":
    field = AnalyticFlow(FlowType="Tornado", Dimensions=[32, 32, 32])
    fv = FlowVolume(Input=field, Vectors=["POINTS", "Velocity"], SeedCenter=[0.4, 0.6, 0.45],
                    SeedRadius=0.04, TimeStep=0.06, NumberOfSteps=20)
elif case == "tetra":
    # An unstructured grid of tetrahedra (6 per cell of a 16^3 lattice of
    # [0, 1]^3, round each cell's main diagonal, interior nodes warped) made
    # on the first rank and spread over the ranks by RedistributeDataSet
    # (each cell on one rank): the walk through face neighbours on every
    # piece, and the canonical choice across pieces.
    src = ProgrammableSource()
    src.OutputDataSetType = "vtkUnstructuredGrid"
    src.Script = """
import numpy as np
from paraview.vtk import vtkMultiProcessController as C
from vtkmodules.util import numpy_support as ns
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
c = C.GetGlobalController()
if c is None or c.GetLocalProcessId() == 0:
    n = 16
    u = np.linspace(0.0, 1.0, n)
    w, v, x = np.meshgrid(u, u, u, indexing="ij")
    s = 0.03 * np.sin(np.pi * x) * np.sin(np.pi * v) * np.sin(np.pi * w)
    p = np.stack([x + s, v + 0.5 * s, w - s], axis=-1).reshape(-1, 3)
    m = n - 1
    k, j, i = np.meshgrid(np.arange(m), np.arange(m), np.arange(m), indexing="ij")
    b = (i + n * (j + n * k)).ravel()
    h = np.stack([b, b + 1, b + 1 + n, b + n, b + n * n, b + 1 + n * n, b + 1 + n + n * n,
                  b + n + n * n], axis=1)
    t = np.concatenate([h[:, [0, q, r, 6]] for q, r in ((1, 2), (1, 5), (3, 2), (3, 7), (4, 5), (4, 7))])
    cells = vtkCellArray()
    cells.SetData(4, ns.numpy_to_vtk(t.ravel().astype(np.int64), deep=1))
    pts = vtkPoints()
    pts.SetData(ns.numpy_to_vtk(p, deep=1))
    out = self.GetOutput()
    out.SetPoints(pts)
    out.SetCells(10, cells)
    vel = np.stack([-(p[:, 1] - 0.5) + 0.2 * p[:, 2], p[:, 0] - 0.5, 0.1 * np.sin(3 * p[:, 0])], axis=1)
    a = ns.numpy_to_vtk(vel, deep=1)
    a.SetName("Velocity")
    out.GetPointData().AddArray(a)
"""
    field = RedistributeDataSet(Input=src)
    fv = FlowVolume(Input=field, Vectors=["POINTS", "Velocity"], SeedCenter=[0.75, 0.5, 0.4],
                    SeedRadius=0.08, TimeStep=0.05, NumberOfSteps=40)
elif case == "dense":
    # DOPRI5 across thin layers (MaximumStepSize above TimeStep): dense
    # output, its step kept with each particle from layer to layer.
    field = AnalyticFlow(FlowType="Tornado", Dimensions=[32, 32, 32])
    fv = FlowVolume(Input=field, Vectors=["POINTS", "Velocity"], SeedCenter=[0.4, 0.6, 0.45],
                    SeedRadius=0.04, TimeStep=0.02, NumberOfSteps=30, MaximumStepSize=0.3)
elif case == "combustor":
    d = os.path.join(data, "combustor")
    field = PLOT3DReader(FileName=os.path.join(d, "combxyz.bin"),
                         QFileName=[os.path.join(d, "combq.bin")], Functions=[200, 110])
    fv = FlowVolume(Input=field, Vectors=["POINTS", "Velocity"], SeedCenter=[3.0, 0.0, 28.0],
                    SeedRadius=0.6, TimeStep=0.0005, NumberOfSteps=40)
else:
    field = AnalyticFlow(FlowType="ABC", Dimensions=[24, 24, 24])
    keep = ProgrammableFilter(Input=field)
    if pieces:
        # Serial: the pieces the parallel run kept, as blocks (the first
        # holding a point answers, as the lowest rank does in parallel).
        keep.OutputDataSetType = "vtkMultiblockDataSet"
        keep.Script = """
from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkCommonDataModel import vtkImageData
pieces = %r
out = self.GetOutput()
out.SetNumberOfBlocks(len(pieces))
for i, e in enumerate(pieces):
    x = vtkExtractVOI()
    x.SetInputData(self.GetInput())
    x.SetVOI(*e)
    x.Update()
    b = vtkImageData()
    b.ShallowCopy(x.GetOutput())
    out.SetBlock(i, b)
""" % (pieces,)
    else:
        # Parallel: the last of 3 ranks drops its piece and holds nothing.
        keep.Script = """
from paraview.vtk import vtkMultiProcessController as C
c = C.GetGlobalController()
inp = self.GetInput()
rank, n = c.GetLocalProcessId(), c.GetNumberOfProcesses()
print("PIECE %d %s" % (rank, " ".join(str(e) for e in inp.GetExtent())), flush=True)
if n == 3 and rank == 2:
    self.GetOutput().Initialize()
else:
    self.GetOutput().ShallowCopy(inp)
"""
    field = keep
    # Centred on the boundary plane z = 7/23 between the first two pieces
    # (3 ranks split the 24^3 image at z index 7, then at y index 11).
    fv = FlowVolume(Input=field, Vectors=["POINTS", "Velocity"],
                    SeedCenter=[0.5, 0.3, 7.0 / 23.0], SeedRadius=0.12, TimeStep=0.02,
                    NumberOfSteps=30, ClampSeedToBounds=0)
fv.UpdatePipeline()

if case == "tornado":
    # The smoke through ParaView's parallel rendering (IceT on several ranks).
    view = CreateView("RenderView")
    view.ViewSize = [320, 240]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0, 0, 0]
    smoke = Show(fv, view)
    smoke.Tau = 20.0
    smoke.SmokeColor = [1.0, 0.6, 0.2]
    view.CameraPosition = [0.48, -0.2, 0.25]
    view.CameraFocalPoint = [0.48, 0.67, 0.05]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera(False)
    SaveScreenshot(prefix + ".png", view, ImageResolution=[320, 240])

# Each rank writes its own share: <prefix>-<rank>.vtu (the driver
# concatenates them in rank order).
dump = ProgrammableFilter(Input=fv)
dump.Script = """
from paraview.vtk import vtkMultiProcessController as C
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
c = C.GetGlobalController()
rank = c.GetLocalProcessId() if c else 0
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
w = vtkXMLUnstructuredGridWriter()
w.SetFileName("%s-%%d.vtu" %% rank)
w.SetInputData(out)
w.SetDataModeToBinary()
w.Write()
""" % prefix
dump.UpdatePipeline()
info = fv.GetDataInformation()
print("RESULT %d %d" % (info.GetNumberOfCells(), info.GetNumberOfPoints()))
