"""A real time series on disk (issue 15 item 7), under pvpython.

Writes an unsteady field as VTK XML image files with a .pvd index and a
.series JSON index, reads both back with ParaView's own readers
(OpenDataFile: PVD reader, file-series reader) and builds the path volume
(Volume Type PATH_VOLUME) from each. The field is a rotation whose rate is
linear in time plus an axial drift, so linear interpolation in time is
exact and every vertex must sit at its seed point carried by the closed-form
flow map within the integrator's error; the .pvd and .series path volumes
must be the same bit for bit, and the same as the in-memory series
(TestTimeSeries.py's numbers: 3456 tets). Also: the animation's time steps
are the input's, and playing the animation reads nothing again.

Arguments: the plugin, a scratch directory.
"""
import json
import os
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager as sm
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

plugin, scratch = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, ns=globals())
os.makedirs(scratch, exist_ok=True)
A, B, C = 1.0, 0.5, 0.2
TIMES = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
failures = []


def fail(msg):
    print("FAILED:", msg)
    failures.append(msg)


def image(t, n=11):
    img = vtkImageData()
    img.SetDimensions(n, n, n)
    img.SetOrigin(-1, -1, -1)
    h = 2.0 / (n - 1)
    img.SetSpacing(h, h, h)
    p = -1.0 + h * np.indices((n, n, n)).reshape(3, -1)[::-1].T
    w = A + B * t
    v = np.stack([-w * p[:, 1], w * p[:, 0], C + 0 * p[:, 0]], axis=1)
    a = numpy_to_vtk(np.ascontiguousarray(v), deep=1)
    a.SetName("velocity")
    img.GetPointData().SetVectors(a)
    return img


names = []
for k, t in enumerate(TIMES):
    name = "field_%02d.vti" % k
    w = vtkXMLImageDataWriter()
    w.SetFileName(os.path.join(scratch, name))
    w.SetInputData(image(t))
    w.SetDataModeToBinary()
    w.Write()
    names.append(name)
with open(os.path.join(scratch, "field.pvd"), "w") as f:
    f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n')
    for t, name in zip(TIMES, names):
        f.write('<DataSet timestep="%r" part="0" file="%s"/>\n' % (t, name))
    f.write("</Collection>\n</VTKFile>\n")
with open(os.path.join(scratch, "field.vti.series"), "w") as f:
    json.dump({"file-series-version": "1.0",
               "files": [{"name": n, "time": t} for n, t in zip(names, TIMES)]}, f)


def path_volume(reader):
    fv = FlowVolume(Input=reader, Vectors=["POINTS", "velocity"], VolumeType="PATH_VOLUME",
                    StartTime=0.7, TimeStep=0.1, NumberOfSteps=12, SeedType="Polygon")
    fv.SeedCenter = [0.5, 0, 0]
    fv.SeedNormal = [0, 1, 0]
    fv.SeedRadius = 0.1
    fv.AlignSeedWithFlow = 0
    fv.ComputeSeedPoints = 1
    fv.UpdatePipeline(0.0)
    return fv, sm.Fetch(fv)


def closed_form_error(out, t0):
    pts = vtk_to_numpy(out.GetPoints().GetData())
    seed = vtk_to_numpy(out.GetPointData().GetArray("SeedPoint"))
    t = t0 + vtk_to_numpy(out.GetPointData().GetArray("Time"))
    th = A * (t - t0) + 0.5 * B * (t * t - t0 * t0)
    c, s = np.cos(th), np.sin(th)
    exp = np.stack([c * seed[:, 0] - s * seed[:, 1], s * seed[:, 0] + c * seed[:, 1],
                    seed[:, 2] + C * (t - t0)], axis=1)
    return np.abs(pts - exp).max()


results = {}
for label, path in (("pvd", "field.pvd"), ("series", "field.vti.series")):
    reader = OpenDataFile(os.path.join(scratch, path))
    if reader is None:
        fail("%s: ParaView cannot open it" % label)
        continue
    reader.UpdatePipelineInformation()
    if list(reader.TimestepValues) != TIMES:
        fail("%s: time steps %s" % (label, list(reader.TimestepValues)))
    fv, out = path_volume(reader)
    err = closed_form_error(out, 0.7)
    read = out.GetFieldData().GetArray("TimeStepsRead").GetValue(0)
    held = out.GetFieldData().GetArray("TimeStepsHeld").GetValue(0)
    print("%s (%s): %d tets, vertex error %.3g, steps read %d, held at most %d" %
          (label, reader.GetXMLName(), out.GetNumberOfCells(), err, read, held))
    if out.GetNumberOfCells() != 3456 or not err < 1e-6 or read != 4 or held > 2:
        fail("%s: %d tets, error %g, read %d, held %d" % (label, out.GetNumberOfCells(), err,
                                                          read, held))
    # The path volume has no time of its own; the animation has the input's.
    info = fv.GetDataInformation().DataInformation
    if info.GetNumberOfTimeSteps() != 0:
        fail("%s: the path volume has %d time steps" % (label, info.GetNumberOfTimeSteps()))
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    if list(GetTimeKeeper().TimestepValues) != TIMES:
        fail("%s: the animation's time steps %s are not the input's" %
             (label, list(GetTimeKeeper().TimestepValues)))
    # The animation plays: the same path volume, nothing read again.
    before = vtk_to_numpy(out.GetPoints().GetData()).copy()
    fv.UpdatePipeline(2.5)
    again = sm.Fetch(fv)
    if not np.array_equal(vtk_to_numpy(again.GetPoints().GetData()), before):
        fail("%s: another view time changed the path volume" % label)
    results[label] = before

if len(results) == 2 and not np.array_equal(results["pvd"], results["series"]):
    fail("the .pvd and .series path volumes differ")
elif len(results) == 2:
    print("pvd = series: %d points bit for bit" % len(results["pvd"]))

if failures:
    sys.exit(1)
print("OK")
