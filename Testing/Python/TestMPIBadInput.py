"""Bad input in a parallel run: every case of MPIBadInputCases.py on 2 MPI
ranks (pvbatch --symmetric under mpirun), each rank with its own data.

Checks:
- the run ends within the time limit (a rank left behind in a collective
  operation hangs: the old code did on a seed held by one rank only);
- every rank wrote its result, and every rank reports the same errors;
- a case that must fail fails on every rank with an empty output, and its
  message names the cause;
- a case that must work gives, summed over the ranks, the tets of the
  reference run (the field distributed, the whole seed on every rank), with
  no error; a 2D field distributed with SlabThickness gives the tets of the
  same field whole on every rank.

Also the exact pipeline of the report: a seed from Sphere ->
RedistributeDataSet -> ExtractSurface (every rank holds a different part,
with the same counts) through ParaView's proxies on 2 ranks
(MPIDistributedSeed.py): the seed used must be the serial one (points and
triangles) and the flow volume built (its vertex order follows the gathered
seed, so its refinement may differ from serial by a few tets: within 1%).

    python3 TestMPIBadInput.py <pvbatch> <mpirun> <python dir> <temporary dir> <FlowVolumes.so>
"""
import json
import os
import re
import subprocess
import sys

pvbatch, mpirun, pydir, tmp, plugin = sys.argv[1:6]
os.makedirs(tmp, exist_ok=True)
for f in os.listdir(tmp):
    if f.endswith(".json"):
        os.remove(os.path.join(tmp, f))
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "MPIBadInputCases.py")
RANKS, LIMIT = 2, 240

# case: None (must work like the reference) or words its error must contain.
CASES = {
    "reference": None,
    "distributed_seed": None,
    "seed_on_one_rank": None,
    "seed_mixed": None,
    "points_no_cells": None,
    "no_field": "no rank holds a point and a cell",
    "nan_tolerance": "AbsoluteTolerance",
    "bad_array_one_rank": "rank 1: Cannot use the input as a vector field",
    "bad_seed_id_one_rank": "rank 1: The seed source's cell",
    "all_nan": "NaN or infinite",
    "seed_outside": "outside the field",
    "huge_seed": "Out of memory",
    "flat_field": "no thickness",
    "slab_whole": ("like", None),
    "slab_pieces": ("like", "slab_whole"),
}

cmd = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(RANKS), pvbatch,
       "--symmetric", script, pydir, tmp]
try:
    proc = subprocess.run(cmd, timeout=LIMIT, capture_output=True, text=True)
except subprocess.TimeoutExpired as e:
    print((e.stdout or b"")[-3000:] if isinstance(e.stdout, bytes) else (e.stdout or "")[-3000:])
    print("FAILED: the parallel run did not end within %d s (a rank hangs)" % LIMIT)
    sys.exit(1)
if proc.returncode != 0:
    print(proc.stdout[-3000:], proc.stderr[-3000:])
    print("FAILED: mpirun exited with %d" % proc.returncode)
    sys.exit(1)

failures = []
results = {}
for case, expect in CASES.items():
    per_rank = []
    for r in range(RANKS):
        path = os.path.join(tmp, "%s-%d.json" % (case, r))
        if not os.path.isfile(path):
            failures.append("%s: rank %d wrote no result" % (case, r))
            break
        with open(path) as f:
            per_rank.append(json.load(f))
    if len(per_rank) != RANKS:
        continue
    results[case] = per_rank
    # The message without VTK's "ERROR: In file, line N / class (address):".
    errs = [" | ".join(re.sub(r"(?s)^.*?\(0x[0-9a-f]+\): ", "", e).strip() for e in p["errors"])
            for p in per_rank]
    cells = sum(p["cells"] for p in per_rank)
    slowest = max(p["seconds"] for p in per_rank)
    print("%-22s cells %6d  %5.2f s  errors: %s" % (case, cells, slowest, errs[0][:150]))
    if len(set(errs)) != 1:
        failures.append("%s: the ranks report different errors: %s" % (case, errs))
    if isinstance(expect, tuple):
        # Works, with the tets of the case named (any, when None).
        ref = sum(p["cells"] for p in results[expect[1]]) if expect[1] else cells
        if errs[0] or cells != ref or cells == 0:
            failures.append("%s: expected %d tets and no error, got %d: %s" % (case, ref, cells, errs[0]))
    elif expect is None:
        ref = sum(p["cells"] for p in results["reference"])
        if errs[0] or cells != ref or cells == 0:
            failures.append("%s: expected %d tets and no error, got %d: %s" % (case, ref, cells, errs[0]))
    else:
        if expect not in errs[0] or any(p["cells"] or p["points"] for p in per_rank):
            failures.append("%s: expected an error with '%s' and an empty output, got %d cells: '%s'"
                            % (case, expect, cells, errs[0]))

# The report's pipeline through ParaView's proxies, serial and on 2 ranks.
seed_script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "MPIDistributedSeed.py")
found = {}
for ranks in (1, 2):
    prefix = [] if ranks == 1 else cmd[:5]
    try:
        p = subprocess.run(prefix + [pvbatch, seed_script, plugin], timeout=LIMIT,
                           capture_output=True, text=True)
    except subprocess.TimeoutExpired:
        failures.append("distributed seed pipeline: %d ranks did not end within %d s" % (ranks, LIMIT))
        continue
    lines = [l for l in p.stdout.splitlines() if l.startswith("RESULT")]
    if p.returncode != 0 or not lines:
        failures.append("distributed seed pipeline on %d ranks: rc %d, %s" % (ranks, p.returncode,
                                                                               p.stdout[-1500:]))
        continue
    found[ranks] = [int(v) for v in lines[-1].split()[1:]]
    print("pipeline, %d rank(s): %d tets, seed %d points, %d triangles" % ((ranks,) + tuple(found[ranks])))
if len(found) == 2:
    (c1, p1, t1), (c2, p2, t2) = found[1], found[2]
    if (p1, t1) != (p2, t2) or c2 == 0 or abs(c2 - c1) > 0.01 * c1:
        failures.append("distributed seed pipeline: serial %s, 2 ranks %s" % (found[1], found[2]))

if failures:
    for f in failures:
        print("FAILED:", f)
    sys.exit(1)
print("%d cases on %d ranks: every rank returned the same answer" % (len(CASES), RANKS))
