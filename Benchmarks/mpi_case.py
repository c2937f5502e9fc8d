"""pvbatch script for bench_mpi.py: one distributed run, timed.

    [mpirun -np N] pvbatch mpi_case.py <FlowVolumes.so> <case> <output prefix> [data folder]

Cases: tornado (Analytic Flow, 96^3, split by extent), combustor (PLOT3D,
split by the reader). Times the field, the flow volume (best of 3 runs, the
seed moved a little each time so it re-executes) and VTK's parallel stream
tracer (vtkPStreamTracer) from as many seed points as the flow volume's seed
has vertices, integrated for the same time. Each rank writes
<prefix>-<rank>.json: its tets, traffic, the memory of its piece of the field
and of its share of the flow volume, and its peak memory; rank 0 prints the
times as "TIME name seconds".
"""
import os
import sys
import time

from paraview.simple import *

plugin, case, prefix = sys.argv[1:4]
data = sys.argv[4] if len(sys.argv) > 4 else ""
LoadPlugin(plugin, ns=globals())

vectors = ["POINTS", "Velocity"]
if case == "tornado":
    field = AnalyticFlow(FlowType="Tornado", Dimensions=[96, 96, 96])
    centre, radius, dt, steps = [0.4, 0.6, 0.45], 0.04, 0.06, 20
else:
    d = os.path.join(data, "combustor")
    field = PLOT3DReader(FileName=os.path.join(d, "combxyz.bin"),
                         QFileName=[os.path.join(d, "combq.bin")], Functions=[200, 110])
    centre, radius, dt, steps = [3.0, 0.0, 28.0], 0.6, 0.0005, 40


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


print("TIME field %.4f" % timed(field.UpdatePipeline), flush=True)
fv = FlowVolume(Input=field, Vectors=vectors, SeedCenter=centre, SeedRadius=radius,
                TimeStep=dt, NumberOfSteps=steps)
if os.environ.get("FLOWVOLUMES_BENCH_THREADS"):
    fv.NumberOfThreads = int(os.environ["FLOWVOLUMES_BENCH_THREADS"])
best = float("inf")
for k in range(3):
    fv.SeedCenter = [centre[0] + 1e-4 * k * radius, centre[1], centre[2]]
    best = min(best, timed(fv.UpdatePipeline))
print("TIME flowvolume %.4f" % best, flush=True)

tracer = StreamTracer(Input=field, SeedType="Point Cloud")
tracer.Vectors = vectors
tracer.SeedType.Center = centre
tracer.SeedType.Radius = radius
tracer.SeedType.NumberOfPoints = 2 + 24 * 4  # about the flow volume seed's vertices
tracer.IntegrationDirection = "FORWARD"
tracer.IntegratorType = "Runge-Kutta 4-5"
tracer.MaximumSteps = 100000
# ParaView's tracer stops by length, not time: a length the fastest
# particle covers in the flow volume's time span.
speed = field.PointData[vectors[1]].GetRange(-1)[1]
tracer.MaximumStreamlineLength = speed * dt * steps
best_t = float("inf")
for k in range(3):
    tracer.SeedType.Center = [centre[0] + 1e-4 * k * radius, centre[1], centre[2]]
    best_t = min(best_t, timed(tracer.UpdatePipeline))
print("TIME streamtracer %.4f" % best_t, flush=True)

# The memory of each rank's piece of the field and share of the flow volume.
fieldsize = ProgrammableFilter(Input=field)
fieldsize.Script = """
from paraview.vtk import vtkMultiProcessController as C
c = C.GetGlobalController()
rank = c.GetLocalProcessId() if c else 0
inp = self.GetInput()
with open("%s-field-%%d.txt" %% rank, "w") as f:
    f.write(str(inp.GetActualMemorySize()))
self.GetOutput().ShallowCopy(inp)
""" % prefix
fieldsize.UpdatePipeline()

report = ProgrammableFilter(Input=fv)
report.Script = """
import json, resource
from paraview.vtk import vtkMultiProcessController as C
c = C.GetGlobalController()
rank = c.GetLocalProcessId() if c else 0
inp = self.GetInput()
fd = inp.GetFieldData()
counts = {}
for i in range(fd.GetNumberOfArrays()):
    a = fd.GetArray(i)
    if a is not None and a.GetNumberOfTuples() == 1 and a.GetNumberOfComponents() == 1:
        counts[fd.GetArrayName(i)] = int(a.GetTuple1(0))
counts["Tets"] = inp.GetNumberOfCells()
counts["Layers"] = %d
counts["Points"] = inp.GetNumberOfPoints()
counts["PeakRSSKiB"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
counts["OutputKiB"] = inp.GetActualMemorySize()
counts["FieldKiB"] = int(open("%s-field-%%d.txt" %% rank).read())
with open("%s-%%d.json" %% rank, "w") as f:
    json.dump(counts, f)
self.GetOutput().ShallowCopy(inp)
""" % (steps, prefix, prefix)
report.UpdatePipeline()
print("DONE", flush=True)
