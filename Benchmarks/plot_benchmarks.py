"""Plots of the benchmark tables recorded in docs/benchmarks.md and
docs/rendering.md (matplotlib, Debian's python3-matplotlib):

    /usr/bin/python3 Benchmarks/plot_benchmarks.py [filter] [mapper]

Writes docs/images/bench-filter.png and docs/images/bench-mapper.png (only
those named, when any are).
"""
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
docs = os.path.join(root, "docs")


def tables(path):
    """Markdown tables of a file: (heading above, rows as lists of cells)."""
    out, heading, rows = [], "", None
    for line in open(path, encoding="utf-8"):
        if line.startswith("#"):
            heading = line.strip("# \n")
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if rows is None:
                rows = []
            if not set("".join(cells)) <= set("-: "):
                rows.append(cells)
        elif rows is not None:
            out.append((heading, rows))
            rows = None
    if rows:
        out.append((heading, rows))
    return out


which = set(sys.argv[1:]) or {"filter", "mapper"}


def plot_filter():
    """docs/images/bench-filter.png: point-steps/s of the filter and of
    vtkStreamTracer's best, per case."""
    labels, ours, peer = [], [], []
    for heading, rows in tables(os.path.join(docs, "benchmarks.md")):
        if not rows or rows[0][:2] != ["tool", "time (s)"]:
            continue
        rate = {r[0]: float(r[3]) for r in rows[1:]}
        m = re.search(r"(\d+) per layer", heading)
        kind = "image" if "image" in heading else "unstructured"
        labels.append("%s\n%s RK4/layer" % (kind, m.group(1) if m else "?"))
        ours.append(next(v for k, v in rate.items() if k.startswith("vtkFlowVolumeFilter")))
        peer.append(max(v for k, v in rate.items() if k.startswith("vtkStreamTracer")))
    fig, ax = plt.subplots(figsize=(7, 3.6))
    x = range(len(labels))
    ax.bar([i - 0.2 for i in x], ours, 0.4, label="vtkFlowVolumeFilter (whole flow volume)")
    ax.bar([i + 0.2 for i in x], peer, 0.4, label="vtkStreamTracer (best backend)")
    for i, (a, b) in enumerate(zip(ours, peer)):
        ax.text(i, max(a, b) * 1.15, "%.1fx" % (a / b), ha="center", fontsize=8)
    ax.set_yscale("log")
    ax.set_ylabel("RK4 point-steps / s")
    ax.set_xticks(list(x))
    ax.set_xticklabels(labels, fontsize=8)
    ax.set_ylim(top=max(ours) * 4)
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title("Advection speed, same seeds and steps, same run (2 cores, no GPU)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "images", "bench-filter.png"), dpi=110)



def plot_mapper():
    """docs/images/bench-mapper.png: frame time against tets, per renderer."""
    series = {}
    for heading, rows in tables(os.path.join(docs, "rendering.md")):
        if not rows or rows[0][:2] != ["tets", "renderer"]:
            continue
        for r in rows[1:]:
            name = r[1].replace("vtkFlowVolumeMapper ", "").replace("vtkOpenGLProjectedTetrahedraMapper", "VTK PT")
            # "frame (s)" or "frame (s), min / median / max": the median.
            cells = r[2].split("/")
            series.setdefault(name, []).append((int(r[0]), float(cells[len(cells) // 2])))
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    for name, pts in sorted(series.items()):
        pts.sort()
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=name)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("tetrahedra")
    ax.set_ylabel("frame time (s), 800x600")
    ax.set_title("Smoke rendering, same tets and window, same run (llvmpipe, 2 cores)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "images", "bench-mapper.png"), dpi=110)


if "filter" in which:
    plot_filter()
    print("wrote docs/images/bench-filter.png")
if "mapper" in which:
    plot_mapper()
    print("wrote docs/images/bench-mapper.png")
