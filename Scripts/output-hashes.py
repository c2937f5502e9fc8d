"""Hashes of the flow volumes of a fixed set of cases: the proof that a
refactoring changed nothing (run it before and after, compare the lines).

Every case builds a flow volume with vtkFlowVolumeFilter and hashes all of
its output: the points, the connectivity and offsets, every point and cell
array, every field-data array (the counts), and the seed output. Cases:
the analytic flows (tornado, rotation, linear, ABC, Hill, uniform), both
integrators, refinement off / estimated / re-advected midpoints, the
polygon and a source seed, the same field as image, rectilinear,
structured, unstructured and multiblock data, point and cell vectors,
1 and 2 threads, the main job's tornado (Examples/tornado.py), and the
tornado and rotation as closed forms (UseAnalyticField: DOPRI5 by dense
output across layers). With
--mpi, the tornado and rotation cases again on 2 ranks (pvbatch under
mpirun; each rank hashes its share, the lines are joined in rank order).

    PYTHONPATH=build/lib/python3/dist-packages python3 Scripts/output-hashes.py [--output F] [--compare F] [--mpi]

Prints "<case> <volume sha256[:16]> <seed sha256[:16]> <tets> <points>" per case and a hash of all
lines; --compare F prints the cases whose line differs from F's and exits 1
if any does.
"""
import argparse
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import (vtkCellArray, vtkImageData, vtkMultiBlockDataSet,
                                           vtkPolyData, vtkRectilinearGrid, vtkStructuredGrid)
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkImagingCore import vtkImageCast
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
import numpy as np

from flowvolumes.FlowVolumesFilters import vtkAnalyticFlowSource, vtkFlowVolumeFilter

FLOWS = ("Tornado", "Rotation", "Linear", "ABC", "Hill", "Uniform")


def digest_array(h, a):
    if a is None:
        return
    h.update((a.GetName() or "").encode())
    h.update(str(a.GetNumberOfComponents()).encode())
    v = vtk_to_numpy(a)
    h.update(str(v.dtype).encode())
    h.update(np.ascontiguousarray(v).tobytes())


def digest(fv):
    """sha256 of the flow volume (output 0) and of the seed (output 1), the
    tets and points."""
    hashes = []
    out = fv.GetOutput()
    for port in (0, 1):
        h = hashlib.sha256()
        o = fv.GetOutputDataObject(port)
        if o.GetPoints() is not None:
            digest_array(h, o.GetPoints().GetData())
        if port == 0:
            cells = o.GetCells()
            if cells is not None:
                digest_array(h, cells.GetConnectivityArray())
                digest_array(h, cells.GetOffsetsArray())
        else:
            digest_array(h, o.GetPolys().GetConnectivityArray())
        for attrs in (o.GetPointData(), o.GetCellData(), o.GetFieldData()):
            for i in range(attrs.GetNumberOfArrays()):
                digest_array(h, attrs.GetArray(i))
        hashes.append(h.hexdigest()[:16])
    return " ".join(hashes), out.GetNumberOfCells(), out.GetNumberOfPoints()


def analytic(flow, n=24):
    src = vtkAnalyticFlowSource()
    getattr(src, "SetFlowTypeTo" + flow)()
    src.SetDimensions(n, n, n)
    src.Update()
    return src.GetOutput()


def as_types(img):
    """The same field as rectilinear, structured, unstructured (tets) and
    multiblock (two overlapping halves) data."""
    dims = img.GetDimensions()
    vec = img.GetPointData().GetVectors()
    rg = vtkRectilinearGrid()
    rg.SetDimensions(dims)
    for k, setter in enumerate((rg.SetXCoordinates, rg.SetYCoordinates, rg.SetZCoordinates)):
        o, s = img.GetOrigin()[k], img.GetSpacing()[k]
        setter(numpy_to_vtk(o + s * np.arange(dims[k], dtype=float), deep=1))
    rg.GetPointData().SetVectors(vec)
    sg = vtkStructuredGrid()
    sg.SetDimensions(dims)
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    pts.SetNumberOfPoints(img.GetNumberOfPoints())
    for i in range(img.GetNumberOfPoints()):
        pts.SetPoint(i, img.GetPoint(i))
    sg.SetPoints(pts)
    sg.GetPointData().SetVectors(vec)
    tets = vtkDataSetTriangleFilter()
    tets.SetInputData(img)
    tets.Update()
    mb = vtkMultiBlockDataSet()
    half = dims[2] // 2
    for b, (z0, z1) in enumerate(((0, half), (half - 1, dims[2] - 1))):
        piece = vtkImageData()
        piece.SetOrigin(img.GetOrigin())
        piece.SetSpacing(img.GetSpacing())
        piece.SetExtent(0, dims[0] - 1, 0, dims[1] - 1, z0, z1)
        a = vtk_to_numpy(vec).reshape(dims[2], dims[1], dims[0], 3)[z0:z1 + 1]
        v = numpy_to_vtk(np.ascontiguousarray(a.reshape(-1, 3)), deep=1)
        v.SetName(vec.GetName())
        piece.GetPointData().SetVectors(v)
        mb.SetBlock(b, piece)
    return {"image": img, "rectilinear": rg, "structured": sg, "tets": tets.GetOutput(),
            "multiblock": mb}


def plane_seed(c, h, n=4):
    pd = vtkPolyData()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for j in range(n + 1):
        for i in range(n + 1):
            pts.InsertNextPoint(c[0] - h / 2 + h * i / n, c[1] - h / 2 + h * j / n, c[2])
    polys = vtkCellArray()
    for j in range(n):
        for i in range(n):
            polys.InsertNextCell(4, [j * (n + 1) + i, j * (n + 1) + i + 1,
                                     (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i])
    pd.SetPoints(pts)
    pd.SetPolys(polys)
    return pd


def run(field, **props):
    fv = vtkFlowVolumeFilter()
    fv.SetInputData(field)
    seed = props.pop("seed", None)
    if seed is not None:
        fv.SetSourceData(seed)
        fv.SetSeedTypeToSource()
    for k, v in props.items():
        getattr(fv, "Set" + k)(*(v if isinstance(v, tuple) else (v,)))
    fv.Update()
    return digest(fv)


def cases(mpi_subset=False):
    """(name, thunk) for every case."""
    out = []
    base = dict(SeedRadius=0.06, TimeStep=0.05, NumberOfSteps=8)
    for flow in (("Tornado", "Rotation") if mpi_subset else FLOWS):
        field = analytic(flow)
        c = field.GetCenter()
        common = dict(base, SeedCenter=(c[0] + 0.1 * (field.GetBounds()[1] - c[0]), c[1], c[2]))
        for integ in ((1,) if mpi_subset else (0, 1)):
            for ref, mid in (((1, 0),) if mpi_subset else ((0, 0), (1, 0), (1, 1))):
                for threads in ((1,) if mpi_subset else (1, 2)):
                    name = "%s-%s-%s-t%d" % (flow, ("rk4", "dopri5")[integ],
                                            ("off", "estimate", "readvect")[ref + mid], threads)
                    out.append((name, lambda f=field, p=dict(common, Integrator=integ, Refinement=ref,
                                                             MidpointMethod=mid, NumberOfThreads=threads):
                                run(f, **p)))
        if not mpi_subset:
            out.append(("%s-source-seed" % flow,
                        lambda f=field, p=dict(base, seed=plane_seed(common["SeedCenter"], 0.1)):
                        run(f, **p)))
    if not mpi_subset:
        img = analytic("Linear", 16)
        c = img.GetCenter()
        for kind, data in as_types(img).items():
            out.append(("linear-%s" % kind, lambda d=data: run(d, SeedCenter=(c[0] + 0.2, c[1], c[2]),
                                                               SeedRadius=0.1, TimeStep=0.05,
                                                               NumberOfSteps=6)))
        # The main job (Examples/tornado.py): the tornado at 64^3.
        tornado = analytic("Tornado", 64)
        out.append(("main-job-tornado", lambda: run(tornado, SeedCenter=(0.35, 0.45, 0.4),
                                                    SeedRadius=0.04, TimeStep=0.05,
                                                    NumberOfSteps=40)))
        # The closed form (UseAnalyticField): DOPRI5 across layer times by
        # its dense output; RK4 as on sampled fields.
        for flow in ("Tornado", "Rotation"):
            field = analytic(flow)
            c = field.GetCenter()
            for integ in (0, 1):
                p = dict(base, SeedCenter=(c[0] + 0.1 * (field.GetBounds()[1] - c[0]), c[1], c[2]),
                         Integrator=integ, UseAnalyticField=1, NumberOfSteps=20)
                out.append(("%s-%s-analytic" % (flow, ("rk4", "dopri5")[integ]),
                            lambda f=field, p=p: run(f, **p)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--output")
    ap.add_argument("--compare")
    ap.add_argument("--mpi", action="store_true", help="also the 2-rank cases (mpirun, pvbatch)")
    ap.add_argument("--rank-part", metavar="DIR", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.rank_part:
        # Inside pvbatch --symmetric: this rank's share of the MPI cases.
        from vtkmodules.vtkParallelCore import vtkMultiProcessController
        rank = vtkMultiProcessController.GetGlobalController().GetLocalProcessId()
        # Each rank writes its own file: the ranks' stdout lines can run together.
        with open(os.path.join(args.rank_part, "rank%d.txt" % rank), "w") as f:
            for name, thunk in cases(mpi_subset=True):
                h, tets, pts = thunk()
                f.write("RANK %d %s %s %d %d\n" % (rank, name, h, tets, pts))
        return 0
    lines = []
    for name, thunk in cases():
        h, tets, pts = thunk()
        lines.append("%s %s %d %d" % (name, h, tets, pts))
        print(lines[-1], flush=True)
    if args.mpi:
        here = os.path.abspath(__file__)
        env = dict(os.environ)
        tmp = tempfile.mkdtemp(prefix="fv-hashes-")
        p = subprocess.run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", "pvbatch",
                            "--symmetric", here, "--rank-part", tmp], capture_output=True, text=True,
                           env=env)
        parts = []
        for r in range(2):
            path = os.path.join(tmp, "rank%d.txt" % r)
            if os.path.exists(path):
                with open(path) as f:
                    parts += [l.split()[1:7] for l in f if l.startswith("RANK ")]
        shutil.rmtree(tmp, ignore_errors=True)
        parts.sort()
        if not parts:
            print("the 2-rank run wrote no hashes:", p.stdout[-2000:], p.stderr[-2000:])
            return 1
        joined = {}
        for rank, name, hv, hs, tets, pts in parts:
            joined.setdefault(name, []).append((int(rank), hv, hs, int(tets), int(pts)))
        for name, shares in sorted(joined.items()):
            shares.sort()
            hv, hs = (hashlib.sha256(" ".join(s[k] for s in shares).encode()).hexdigest()[:16]
                      for k in (1, 2))
            lines.append("mpi2-%s %s %s %d %d" % (name, hv, hs, sum(s[3] for s in shares),
                                                  sum(s[4] for s in shares)))
            print(lines[-1], flush=True)
    total = hashlib.sha256("\n".join(lines).encode()).hexdigest()[:16]
    print("ALL %s (%d cases)" % (total, len(lines)))
    if args.output:
        with open(args.output, "w") as f:
            f.write("\n".join(lines) + "\n")
    if args.compare:
        with open(args.compare) as f:
            old = dict(l.split(" ", 1) for l in f.read().splitlines() if l.strip())
        if not args.mpi:  # the 2-rank cases were not run
            old = {n: v for n, v in old.items() if not n.startswith("mpi2-")}
        new = dict(l.split(" ", 1) for l in lines)
        diff = [n for n in sorted(set(old) | set(new)) if old.get(n) != new.get(n)]
        for n in diff:
            print("DIFFERS %s: before %s, now %s" % (n, old.get(n), new.get(n)))
        part = [sum(1 for n in diff if (old.get(n) or "- -").split()[k] != (new.get(n) or "- -").split()[k])
                for k in (0, 1)]
        print("%d of %d cases differ (flow volume in %d, seed output in %d)"
              % (len(diff), len(new), part[0], part[1]))
        return 1 if diff else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
