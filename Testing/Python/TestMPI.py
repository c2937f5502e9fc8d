"""The filter in a parallel pvbatch run (mpirun -np 2) against the same
script run serially:
- a field held by one rank (the Analytic Flow source): the same flow volume
  (tets, points, bounds), and no error on the rank without a piece;
- a field distributed over the ranks: a warning that advection stops at
  piece boundaries (advection across pieces is not implemented yet).

    python3 TestMPI.py <pvbatch> <mpirun> <FlowVolumes.so>
"""
import os
import subprocess
import sys

pvbatch, mpirun, plugin = sys.argv[1:4]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "MPIFlowVolume.py")


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=240)
    out = r.stdout + r.stderr
    result = [l for l in out.splitlines() if l.startswith("RESULT")]
    if r.returncode != 0 or not result:
        print(out)
        print("FAILED: %s (rc %d)" % (" ".join(cmd), r.returncode))
        sys.exit(1)
    return result[0].split()[1:], out


def fail(msg):
    print("FAILED:", msg)
    sys.exit(1)


par = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", pvbatch, script, plugin]
ser = [pvbatch, script, plugin]
for case in ("one-rank-field", "distributed-field"):
    s, _ = run(ser + [case])
    p, out = run(par + [case])
    print("%s: serial %s, 2 ranks %s" % (case, s[:2], p[:2]))
    errors = [l for l in out.splitlines() if "ERR|" in l]
    if errors:
        fail("%s: errors in the parallel run:\n%s" % (case, "\n".join(errors)))
    if case == "one-rank-field":
        if s[:2] != p[:2] or any(abs(float(a) - float(b)) > 1e-9 for a, b in zip(s[2:], p[2:])):
            fail("one-rank field: the parallel flow volume differs from the serial one")
    elif "distributed over 2 ranks" not in out:
        fail("distributed field: no warning")
print("OK")
