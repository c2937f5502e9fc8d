"""A streak volume of a time series on 2 MPI ranks equals the serial one
(issue 15 item 9): the unsteady rotation v = w(t) (-y, x, 0) + (0, 0, 0.3),
w(t) = 1 + 0.5 sin(2 t), sampled on a 17^3 image at 21 times and written as
a .pvd series, read by ParaView's PVD reader under pvbatch, serial and
`mpirun -np 2` (the image split over the ranks by the reader, sampled
collectively), played over 7 frames forward (MPIStreak.py). On every frame
the tets of the ranks in rank order must be the serial tets (points within
1e-12), every frame after the first advanced (not rebuilt) on every rank,
each rank must have sampled its piece, and no rank may report an error.

    python3 TestMPIStreak.py <pvbatch> <mpirun> <FlowVolumes.so> <temporary dir>
"""
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLUnstructuredGridReader

pvbatch, mpirun, plugin, tmp = sys.argv[1:5]
os.makedirs(tmp, exist_ok=True)
here = os.path.dirname(os.path.abspath(__file__))
TIMES = [0.1 * k for k in range(21)]
FRAMES = 7
with open(os.path.join(tmp, "field.pvd"), "w") as pvd:
    pvd.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n')
    for k, t in enumerate(TIMES):
        n, h = 17, 2.0 / 16
        img = vtkImageData()
        img.SetDimensions(n, n, n)
        img.SetOrigin(-1, -1, -1)
        img.SetSpacing(h, h, h)
        p = -1.0 + h * np.indices((n, n, n)).reshape(3, -1)[::-1].T
        w = 1.0 + 0.5 * np.sin(2.0 * t)
        v = np.stack([-w * p[:, 1], w * p[:, 0], 0.3 + 0 * p[:, 0]], axis=1)
        a = numpy_to_vtk(np.ascontiguousarray(v), deep=1)
        a.SetName("velocity")
        img.GetPointData().SetVectors(a)
        writer = vtkXMLImageDataWriter()
        writer.SetFileName(os.path.join(tmp, "field_%02d.vti" % k))
        writer.SetInputData(img)
        writer.Write()
        pvd.write('<DataSet timestep="%r" part="0" file="field_%02d.vti"/>\n' % (t, k))
    pvd.write("</Collection>\n</VTKFile>\n")
failures = []


def fail(msg):
    print("FAILED:", msg)
    failures.append(msg)


def run(ranks):
    prefix = os.path.join(tmp, "streak-%d" % ranks)
    for name in os.listdir(tmp):
        if name.startswith("streak-%d-" % ranks):
            os.remove(os.path.join(tmp, name))
    cmd = [pvbatch, os.path.join(here, "MPIStreak.py"), plugin, tmp, prefix]
    if ranks > 1:
        cmd = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=240)
    text = r.stdout + r.stderr
    if r.returncode != 0 or "ERROR" in text or "ERR|" in text:
        fail("%d ranks: rc %d\n%s" % (ranks, r.returncode, text[-3000:]))
    lines = [l for l in text.splitlines() if l.startswith("RANK")]
    frames = []
    for f in range(FRAMES):
        pts, cells = [], 0
        for k in range(ranks):
            if not os.path.exists("%s-%d-%d.vtu" % (prefix, f, k)):
                continue  # an empty share
            rd = vtkXMLUnstructuredGridReader()
            rd.SetFileName("%s-%d-%d.vtu" % (prefix, f, k))
            rd.Update()
            o = rd.GetOutput()
            cells += o.GetNumberOfCells()
            if o.GetNumberOfCells():
                ids = vtk_to_numpy(o.GetCells().GetConnectivityArray())
                pts.append(vtk_to_numpy(o.GetPoints().GetData())[ids])
        frames.append((np.concatenate(pts) if pts else np.zeros((0, 3)), cells))
    return frames, lines


serial, _ = run(1)
parallel, lines = run(2)
for f in range(FRAMES):
    (a, n1), (b, n2) = serial[f], parallel[f]
    if f > 0 and n1 == 0 or n1 != n2 or a.shape != b.shape:
        fail("frame %d tets: serial %d, 2 ranks %d" % (f, n1, n2))
        continue
    diff = np.abs(a - b).max() if len(a) else 0.0
    print("frame %d: serial %d tets, 2 ranks %d tets, largest vertex difference %.3g" % (
        f, n1, n2, diff))
    if not diff <= 1e-12:
        fail("frame %d: 2 ranks differ from serial by %g" % (f, diff))
actions = {}
samples = {}
for l in lines:
    w = l.split()
    rank, frame = int(w[1]), int(w[3])
    samples[rank] = max(samples.get(rank, 0), int(w[5]))
    actions[(rank, frame)] = int(w[7])
print("2 ranks: StreakAction by (rank, frame) %s" % sorted(actions.items()))
if any(actions.get((r, f)) != (2 if f == 0 else 1) for r in (0, 1) for f in range(FRAMES)):
    fail("2 ranks: every frame after the first must advance on every rank: %s" % actions)
if len(samples) != 2 or min(samples.values()) <= 0:
    fail("each rank must sample its piece of the field: %s" % samples)
if failures:
    sys.exit(1)
print("OK")
