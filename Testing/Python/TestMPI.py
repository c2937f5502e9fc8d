"""Distributed flow volumes: one case in a serial pvbatch run and on 2 and 3
MPI ranks (pvbatch under mpirun), every field split over the ranks by
ParaView itself (MPIFlowVolume.py builds the pipelines).

Checks, against the serial run:
- the tets of all ranks, in rank order, are the serial tets: same count,
  vertex positions within 1e-12 of the extent (relative), every rank holds a
  share;
- the counts (velocity evaluations, sub-steps, splits, stopped vertices, ...)
  are the serial ones, and the flow volume really crossed pieces (at least
  two ranks sampled the field);
- no error on any rank;
- tornado: the smoke image through ParaView's parallel compositing equals
  the serial image (at most 1% of the pixels beyond 2/255, mean below
  0.5/255, and the smoke is there);
- tetra: an unstructured grid of tetrahedra spread cell by cell over the
  ranks (the walk through face neighbours on each piece);
- gap (3 ranks): the last rank holds no piece of the field, yet takes part
  and holds its share of the tets; the seed is centred on the boundary plane
  between the first two pieces;
- dense: the tornado in 30 thin layers with DOPRI5 across them (dense
  output, each particle's last step kept from layer to layer): the same
  tets and counts as serial;
- pvserver: the tornado again, built and rendered by a pvpython client
  connected to `mpirun -np 2 pvserver` (the GUI's set-up): same tets, same
  image.

    python3 TestMPI.py <pvbatch> <mpirun> <FlowVolumes.so> <temporary dir> <case> [data folder]
"""
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

pvbatch, mpirun, plugin, tmp, case = sys.argv[1:6]
data = sys.argv[6] if len(sys.argv) > 6 else ""
os.makedirs(tmp, exist_ok=True)
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "MPIFlowVolume.py")
pvpython = os.path.join(os.path.dirname(pvbatch), "pvpython")


def mpi(ranks):
    """mpirun on `ranks` ranks (Open MPI as root, more ranks than cores)."""
    return [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)]


def fail(msg):
    print("FAILED:", msg)
    sys.exit(1)


if case == "combustor" and not os.path.isfile(os.path.join(data, "combustor", "combxyz.bin")):
    print("SKIPPED: the combustor data is not in '%s'" % data)
    sys.exit(0)


def run(ranks, extra=(), server=False):
    prefix = os.path.join(tmp, "%s-%d%s" % (case, ranks, "-server" if server else ""))
    for f in os.listdir(tmp):
        if f.startswith(os.path.basename(prefix) + "-"):
            os.remove(os.path.join(tmp, f))
    kind = "tornado" if case == "pvserver" else case
    cmd = [pvbatch, script, plugin, kind, prefix] + ([data] if case == "combustor" else [])
    cmd += list(extra)
    env = dict(os.environ)
    proc = None
    if server:
        proc, port, sout = start_server(ranks)
        env["FLOWVOLUMES_CONNECT"] = "localhost:%d" % port
        cmd[0] = pvpython
    elif ranks > 1:
        cmd = mpi(ranks) + cmd
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=240, env=env)
    finally:
        if proc:
            proc.terminate()
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
    out = r.stdout + r.stderr
    if proc:
        out += sout.read()
    if r.returncode != 0 or "RESULT" not in out:
        print(out)
        fail("%s (rc %d)" % (" ".join(cmd), r.returncode))
    errors = [l for l in out.splitlines() if "ERR|" in l]
    if errors:
        fail("%d ranks: errors:\n%s" % (ranks, "\n".join(errors)))
    return prefix, out


def start_server(ranks):
    """mpirun -np ranks pvserver on a free port; returns it once it listens."""
    import socket
    import tempfile
    import time
    with socket.socket() as s:
        s.bind(("localhost", 0))
        port = s.getsockname()[1]
    log = tempfile.TemporaryFile(mode="w+")
    proc = subprocess.Popen(mpi(ranks) + [os.path.join(os.path.dirname(pvbatch), "pvserver"),
                                          "--server-port=%d" % port],
                            stdout=log, stderr=subprocess.STDOUT, text=True)
    for _ in range(600):
        log.seek(0)
        if "Accepting connection" in log.read():
            break
        if proc.poll() is not None:
            log.seek(0)
            print(log.read())
            fail("pvserver did not start")
        time.sleep(0.1)
    else:
        proc.kill()
        fail("pvserver did not start listening")
    log.seek(0, 2)
    return proc, port, log


def load(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    fd = g.GetFieldData()
    counts = {}
    for i in range(fd.GetNumberOfArrays()):
        a = fd.GetArray(i)
        if a is not None and a.GetNumberOfTuples() == 1 and a.GetNumberOfComponents() == 1:
            counts[fd.GetArrayName(i)] = int(a.GetTuple1(0))
    if g.GetNumberOfCells() == 0:
        return np.zeros((0, 12)), counts
    pts = vtk_to_numpy(g.GetPoints().GetData()).astype(float)
    conn = vtk_to_numpy(g.GetCells().GetConnectivityArray()).reshape(-1, 4)
    return pts[conn].reshape(len(conn), 12), counts


def shares(prefix, ranks):
    parts = [load("%s-%d.vtu" % (prefix, r)) for r in range(ranks)]
    return np.concatenate([p[0] for p in parts]), [p[1] for p in parts], [len(p[0]) for p in parts]


def image(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(int)


if case == "gap":
    # The parallel run first: it says how ParaView split the field.
    prefix3, out3 = run(3)
    ext = {}
    for l in out3.splitlines():
        if l.startswith("PIECE"):
            w = [int(v) for v in l.split()[1:]]
            ext[w[0]] = w[1:]
    if sorted(ext) != [0, 1, 2]:
        fail("gap: the pieces were not printed: %s" % ext)
    if ext[0][5] != 7 or ext[1][4] != 7:
        fail("gap: the split is not at z index 7 as the seed assumes: %s" % ext)
    prefix1, _ = run(1, [str(v) for e in (ext[0], ext[1]) for v in e])
    runs = [(3, prefix3)]
elif case == "pvserver":
    prefix1, _ = run(1)
    runs = [(2, run(2, server=True)[0])]
else:
    prefix1, _ = run(1)
    runs = [(n, run(n)[0]) for n in (2, 3)]

serial, (scount,), _ = shares(prefix1, 1)
if len(serial) < 500:
    fail("%s: the serial flow volume is too small to test anything (%d tets)" % (case, len(serial)))
scale = np.abs(serial).max()
for n, prefix in runs:
    tets, counts, sizes = shares(prefix, n)
    print("%s, %d ranks: %d tets (serial %d), shares %s" % (case, n, len(tets), len(serial), sizes))
    if tets.shape != serial.shape:
        fail("%s, %d ranks: %d tets, serial %d" % (case, n, len(tets), len(serial)))
    diff = np.abs(tets - serial).max() / scale
    print("  vertex positions: max difference %.3g of the extent" % diff)
    if not diff <= 1e-12:
        fail("%s, %d ranks: vertices differ from serial by %.3g" % (case, n, diff))
    if min(sizes) == 0:
        fail("%s, %d ranks: a rank holds no tets: %s" % (case, n, sizes))
    for c in counts:
        for k, v in scount.items():
            if c.get(k) != v:
                fail("%s, %d ranks: %s = %s, serial %s" % (case, n, k, c.get(k), v))
    local = [c.get("LocalSamples", 0) for c in counts]
    print("  samples taken per rank: %s of %d; exchanges %d, %d bytes sent per rank" % (
        local, counts[0]["CollectivePoints"], counts[0]["CollectiveExchanges"],
        counts[0]["CollectiveBytes"]))
    if sum(1 for s in local if s > 0) < 2:
        fail("%s, %d ranks: the flow volume did not cross pieces (samples %s)" % (case, n, local))
    if case == "gap" and local[2] != 0:
        fail("gap: the rank without a piece sampled the field")
    if case in ("tornado", "pvserver"):
        a, b = image(prefix1 + ".png"), image(prefix + ".png")
        d = abs(a - b).max(axis=1)
        lit = int((a[:, :3].sum(axis=1) > 30).sum())
        off = int((d > 2).sum())
        print("  image: max difference %d/255, mean %.3f/255, %d of %d pixels beyond 2/255 "
              "(%d smoke pixels)" % (d.max(), d.mean(), off, len(d), lit))
        # The smoke must survive parallel compositing (depth compositing
        # dropped it all: a black image).
        if lit < 1000 or d.mean() > 0.5 or off > 0.01 * len(d):
            fail("tornado, %d ranks: the parallel image differs from the serial one" % n)
print("OK")
