"""Distributed flow volumes: strong scaling, traffic and memory per rank.

Runs Benchmarks/mpi_case.py under pvbatch serially and under mpirun on 2 (and,
oversubscribed, 3 and 4) ranks, for the tornado (an analytic 96^3 field) and
the combustor (PLOT3D, when the data folder is there), and prints a table:
flow-volume time and speed-up, VTK's parallel stream tracer (vtkPStreamTracer)
from about as many seed points in the same run, exchanges and bytes per layer
and per rank, samples per rank, peak memory per rank. The machine has 2
cores: beyond 2 ranks the figures show correctness and traffic, not speed.

    python3 Benchmarks/bench_mpi.py --plugin <FlowVolumes.so> [--data <folder>]
        [--ranks 1 2 3 4] [--threads T] [--markdown <file>] [--plot <png>]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
p = argparse.ArgumentParser()
p.add_argument("--plugin", required=True)
p.add_argument("--data", default=os.path.join(here, "..", "..", "shared", "data"))
p.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 3, 4])
p.add_argument("--cases", nargs="+", default=["tornado", "combustor"])
p.add_argument("--threads", type=int, default=0,
               help="threads per rank for the filter (0: all cores, as by default)")
p.add_argument("--markdown")
p.add_argument("--plot")
args = p.parse_args()

pvbatch = shutil.which("pvbatch")
mpirun = shutil.which("mpirun") or shutil.which("mpiexec")
tmp = tempfile.mkdtemp(prefix="fv-mpi-")
rows = []
for case in args.cases:
    if case == "combustor" and not os.path.isfile(os.path.join(args.data, "combustor", "combxyz.bin")):
        print("combustor: no data in %s, skipped" % args.data)
        continue
    for n in args.ranks:
        prefix = os.path.join(tmp, "%s-%d" % (case, n))
        cmd = [pvbatch, os.path.join(here, "mpi_case.py"), args.plugin, case, prefix, args.data]
        env = dict(os.environ, FLOWVOLUMES_BENCH_THREADS=str(args.threads))
        if n > 1:
            cmd = [mpirun, "--allow-run-as-root", "--oversubscribe", "-x",
                   "FLOWVOLUMES_BENCH_THREADS", "-np", str(n)] + cmd
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=900, env=env)
        out = r.stdout + r.stderr
        if r.returncode != 0 or "DONE" not in out:
            print(out)
            sys.exit("%s on %d ranks failed" % (case, n))
        times = {l.split()[1]: float(l.split()[2]) for l in out.splitlines() if l.startswith("TIME")}
        ranks = [json.load(open("%s-%d.json" % (prefix, k))) for k in range(n)]
        r0 = ranks[0]
        row = dict(case=case, ranks=n, fv=times["flowvolume"], tracer=times["streamtracer"],
                   field=times["field"], tets=sum(x["Tets"] for x in ranks),
                   exchanges=r0.get("CollectiveExchanges", 0),
                   reductions=r0.get("CollectiveReductions", 0),
                   points=r0.get("CollectivePoints", 0), first=r0.get("CollectiveFirstTry", 0),
                   bytes=r0.get("CollectiveBytes", 0),
                   samples=[x.get("LocalSamples", x.get("VelocityEvaluations", 0)) for x in ranks],
                   rss=[x["PeakRSSKiB"] / 1024.0 for x in ranks],
                   fieldmem=[x["FieldKiB"] / 1024.0 for x in ranks],
                   outmem=[x["OutputKiB"] / 1024.0 for x in ranks],
                   share=[x["Tets"] for x in ranks], layers=r0["Layers"])
        rows.append(row)
        print("%s, %d ranks: flow volume %.2f s, stream tracer %.2f s, %d tets" % (
            case, n, row["fv"], row["tracer"], row["tets"]), flush=True)

lines = ["| field | ranks | flow volume (s) | speed-up | stream tracer (s) | speed-up | "
         "exchanges / layer | answered first try | bytes / layer / rank | samples per rank | "
         "tets per rank | field piece (MiB) | flow volume share (MiB) | "
         "peak memory (MiB) |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
for row in rows:
    base = [r for r in rows if r["case"] == row["case"] and r["ranks"] == 1][0]
    L = row["layers"]
    lines.append("| %s | %d | %.2f | %.2f | %.2f | %.2f | %s | %s | %s | %s | %s | %s | %s | %s |" % (
        row["case"], row["ranks"], row["fv"], base["fv"] / row["fv"], row["tracer"],
        base["tracer"] / row["tracer"],
        "%.0f" % (row["exchanges"] / L) if row["exchanges"] else "-",
        "%.1f %%" % (100.0 * row["first"] / row["points"]) if row["points"] else "-",
        "%.0f k" % (row["bytes"] / L / 1e3) if row["bytes"] else "-",
        " / ".join(str(s) for s in row["samples"]),
        " / ".join(str(s) for s in row["share"]),
        " / ".join("%.1f" % m for m in row["fieldmem"]),
        " / ".join("%.1f" % m for m in row["outmem"]),
        " / ".join("%.0f" % m for m in row["rss"])))
table = "\n".join(lines)
print()
print(table)
if args.markdown:
    with open(args.markdown, "w") as f:
        f.write(table + "\n")
if args.plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for case in sorted(set(r["case"] for r in rows)):
        rs = [r for r in rows if r["case"] == case]
        ax.plot([r["ranks"] for r in rs], [r["fv"] for r in rs], "o-", label="%s: flow volume" % case)
        ax.plot([r["ranks"] for r in rs], [r["tracer"] for r in rs], "s--",
                label="%s: vtkPStreamTracer" % case)
    ax.axvline(2.5, color="grey", lw=0.8)
    ax.text(2.6, ax.get_ylim()[1] * 0.9, "oversubscribed\n(2 cores)", fontsize=8, va="top")
    ax.set_xlabel("MPI ranks")
    ax.set_ylabel("time (s)")
    ax.set_xticks(sorted(set(r["ranks"] for r in rows)))
    ax.legend(fontsize=7)
    ax.set_title("Strong scaling on 2 cores (pvbatch, %s)" % (
        "%d thread per rank" % args.threads if args.threads else "all cores per rank"))
    fig.tight_layout()
    fig.savefig(args.plot, dpi=110)
shutil.rmtree(tmp)
