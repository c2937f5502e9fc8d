"""Runs the filter and mapper benchmarks with two builds side by side, in
alternation in the same run, and prints every timed row of their tables with
min / median / max over the repeats for each build and the ratio of the
medians (after / before). The check that a refactoring did not change speed.

    xvfb-run -a python3 Scripts/compare-builds.py BEFORE_BUILD AFTER_BUILD [--repeats 3] [--quick] [--bench bench_mapper.py]

BEFORE_BUILD and AFTER_BUILD are build folders (their lib/python3/dist-packages
hold the flowvolumes modules). The benchmarks are this checkout's
Benchmarks/bench_filter.py and bench_mapper.py.
"""
import argparse
import os
import platform
import statistics
import subprocess
import sys

here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCHES = ["bench_filter.py", "bench_mapper.py"]


def timed_rows(text):
    """{(section, label): seconds} of every markdown table row with a time
    column (a header cell ending in "(s)", or "(s), min / median / max":
    then the median)."""
    rows, section, col = {}, "", None
    for line in text.splitlines():
        if line.startswith("## "):
            section, col = line[3:].strip(), None
        if not line.startswith("|") or line.startswith("|---"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        timed = [i for i, c in enumerate(cells) if c.endswith("(s)") or "(s), min / median / max" in c]
        if timed:
            col = timed[0]
            continue
        if col is not None and col < len(cells):
            try:
                parts = cells[col].split("/")
                rows[(section, " / ".join(cells[:col]))] = float(parts[len(parts) // 2])
            except ValueError:
                pass
    return rows


def run(bench, build, quick):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.join(build, "lib", "python3", "dist-packages")
    cmd = [sys.executable, os.path.join(here, "Benchmarks", bench)] + (["--quick"] if quick else [])
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("%s with %s failed:\n%s" % (bench, build, p.stderr[-3000:]))
    return timed_rows(p.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="the benchmarks' small sizes")
    ap.add_argument("--bench", action="append", choices=BENCHES, help="only these (default: both)")
    args = ap.parse_args()
    print("machine: %s, %d cores, load %s" % (platform.processor() or platform.machine(),
                                              os.cpu_count(), "%.2f %.2f %.2f" % os.getloadavg()))
    print("repeats: %d per build, alternating before/after" % args.repeats)
    for bench in args.bench or BENCHES:
        times = {"before": {}, "after": {}}
        for _ in range(args.repeats):
            for which in ("before", "after"):
                for key, t in run(bench, getattr(args, which), args.quick).items():
                    times[which].setdefault(key, []).append(t)
        print("\n## %s (seconds: min / median / max)" % bench)
        print("| section | row | before | after | after / before (medians) |")
        print("|---|---|---|---|---|")
        for key in times["before"]:
            b, a = times["before"][key], times["after"].get(key)
            if not a:
                continue
            stat = lambda v: "%.4g / %.4g / %.4g" % (min(v), statistics.median(v), max(v))
            ratio = statistics.median(a) / statistics.median(b) if statistics.median(b) > 0 else float("nan")
            print("| %s | %s | %s | %s | %.3f |" % (key[0], key[1], stat(b), stat(a), ratio))
    print("\nload after: %.2f %.2f %.2f" % os.getloadavg())
    return 0


if __name__ == "__main__":
    sys.exit(main())
