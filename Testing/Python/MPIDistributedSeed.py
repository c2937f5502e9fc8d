"""pvbatch script for TestMPIBadInput.py: the seed from a parallel filter
(Sphere -> RedistributeDataSet -> ExtractSurface: every rank holds a
different part with the same counts) as the Source seed of a flow volume
on the Analytic Flow tornado. Prints "RESULT <cells> <seed points> <seed
triangles>" (summed over the ranks, as ParaView reports them).

    [mpirun -np N] pvbatch MPIDistributedSeed.py <FlowVolumes.so>
"""
import sys

from paraview.simple import *

LoadPlugin(sys.argv[1], ns=globals())
flow = AnalyticFlow()
flow.Dimensions = [24, 24, 24]
flow.UpdatePipeline()
b = flow.GetDataInformation().GetBounds()
c = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.3 * b[4] + 0.7 * b[5]]
sphere = Sphere(Center=c, Radius=0.05 * (b[1] - b[0]), ThetaResolution=8, PhiResolution=8)
red = RedistributeDataSet(Input=sphere)
seed = ExtractSurface(Input=red)
fv = FlowVolume(Input=flow)
fv.SeedSource = seed
fv.SeedType = "Source"
fv.NumberOfSteps = 5
fv.TimeStep = 0.05
fv.UpdatePipeline()
info = fv.GetDataInformation()
seed_used = fv.GetDataInformation(1)
print("RESULT %d %d %d" % (info.GetNumberOfCells(), seed_used.GetNumberOfPoints(),
                           seed_used.GetNumberOfCells()))
