"""A 3D field whose grid also holds vertex, line and surface cells (plain
VTK Python).

Such cells hold no volume, so they must not answer samples: a triangle lying
on a tetrahedron's face used to answer points near that face, which changed
the flow volume (15 569 points instead of 962 here) and made it depend on
the number of threads. The flow volume of the tetrahedra with triangles on
a third of their faces, lines on their edges and vertex cells at their
points must equal, bit for bit, the flow volume of the tetrahedra alone,
with 1 and 2 threads.

    python3 TestMixedDimensions.py
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkCommonDataModel import VTK_LINE, VTK_TRIANGLE, VTK_VERTEX, vtkUnstructuredGrid
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter

import flowvolumes  # noqa: F401
from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


src = vtkAnalyticFlowSource()
src.SetFlowTypeToTornado()
src.SetDimensions(16, 16, 16)
tri = vtkDataSetTriangleFilter()
tri.SetInputConnection(src.GetOutputPort())
tri.Update()
tets = tri.GetOutput()

mixed = vtkUnstructuredGrid()
mixed.DeepCopy(tets)
ids = vtkIdList()
lower = 0
for c in range(0, tets.GetNumberOfCells(), 3):
    cell = tets.GetCell(c)
    p = [cell.GetPointId(k) for k in range(4)]
    for cell_type, points in ((VTK_TRIANGLE, p[:3]), (VTK_LINE, p[1:3]), (VTK_VERTEX, p[3:])):
        ids.Reset()
        for i in points:
            ids.InsertNextId(i)
        mixed.InsertNextCell(cell_type, ids)
        lower += 1
if mixed.GetCellData().GetNumberOfArrays():
    fail("the test grid was expected to carry point vectors only")


def flow_volume(field, threads):
    fv = vtkFlowVolumeFilter()
    fv.SetInputData(field)
    fv.SetSeedCenter(0.35, 0.45, 0.4)
    fv.SetSeedRadius(0.04)
    fv.SetTimeStep(0.05)
    fv.SetNumberOfSteps(10)
    fv.SetNumberOfThreads(threads)
    fv.Update()
    out = fv.GetOutput()
    if out.GetNumberOfPoints() == 0:
        fail("empty flow volume (%d threads)" % threads)
    return vtk_to_numpy(out.GetPoints().GetData()).copy(), out.GetNumberOfCells()


ref, ref_tets = flow_volume(tets, 1)
for threads in (1, 2):
    pts, n = flow_volume(mixed, threads)
    print("%d threads: %d points, %d tets (tets alone: %d points, %d tets; %d lower cells added)"
          % (threads, len(pts), n, len(ref), ref_tets, lower))
    if pts.shape != ref.shape or n != ref_tets or not np.array_equal(pts, ref):
        fail("the vertex, line and triangle cells changed the flow volume (%d threads)" % threads)
print("OK")
