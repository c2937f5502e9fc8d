"""Draws docs/images/architecture.png, the map of docs/architecture.md:

    python3 docs/make_architecture.py

The rooms (boxes) by layer, and the data's way through them (arrows).
"""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyBboxPatch  # noqa: E402

BANDS = [  # (title, bottom, top, colour)
    ("ParaView GUI (Plugin/)", 8.75, 10.1, "#e8e0f4"),
    ("Filters module, VTK side", 5.95, 8.6, "#dceefa"),
    ("Core (Filters/, VTK-free: only vtkSMPTools)", 3.15, 5.8, "#e2f3df"),
    ("Output and drawing: FlowVolumeOutput (Filters), the representation (Plugin/), "
     "the Rendering module", 0.35, 3.0, "#fbe8d6"),
]
H = 0.95  # box height
ROWS = [9.0, 7.25, 6.1, 4.45, 3.3, 1.65, 0.5]  # bottoms of the box rows, top to bottom
BOXES = {  # name: (x, row, width, lines)
    "xml": (6.3, 0, 3.0, ["FlowVolumesFilters.xml", "filter proxy, seed sphere widget"]),
    "dsfield": (0.2, 1, 3.2, ["DataSetField", "Structured / Locator / Composite", "fields; cell checks"]),
    "prepared": (3.6, 1, 2.5, ["PreparedField", "input kept between runs"]),
    "filter": (6.3, 1, 3.0, ["vtkFlowVolumeFilter", "RequestData: named steps"]),
    "seedpd": (9.5, 1, 2.3, ["SeedPolyData", "vtkPolyData <-> S0"]),
    "parallel": (6.3, 2, 3.0, ["Parallel", "ParallelContext, MPI glue"]),
    "field": (0.2, 3, 2.2, ["Field", "CollectiveField"]),
    "integ": (2.6, 3, 2.1, ["Integrator", "RK4 / DOPRI5"]),
    "direction": (9.6, 4, 2.2, ["Direction", "upstream: -v, joined"]),
    "pool": (4.9, 3, 2.3, ["ParticlePool", "CollectiveAdvection"]),
    "front": (7.4, 3, 2.0, ["Front", "edges, refinement"]),
    "seed": (9.6, 3, 2.2, ["Seed", "disk, checks, orient"]),
    "builder": (0.2, 4, 7.0, ["Builder::Run", "drives steps 1-6 of every layer; one warning report"]),
    "layer": (7.4, 4, 2.0, ["Layer", "prisms -> tets"]),
    "output": (7.4, 5, 2.0, ["Output", "buffers -> VTK arrays"]),
    "rep": (9.6, 5, 2.2, ["Representation", "ParaView's smoke view"]),
    "comp": (0.2, 6, 2.0, ["Compositor", "depth copy, resolve"]),
    "program": (2.4, 6, 2.2, ["SmokeProgram", "3 modes, uniforms"]),
    "buffers": (4.8, 6, 2.2, ["MeshBuffers", "GPU geometry"]),
    "tetmesh": (7.2, 6, 2.2, ["TetMesh", "GL-free: check, orient"]),
    "mapper": (9.6, 6, 2.2, ["vtkFlowVolumeMapper", "Render: short steps"]),
    "ray": (0.2, 5, 3.4, ["vtkFlowVolumeRayIntegrator", "exact CPU reference of the smoke"]),
}
ARROWS = [  # the data's way
    ("xml", "filter"), ("filter", "prepared"), ("prepared", "dsfield"), ("dsfield", "field"),
    ("seedpd", "seed"), ("field", "integ"), ("integ", "pool"), ("pool", "front"), ("seed", "front"),
    ("front", "layer"), ("layer", "output"), ("output", "rep"), ("rep", "mapper"),
    ("mapper", "tetmesh"), ("tetmesh", "buffers"), ("buffers", "program"), ("program", "comp"),
]
CALLS = [  # who drives whom (dashed)
    ("filter", "parallel"), ("filter", "builder"), ("filter", "seed"), ("builder", "pool"),
    ("builder", "front"), ("builder", "layer"), ("filter", "direction"),
]


def centre(name):
    x, row, w, _ = BOXES[name]
    return x + w / 2, ROWS[row] + H / 2


def edge_point(name, towards):
    """Where the line from the box's centre to `towards` leaves the box."""
    x, row, w, _ = BOXES[name]
    cx, cy = centre(name)
    dx, dy = towards[0] - cx, towards[1] - cy
    sx = (w / 2) / abs(dx) if dx else float("inf")
    sy = (H / 2) / abs(dy) if dy else float("inf")
    s = min(sx, sy)
    return cx + s * dx, cy + s * dy


def main():
    fig, ax = plt.subplots(figsize=(12, 10.4))
    ax.set_xlim(0, 12)
    ax.set_ylim(-0.1, 10.2)
    ax.axis("off")
    for title, bottom, top, colour in BANDS:
        ax.add_patch(FancyBboxPatch((0.05, bottom), 11.9, top - bottom, boxstyle="round,pad=0.02",
                                    fc=colour, ec="#999999", lw=0.8))
        ax.text(0.15, top - 0.17, title, fontsize=10.5, weight="bold", va="center")
    for name, (x, row, w, lines) in BOXES.items():
        y = ROWS[row]
        ax.add_patch(FancyBboxPatch((x, y), w, H - 0.1, boxstyle="round,pad=0.03", fc="white",
                                    ec="#333333", lw=1.0))
        for k, line in enumerate(lines):
            ax.text(x + w / 2, y + H - 0.27 - 0.24 * k, line, ha="center", va="center",
                    fontsize=10 if k == 0 else 8.5, weight="bold" if k == 0 else "normal",
                    family="monospace" if k == 0 else "sans-serif")
    for a, b in CALLS:
        p, q = edge_point(a, centre(b)), edge_point(b, centre(a))
        ax.annotate("", xy=q, xytext=p, arrowprops=dict(arrowstyle="-|>", color="#777777", lw=1.0,
                                                        ls="--", shrinkA=2, shrinkB=2))
    for a, b in ARROWS:
        p, q = edge_point(a, centre(b)), edge_point(b, centre(a))
        ax.annotate("", xy=q, xytext=p, arrowprops=dict(arrowstyle="-|>", color="#c0392b", lw=1.6,
                                                        shrinkA=2, shrinkB=2))
    ax.text(6.0, 0.05, "red: the data's way: input -> Field (the sampler) -> Integrator -> particles "
            "-> Front -> Layer -> Output -> mapper -> pixels;  grey dashed: calls", ha="center",
            fontsize=9, color="#c0392b")
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "images", "architecture.png")
    fig.savefig(out, dpi=90, bbox_inches="tight")
    print(out)


if __name__ == "__main__":
    main()
