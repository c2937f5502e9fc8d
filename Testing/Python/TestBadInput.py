"""Bad or unusual input beyond the C++ bad-input test: integer vectors, a
time-varying input, empty composite blocks, ghost cells. Each: a clear
warning or error, or the correct answer (compared with the plain case)."""
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import (vtkDataObject, vtkDataSetAttributes, vtkImageData,
                                           vtkMultiBlockDataSet, vtkUnstructuredGrid)
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

from flowvolumes.FlowVolumesFilters import vtkFlowVolumeFilter

from fvtestmessages import Messages


def fail(msg):
    print("FAILED:", msg)
    sys.exit(1)


def field(array_type=vtkDoubleArray, v=(1.0, 0.0, 0.0)):
    img = vtkImageData()
    img.SetDimensions(5, 5, 5)
    img.SetSpacing(0.25, 0.25, 0.25)
    arr = array_type()
    arr.SetName("Velocity")
    arr.SetNumberOfComponents(3)
    arr.SetNumberOfTuples(img.GetNumberOfPoints())
    for i in range(img.GetNumberOfPoints()):
        arr.SetTuple3(i, *v)
    img.GetPointData().SetVectors(arr)
    return img


def run(inp=None, connection=None, time=None):
    fv = vtkFlowVolumeFilter()
    if connection is not None:
        fv.SetInputConnection(connection)
    else:
        fv.SetInputData(inp)
    fv.SetSeedCenter(0.5, 0.5, 0.5)
    fv.SetSeedRadius(0.1)
    fv.SetTimeStep(0.05)
    fv.SetNumberOfSteps(3)
    seen = Messages(fv)
    if time is not None:
        fv.UpdateTimeStep(time)
    else:
        fv.Update()
    return fv, fv.GetOutput(), {"errors": seen.errors, "warnings": seen.warnings}


def points(out):
    return vtk_to_numpy(out.GetPoints().GetData()) if out.GetNumberOfPoints() else None


_, ref, m = run(field())
if ref.GetNumberOfCells() == 0 or m["errors"] or m["warnings"]:
    fail("the plain case: %s" % m)
ref_pts = points(ref)

# Integer vectors: converted, the same flow volume.
_, out, m = run(field(vtkIntArray, (1, 0, 0)))
if m["errors"] or out.GetNumberOfCells() != ref.GetNumberOfCells() or \
        abs(points(out) - ref_pts).max() > 1e-12:
    fail("int vectors: %s" % m)
print("int vectors: the same %d tets" % out.GetNumberOfCells())


# A time-varying input (3 time steps): a warning that the field at the
# requested time is taken as steady, once, not at every time.
class TimeSource(VTKPythonAlgorithmBase):
    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1, outputType="vtkImageData")

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        info.Set(vtkStreamingDemandDrivenPipeline.TIME_STEPS(), [0.0, 1.0, 2.0], 3)
        info.Set(vtkStreamingDemandDrivenPipeline.TIME_RANGE(), [0.0, 2.0], 2)
        info.Set(vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT(), [0, 4, 0, 4, 0, 4], 6)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        t = info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()) \
            if info.Has(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()) else 0.0
        out = vtkImageData.GetData(outInfo)
        out.ShallowCopy(field(v=(1.0 + t, 0.0, 0.0)))
        out.GetInformation().Set(vtkDataObject.DATA_TIME_STEP(), t)
        return 1


src = TimeSource()
fv, out, m = run(connection=src.GetOutputPort(), time=1.0)
if m["errors"] or not any("3 time steps" in w and "steady" in w for w in m["warnings"]):
    fail("time-varying input: no warning (%s)" % m)
if out.GetNumberOfCells() != ref.GetNumberOfCells():
    fail("time-varying input: no flow volume")
# The field at t = 1 is (2, 0, 0): the last surface has moved 2 x 3 x 0.05.
x = points(out)[:, 0].max() - ref_pts[:, 0].max()
if abs(x - 0.15) > 1e-9:
    fail("time-varying input: S_N moved %g further, expected 0.15" % x)
before = len(m["warnings"])
fv.UpdateTimeStep(2.0)
if len(m["warnings"]) != before:
    fail("time-varying input: the warning repeats at every time")
print("time-varying input: warned once, field at the requested time used")

# Empty composite blocks: skipped; all empty: an error, no output.
mb = vtkMultiBlockDataSet()
mb.SetNumberOfBlocks(4)
mb.SetBlock(0, vtkImageData())
mb.SetBlock(1, field())
mb.SetBlock(2, None)
mb.SetBlock(3, vtkUnstructuredGrid())
_, out, m = run(mb)
if m["errors"] or out.GetNumberOfCells() != ref.GetNumberOfCells():
    fail("empty blocks beside a good one: %s, %d tets" % (m, out.GetNumberOfCells()))
empty = vtkMultiBlockDataSet()
empty.SetNumberOfBlocks(2)
empty.SetBlock(0, vtkImageData())
empty.SetBlock(1, vtkUnstructuredGrid())
_, out, m = run(empty)
if not m["errors"] or out.GetNumberOfCells() or out.GetNumberOfPoints():
    fail("all blocks empty: %s" % m)
print("empty composite blocks: skipped; all empty: error")

# Ghost cells. Duplicate (ghost-layer) cells hold valid copies of the
# neighbour's field: used, the same answer. Blanked (hidden) cells: a
# warning that they are not skipped.
for flag, expect_warning in ((vtkDataSetAttributes.DUPLICATECELL, False),
                             (vtkDataSetAttributes.HIDDENCELL, True)):
    img = field()
    ghost = vtkUnsignedCharArray()
    ghost.SetName(vtkDataSetAttributes.GhostArrayName())
    ghost.SetNumberOfTuples(img.GetNumberOfCells())
    ghost.Fill(0)
    for c in range(img.GetNumberOfCells()):
        if c % 4 == 3:  # the last layer of cells along x
            ghost.SetValue(c, flag)
    img.GetCellData().AddArray(ghost)
    _, out, m = run(img)
    warned = any("blanked" in w for w in m["warnings"])
    if m["errors"] or warned != expect_warning or out.GetNumberOfCells() != ref.GetNumberOfCells() or \
            abs(points(out) - ref_pts).max() > 1e-12:
        fail("ghost cells (flag %d): %s" % (flag, m))
print("ghost cells: duplicates used (same answer); hidden cells warned")
print("OK")
