"""Fields without thickness and SlabThickness (plain VTK Python; issue 14,
item 6).

Without SlabThickness, every flat variant is an error that says the field
has no thickness and what to do: a 2D image, a one-layer structured grid, an
unstructured grid of triangles and of quadrilaterals, a planar polydata
surface, a composite of flat blocks ("set SlabThickness"), a curved surface
("Surface LIC"). A 3D grid one cell thick with in-plane vectors (a 2D field
given as a slab) is 3D and valid; a seed wider than it warns that the field
is thin and names the radius that fits.

With SlabThickness h, a planar rotation field and a uniform field given as a
2D image, a polydata of quadrilaterals, one of triangles, and the same
rotated into an oblique plane (polydata and an image with a direction
matrix): the flow volume is conforming, its vertices are within the
integration tolerance of the closed form (1e-12 for the uniform flow), the
same as the flow volume of the 3D field (the 2D field repeated across z) to
the same tolerance, it stays in the slab, and the output's field data says
the slab was used. SlabThickness on a 3D field: ignored with a warning,
output unchanged; on a curved surface: an error; negative: an error.

    python3 TestFlatFields.py
"""
import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import (vtkImageData, vtkMultiBlockDataSet, vtkPolyData,
                                           vtkStructuredGrid)
from vtkmodules.vtkFiltersCore import vtkAppendFilter, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkSphereSource

from flowvolumes.FlowVolumesFilters import vtkFlowVolumeFilter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fvtestmessages import Messages  # noqa: E402

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


C = np.array([0.5, 0.5, 0.0])
U = np.array([0.3, 0.2, 0.0])


def rotation(p):
    return np.c_[-(p[:, 1] - C[1]), p[:, 0] - C[0], 0 * p[:, 0]]


def uniform(p):
    return np.tile(U, (len(p), 1))


def oblique():
    """A rotation taking the xy plane to an oblique one (30 degrees about (1, 1, 0))."""
    a, k = math.radians(30.0), np.array([1.0, 1.0, 0.0]) / math.sqrt(2.0)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K


def set_vectors(ds, flow, R=np.eye(3), cells=False):
    """flow(p) at ds's points (cell centres when cells), in the frame R (the
    field is R v(R^T x))."""
    n = ds.GetNumberOfCells() if cells else ds.GetNumberOfPoints()
    if cells:
        from vtkmodules.vtkFiltersCore import vtkCellCenters
        cc = vtkCellCenters()
        cc.SetInputData(ds)
        cc.Update()
        p = vtk_to_numpy(cc.GetOutput().GetPoints().GetData())
    else:
        p = np.array([ds.GetPoint(i) for i in range(n)])
    v = flow(p @ R) @ R.T
    a = numpy_to_vtk(np.ascontiguousarray(v), deep=1)
    a.SetName("Velocity")
    (ds.GetCellData() if cells else ds.GetPointData()).SetVectors(a)
    return ds


def image2d(flow, R=None):
    img = vtkImageData()
    img.SetDimensions(11, 11, 1)
    img.SetSpacing(0.1, 0.1, 1.0)
    if R is not None:
        img.SetDirectionMatrix(R.flatten().tolist())
    return set_vectors(img, flow, np.eye(3) if R is None else R)


def cell_image(flow):
    """The 2D image with cell vectors only (the flow at the cell centres)."""
    img = image2d(flow)
    img.GetPointData().RemoveArray("Velocity")
    return set_vectors(img, flow, cells=True)


def image3d(flow, nz=5):
    img = vtkImageData()
    img.SetDimensions(11, 11, nz)
    img.SetSpacing(0.1, 0.1, 0.4 / (nz - 1))
    img.SetOrigin(0.0, 0.0, -0.2)
    return set_vectors(img, flow)


def plane(flow, R=np.eye(3), triangles=False):
    ps = vtkPlaneSource()
    ps.SetResolution(10, 10)
    ps.SetOrigin(0, 0, 0)
    ps.SetPoint1(1, 0, 0)
    ps.SetPoint2(0, 1, 0)
    ps.Update()
    pd = ps.GetOutput()
    pts = vtk_to_numpy(pd.GetPoints().GetData()) @ R.T
    p = vtkPoints()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(pts), deep=1))
    pd.SetPoints(p)
    pd.GetPointData().Initialize()
    if triangles:
        tf = vtkTriangleFilter()
        tf.SetInputData(pd)
        tf.Update()
        pd = tf.GetOutput()
    return set_vectors(pd, flow, R)


def run(field, slab=0.0, center=(0.75, 0.5, 0.0), radius=0.03, steps=8, readvect=True):
    f = vtkFlowVolumeFilter()
    seen = Messages(f)
    f.GetExecutive().AddObserver("ErrorEvent", lambda o, e: None)
    f.SetInputData(field)
    f.SetSlabThickness(slab)
    f.SetSeedCenter(*center)
    f.SetSeedRadius(radius)
    f.SetTimeStep(0.1)
    f.SetNumberOfSteps(steps)
    f.SetComputeSeedPoints(True)
    f.SetNumberOfThreads(1)
    if readvect:
        f.SetMidpointMethodToReadvect()
    f.Update()
    return f, seen


def conforming(out):
    """No face in more than two tets, and the boundary (faces of one tet) a
    closed 2-manifold: every edge of it in exactly two of its faces."""
    tets = vtk_to_numpy(out.GetCells().GetConnectivityArray()).reshape(-1, 4)
    faces = {}
    for t in tets:
        for f in ((t[0], t[1], t[2]), (t[0], t[1], t[3]), (t[0], t[2], t[3]), (t[1], t[2], t[3])):
            k = tuple(sorted(f))
            faces[k] = faces.get(k, 0) + 1
    if any(c > 2 for c in faces.values()):
        return False
    edges = {}
    for f, c in faces.items():
        if c == 1:
            for e in ((f[0], f[1]), (f[0], f[2]), (f[1], f[2])):
                edges[e] = edges.get(e, 0) + 1
    return all(c == 2 for c in edges.values())


def closed_form(out, flow, R=np.eye(3)):
    """The largest distance of out's points from x(t) of their seed point."""
    x = vtk_to_numpy(out.GetPoints().GetData()) @ R   # into the plane's frame
    x0 = vtk_to_numpy(out.GetPointData().GetArray("SeedPoint")) @ R
    t = vtk_to_numpy(out.GetPointData().GetArray("Time"))
    if flow is uniform:
        exact = x0 + t[:, None] * U
    else:
        c, s = np.cos(t), np.sin(t)
        d = x0 - C
        exact = np.c_[C[0] + c * d[:, 0] - s * d[:, 1], C[1] + s * d[:, 0] + c * d[:, 1], x0[:, 2]]
    return np.abs(x - exact).max()


def error_text(seen):
    return seen.errors[0] if seen.errors else ""


# 1. Flat variants without the slab: errors that say what to do.
img1 = image2d(rotation)
sg = vtkStructuredGrid()
sg.SetDimensions(11, 11, 1)
pts = vtkPoints()
for j in range(11):
    for i in range(11):
        pts.InsertNextPoint(0.1 * i, 0.1 * j, 0.0)
sg.SetPoints(pts)
set_vectors(sg, rotation)
quads = plane(rotation)
tris = plane(rotation, triangles=True)
ug_quads, ug_tris = vtkAppendFilter(), vtkAppendFilter()
ug_quads.SetInputData(quads)
ug_tris.SetInputData(tris)
ug_quads.Update()
ug_tris.Update()
mb = vtkMultiBlockDataSet()
mb.SetBlock(0, image2d(rotation))
mb.SetBlock(1, plane(rotation))
sphere = vtkSphereSource()
sphere.Update()
curved = set_vectors(sphere.GetOutput(), rotation)
for name, ds in (("2D image", img1), ("one-layer structured grid", sg),
                 ("unstructured quads", ug_quads.GetOutput()),
                 ("unstructured triangles", ug_tris.GetOutput()), ("planar polydata", quads),
                 ("composite of flat blocks", mb)):
    f, seen = run(ds)
    e = error_text(seen)
    check(f.GetOutput().GetNumberOfCells() == 0 and "no thickness" in e and "SlabThickness" in e
          and "planar" in e, "%s: error says no thickness, planar, SlabThickness (%s)" % (name, e[-160:]))
f, seen = run(curved, center=(0, 0, 0))
e = error_text(seen)
check("no thickness" in e and "curved surface" in e and "Surface LIC" in e and "SlabThickness" not in e,
      "curved surface: error says a surface and what to use (%s)" % e[-160:])
f, seen = run(curved, slab=0.1, center=(0, 0, 0))
check("SlabThickness needs a planar field" in error_text(seen), "curved surface with the slab: an error")
f, seen = run(img1, slab=-1.0)
check("SlabThickness" in error_text(seen), "negative SlabThickness: an error")

# 2. A 2D field given as a 3D slab one cell thick: valid, and honest about the seed.
thin = vtkImageData()
thin.SetDimensions(11, 11, 2)
thin.SetSpacing(0.1, 0.1, 0.05)
thin.SetOrigin(0, 0, -0.025)
set_vectors(thin, rotation)
f, seen = run(thin, radius=0.1, readvect=False)
check(f.GetOutput().GetNumberOfCells() > 0 and
      any("only 0.05 thick" in w and "SeedRadius at most 0.025" in w for w in seen.warnings),
      "slab one cell thick, seed wider: warned that the field is thin (%s)" % seen.warnings[-1:])
f, seen = run(thin, radius=0.02, readvect=False)
check(f.GetOutput().GetNumberOfCells() > 0 and not seen.warnings,
      "slab one cell thick, seed inside: no warning")

# 3. SlabThickness against the closed form and the 3D field.
H = 0.1
TOL = 1e-5  # DOPRI5 1e-6 x the field's diagonal, over 8 steps
R = oblique()
for flow in (rotation, uniform):
    ref, _ = run(image3d(flow))
    ref_err = closed_form(ref.GetOutput(), flow)
    tol = 1e-12 if flow is uniform else TOL
    check(ref_err < tol, "%s, 3D field: closed form within %g (%.2e)" % (flow.__name__, tol, ref_err))
    cases = [("2D image", image2d(flow), np.eye(3), (0.75, 0.5, 0.0)),
             ("polydata quads", plane(flow), np.eye(3), (0.75, 0.5, 0.0)),
             ("polydata triangles", plane(flow, triangles=True), np.eye(3), (0.75, 0.5, 0.0)),
             ("cell vectors", cell_image(flow), np.eye(3), (0.75, 0.5, 0.0)),
             ("oblique polydata", plane(flow, R), R, tuple(R @ [0.75, 0.5, 0.0])),
             ("oblique image", image2d(flow, R), R, tuple(R @ [0.75, 0.5, 0.0]))]
    for name, ds, frame, centre in cases:
        f, seen = run(ds, slab=H, center=centre)
        out = f.GetOutput()
        fd = out.GetFieldData()
        if out.GetNumberOfCells() == 0:
            check(False, "%s, %s: a flow volume (%s)" % (flow.__name__, name, error_text(seen)))
            continue
        err = closed_form(out, flow, frame)
        # Cell vectors are constant per cell: the rotation is then only approximated.
        # (exact for the uniform flow, within a cell's size for the rotation).
        exact = name != "cell vectors" or flow is uniform
        limit = tol if exact else 0.05
        check(err < limit, "%s, %s: closed form within %g (%.2e)" % (flow.__name__, name, limit, err))
        x = vtk_to_numpy(out.GetPoints().GetData()) @ frame
        check(np.abs(x[:, 2]).max() <= H / 2 + 1e-12, "%s, %s: inside the slab" % (flow.__name__, name))
        check(conforming(out), "%s, %s: conforming (%d tets)" % (flow.__name__, name, out.GetNumberOfCells()))
        n = np.array(fd.GetArray("SlabNormal").GetTuple3(0)) if fd.GetArray("SlabNormal") else None
        check(fd.GetArray("SlabThickness") is not None and fd.GetArray("SlabThickness").GetValue(0) == H
              and n is not None and abs(abs(n @ (frame @ [0, 0, 1])) - 1) < 1e-9 and not seen.warnings,
              "%s, %s: field data says the slab (normal %s), no warning %s" % (flow.__name__, name, n, seen.warnings))
        if exact and name == "2D image":
            a = vtk_to_numpy(out.GetPoints().GetData())
            b = vtk_to_numpy(ref.GetOutput().GetPoints().GetData())
            check(a.shape == b.shape and np.abs(a - b).max() < tol,
                  "%s, 2D image with the slab = the 3D field's flow volume (%s vs %s points)"
                  % (flow.__name__, a.shape[0], b.shape[0]))

# 4. SlabThickness on a 3D field: ignored, with a warning; the same output.
f, seen = run(image3d(rotation), slab=H)
g, _ = run(image3d(rotation))
check(np.array_equal(vtk_to_numpy(f.GetOutput().GetPoints().GetData()),
                     vtk_to_numpy(g.GetOutput().GetPoints().GetData())) and
      any("SlabThickness" in w and "ignored" in w for w in seen.warnings) and
      f.GetOutput().GetFieldData().GetArray("SlabThickness") is None,
      "3D field with SlabThickness: ignored with a warning, same output")

if failures:
    print("%d FAILED" % len(failures))
    sys.exit(1)
print("all passed")
