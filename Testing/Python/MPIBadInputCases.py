"""pvbatch --symmetric script for TestMPIBadInput.py: bad input on every
rank of a parallel run, each rank with its own data (plain VTK objects, so a
rank's piece can be made bad on that rank only).

    mpirun -np 2 pvbatch --symmetric MPIBadInputCases.py <python dir> <output dir> [case ...]

Each rank writes <output dir>/<case>-<rank>.json: the errors and warnings the
filter raised on that rank, its cells and points, the seconds it took. The
driver checks that every rank returned, with the same error, within the time
limit, and that the cases that must work give the tets of the reference run
(the same seed whole on every rank).
"""
import json
import os
import resource
import sys
import time

sys.path.insert(0, sys.argv[1])
out_dir = sys.argv[2]
only = sys.argv[3:]

from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPolyData
from vtkmodules.vtkParallelCore import vtkMultiProcessController
from flowvolumes.FlowVolumesFilters import vtkFlowVolumeFilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fvtestmessages import Messages  # noqa: E402

ctrl = vtkMultiProcessController.GetGlobalController()
rank, ranks = ctrl.GetLocalProcessId(), ctrl.GetNumberOfProcesses()
N = 12  # points per axis of the unit-cube field


def field(piece=None, components=3, nan=False):
    """A swirl with axial flow on [0,1]^3, N^3 points; piece k of `ranks` is the
    z slab [k, k+1] (with a shared layer), None is the whole field."""
    z0, z1 = 0, N - 1
    if piece is not None:
        z0 = (N - 1) * piece // ranks
        z1 = (N - 1) * (piece + 1) // ranks
    img = vtkImageData()
    img.SetSpacing(1.0 / (N - 1), 1.0 / (N - 1), 1.0 / (N - 1))
    img.SetExtent(0, N - 1, 0, N - 1, z0, z1)
    v = vtkDoubleArray()
    v.SetName("Velocity")
    v.SetNumberOfComponents(components)
    v.SetNumberOfTuples(img.GetNumberOfPoints())
    for i in range(img.GetNumberOfPoints()):
        x, y, z = img.GetPoint(i)
        t = [-(y - 0.5), x - 0.5, 0.3]
        if nan:
            t = [float("nan")] * 3
        v.SetTuple(i, t[:components] + [0.0] * max(0, components - 3))
    img.GetPointData().SetVectors(v) if components == 3 else img.GetPointData().AddArray(v)
    return img


def flat_field(piece=None):
    """The swirl's plane z = 0.5 as a 2D image (N x N x 1 points); piece k of
    `ranks` is the y band [k, k+1] (with a shared row), None is all of it."""
    y0, y1 = 0, N - 1
    if piece is not None:
        y0 = (N - 1) * piece // ranks
        y1 = (N - 1) * (piece + 1) // ranks
    img = vtkImageData()
    img.SetSpacing(1.0 / (N - 1), 1.0 / (N - 1), 1.0)
    img.SetOrigin(0.0, 0.0, 0.5)
    img.SetExtent(0, N - 1, y0, y1, 0, 0)
    v = vtkDoubleArray()
    v.SetName("Velocity")
    v.SetNumberOfComponents(3)
    v.SetNumberOfTuples(img.GetNumberOfPoints())
    for i in range(img.GetNumberOfPoints()):
        x, y, z = img.GetPoint(i)
        v.SetTuple(i, (-(y - 0.5), x - 0.5, 0.0))
    img.GetPointData().SetVectors(v)
    return img


def slab(f):
    """SlabThickness 0.2 and a seed inside the slab, off the swirl's axis."""
    f.SetSlabThickness(0.2)
    f.SetSeedCenter(0.75, 0.5, 0.5)
    f.SetSeedRadius(0.05)


def points_only():
    """A piece with points but no cells (a vtkPolyData of vertices only)."""
    pd = vtkPolyData()
    p = vtkPoints()
    for i in range(5):
        p.InsertNextPoint(0.1 * i, 0.5, 0.5)
    pd.SetPoints(p)
    v = vtkDoubleArray()
    v.SetName("Velocity")
    v.SetNumberOfComponents(3)
    for i in range(5):
        v.InsertNextTuple((0.0, 0.0, 1.0))
    pd.GetPointData().SetVectors(v)
    return pd


def grid_seed(cells=None, bad_id=False):
    """A 4 x 4 quad seed in the plane z = 0.3 around (0.5, 0.5); cells: the
    indices of the 16 quads to keep (all when None)."""
    pd = vtkPolyData()
    pts = vtkPoints()
    for j in range(5):
        for i in range(5):
            pts.InsertNextPoint(0.35 + 0.075 * i, 0.35 + 0.075 * j, 0.3)
    polys = vtkCellArray()
    for c in range(16) if cells is None else cells:
        i, j = c % 4, c // 4
        ids = [j * 5 + i, j * 5 + i + 1, (j + 1) * 5 + i + 1, (j + 1) * 5 + i]
        if bad_id:
            ids[2] = 1000000000
        polys.InsertNextCell(4, ids)
    pd.SetPoints(pts)
    pd.SetPolys(polys)
    return pd


def run(name, input_data, seed=None, setup=None, limit_memory=False):
    if only and name not in only:
        return
    f = vtkFlowVolumeFilter()
    seen = Messages(f, priority=1.0)
    errors, warnings = seen.errors, seen.warnings
    f.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda o, e: None)
    f.SetInputData(input_data)
    f.SetSeedCenter(0.5, 0.5, 0.3)
    f.SetSeedRadius(0.1)
    f.SetTimeStep(0.1)
    f.SetNumberOfSteps(4)
    f.SetNumberOfThreads(1)
    if seed is not None:
        f.SetSourceData(seed)
        f.SetSeedTypeToSource()
    if setup:
        setup(f)
    old = resource.getrlimit(resource.RLIMIT_AS)
    if limit_memory:
        with open("/proc/self/statm") as s:
            vm = int(s.read().split()[0]) * resource.getpagesize()
        resource.setrlimit(resource.RLIMIT_AS, (vm + (1536 << 20), old[1]))
    start = time.time()
    try:
        f.Update()
    finally:
        if limit_memory:
            resource.setrlimit(resource.RLIMIT_AS, old)
    seconds = time.time() - start
    o = f.GetOutput()
    with open(os.path.join(out_dir, "%s-%d.json" % (name, rank)), "w") as fp:
        json.dump({"errors": errors, "warnings": warnings, "cells": o.GetNumberOfCells(),
                   "points": o.GetNumberOfPoints(), "seconds": seconds}, fp)


piece = field(rank)
whole_seed = grid_seed()
# Reference: the field distributed, the whole seed on every rank.
run("reference", piece, whole_seed)
# 2. The seed distributed over the ranks with equal counts (8 quads each).
run("distributed_seed", piece, grid_seed(range(8 * rank, 8 * rank + 8)))
# 3. The seed's polygons on one rank only.
run("seed_on_one_rank", piece, whole_seed if rank == 0 else vtkPolyData())
# Half of the seed on rank 0, all of it on rank 1 (replicated and split).
run("seed_mixed", piece, grid_seed(range(8)) if rank == 0 else whole_seed)
# 11. A rank whose piece has points but no cells: rank 0 holds the field.
run("points_no_cells", field() if rank == 0 else points_only(), whole_seed)
# No rank holds cells.
run("no_field", points_only(), whole_seed)
# 14. A NaN tolerance (the same on every rank).
run("nan_tolerance", piece, None, lambda f: f.SetAbsoluteTolerance(float("nan")))
# A bad vector array on rank 1 only.
run("bad_array_one_rank", field(rank, components=2 if rank == 1 else 3), whole_seed,
    lambda f: f.SetInputArrayToProcess(0, 0, 0, 0, "Velocity"))
# A seed with a point id out of range on rank 1 only.
run("bad_seed_id_one_rank", piece, grid_seed(bad_id=rank == 1))
# Every vector NaN (on every rank's piece).
run("all_nan", field(rank, nan=True), whole_seed)
# The seed outside the field.
run("seed_outside", piece, None, lambda f: f.SetSeedCenter(5.0, 5.0, 5.0))
# A 2D field (each rank a band of the plane): no thickness, on every rank.
run("flat_field", flat_field(rank), None, lambda f: f.SetSeedCenter(0.75, 0.5, 0.5))
# The same with SlabThickness: whole on every rank, and distributed.
run("slab_whole", flat_field(), None, slab)
run("slab_pieces", flat_field(rank), None, slab)
# 4. A huge seed under an address-space limit (1.5 GB above what the rank
# uses): out of memory, reported on every rank.
run("huge_seed", piece, None,
    lambda f: (f.SetNumberOfSides(10000000), f.SetMaximumNumberOfVertices(100000000)),
    limit_memory=True)
