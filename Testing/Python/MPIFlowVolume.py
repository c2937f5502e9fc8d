"""pvbatch script for TestMPI.py: a flow volume of the tornado (the Analytic
Flow source, which produces its image on one rank) or of a field distributed
over the ranks (Wavelet + Calculator, split by extent); prints the reduced
counts and bounds."""
import sys

from paraview.simple import *

LoadPlugin(sys.argv[1], ns=globals())
case = sys.argv[2]
if case == "one-rank-field":
    field = AnalyticFlow(FlowType="Tornado", Dimensions=[32, 32, 32])
    fv = FlowVolume(Input=field, Vectors=["POINTS", "Velocity"], SeedCenter=[0.4, 0.6, 0.05],
                    SeedRadius=0.04, TimeStep=0.06, NumberOfSteps=20)
else:
    w = Wavelet(WholeExtent=[-10, 10, -10, 10, -10, 10])
    field = Calculator(Input=w, Function="-coordsY*iHat + coordsX*jHat + 2*kHat", ResultArrayName="V")
    fv = FlowVolume(Input=field, Vectors=["POINTS", "V"], SeedCenter=[5, 0, -8], SeedRadius=1.0,
                    TimeStep=0.2, NumberOfSteps=30)
fv.UpdatePipeline()
info = fv.GetDataInformation()
print("RESULT %d %d %s" % (info.GetNumberOfCells(), info.GetNumberOfPoints(),
                           " ".join("%.12g" % b for b in info.GetBounds())))
