"""A path volume of a time series on 2 MPI ranks equals the serial one
(issue 15 item 9): the .pvd series of TestPVTimeSeries.py's field (a
rotation whose rate is linear in time) read by ParaView's PVD reader under
pvbatch, serial and `mpirun -np 2` (the image split over the ranks by the
reader, sampled collectively, the steps walked by both ranks alike). The
tets of the ranks in rank order must be the serial tets (points within
1e-12), each rank must have sampled its piece, and no rank may report an
error. The same for a remeshed series (17^3 points, then 14^3 from
t = 1.2 on), whose pieces part at other planes in later steps: each step is
sampled collectively, so a point in one rank's piece at one step and in the
other's at the next is still answered.

    python3 TestMPITimeSeries.py <pvbatch> <mpirun> <FlowVolumes.so> <temporary dir>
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
TIMES = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]


def write_series(series, later):
    """TIMES as .vti files with a .pvd index; from t = 1.2 on with later^3 points."""
    with open(os.path.join(tmp, series + ".pvd"), "w") as pvd:
        pvd.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n')
        for k, t in enumerate(TIMES):
            n = 17 if t < 1.2 else later
            h = 2.0 / (n - 1)
            img = vtkImageData()
            img.SetDimensions(n, n, n)
            img.SetOrigin(-1, -1, -1)
            img.SetSpacing(h, h, h)
            p = -1.0 + h * np.indices((n, n, n)).reshape(3, -1)[::-1].T
            w = 1.0 + 0.5 * t
            v = np.stack([-w * p[:, 1], w * p[:, 0], 0.2 + 0 * p[:, 0]], axis=1)
            a = numpy_to_vtk(np.ascontiguousarray(v), deep=1)
            a.SetName("velocity")
            img.GetPointData().SetVectors(a)
            writer = vtkXMLImageDataWriter()
            writer.SetFileName(os.path.join(tmp, "%s_%02d.vti" % (series, k)))
            writer.SetInputData(img)
            writer.Write()
            pvd.write('<DataSet timestep="%r" part="0" file="%s_%02d.vti"/>\n' % (t, series, k))
        pvd.write("</Collection>\n</VTKFile>\n")


write_series("field", 17)
write_series("remeshed", 14)
failures = []


def fail(msg):
    print("FAILED:", msg)
    failures.append(msg)


def run(ranks, series):
    prefix = os.path.join(tmp, "path-%s-%d" % (series, ranks))
    cmd = [pvbatch, os.path.join(here, "MPITimeSeries.py"), plugin, tmp, prefix, series + ".pvd"]
    if ranks > 1:
        cmd = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=240)
    text = r.stdout + r.stderr
    if r.returncode != 0 or "ERROR" in text:
        fail("%d ranks: rc %d\n%s" % (ranks, r.returncode, text[-3000:]))
    lines = sorted(l for l in text.splitlines() if l.startswith("RANK"))
    print("%d ranks:\n  %s" % (ranks, "\n  ".join(lines)))
    pts, cells = [], 0
    for k in range(ranks):
        rd = vtkXMLUnstructuredGridReader()
        rd.SetFileName("%s-%d.vtu" % (prefix, k))
        rd.Update()
        o = rd.GetOutput()
        cells += o.GetNumberOfCells()
        if o.GetNumberOfCells():
            ids = vtk_to_numpy(o.GetCells().GetConnectivityArray())
            pts.append(vtk_to_numpy(o.GetPoints().GetData())[ids])
    return (np.concatenate(pts) if pts else np.zeros((0, 3))), cells, lines


for series in ("field", "remeshed"):
    serial, n1, _ = run(1, series)
    parallel, n2, lines = run(2, series)
    if n1 == 0 or n1 != n2 or serial.shape != parallel.shape:
        fail("%s: tets: serial %d, 2 ranks %d" % (series, n1, n2))
    else:
        diff = np.abs(serial - parallel).max()
        print("%s: serial %d tets, 2 ranks %d tets, largest vertex difference %.3g" %
              (series, n1, n2, diff))
        if not diff <= 1e-12:
            fail("%s: 2 ranks differ from serial by %g" % (series, diff))
    samples = [int(l.split()[3]) for l in lines]
    if len(samples) != 2 or min(samples) <= 0:
        fail("%s: each rank must sample its piece of the field: %s" % (series, lines))
if failures:
    sys.exit(1)
print("OK")
