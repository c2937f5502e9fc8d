"""Frame time of the smoke beside a translucent plane in each depth-peeling
setting: ParaView's default (depth peeling with peeling for volumes, where
the smoke is split at the plane inside the peeling), depth peeling without
peeling for volumes, and no peeling (in the last two the mapper draws the
plane again to interleave the smoke with it: vtkFlowVolumeTranslucentProps);
the smoke with the plane hidden, no peeling, as the cost of the smoke alone;
VTK's projected tetrahedra in the same scenes and run.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a python3 Benchmarks/bench_translucent.py [--quick]
        [--mapper-only] [--rounds N]

Median frame time over renders with the camera turned between them (with
--rounds N: the least of N such medians, the scenes measured in turn, for a
loaded machine; the ratio to the peer of each round, min / median / max); the same tets (a flow volume of solid-body rotation),
window and plane. --mapper-only: no projected tetrahedra.
"""
import argparse

from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper

import fvbench

W, H, TAU, COLOR = 800, 600, 4.0, (1.0, 0.6, 0.2)


SETTINGS = (("on (+ volumes)", True, True), ("on, not for volumes", True, False),
            ("off", False, False), ("off, plane hidden", False, False))


def scene(grid, peer):
    rw, ren, mapper, vol = fvbench.offscreen_render(grid, W, H)
    mapper.SetTau(TAU)
    mapper.SetSmokeColor(*COLOR)
    if peer:
        vol.SetMapper(None)
        ren.RemoveVolume(vol)
        ren.AddVolume(fvbench.peer_volume(grid, TAU, COLOR))
    plane = vtkPlaneSource()
    plane.SetOrigin(-1.2, 0, -1.2)
    plane.SetPoint1(1.2, 0, -1.2)
    plane.SetPoint2(-1.2, 0, 1.2)
    pm = vtkPolyDataMapper()
    pm.SetInputConnection(plane.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(pm)
    actor.GetProperty().SetColor(0.2, 0.4, 1.0)
    actor.GetProperty().SetOpacity(0.5)
    ren.AddActor(actor)
    cam = ren.GetActiveCamera()
    cam.SetPosition(0.5, -3, 2)
    cam.SetFocalPoint(0, 0, 0)
    cam.SetViewUp(0, 0, 1)
    ren.ResetCamera()
    return rw, ren, actor


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--mapper-only", action="store_true")
    ap.add_argument("--rounds", type=int, default=1)
    args = ap.parse_args()
    peers = (False,) if args.mapper_only else (False, True)
    print("machine: %s; Mesa llvmpipe under Xvfb; %s at the start" % (fvbench.machine(), fvbench.load()))
    print("| tets | renderer | depth peeling | frame (s), least of the rounds' medians | "
          "ratio peer / ours (same setting), min / median / max over the rounds |")
    print("|---|---|---|---|---|")
    for n in ((10000,) if args.quick else (10000, 100000, 1000000)):
        grid = fvbench.rotation_volume(n)
        times = {}
        scenes = {}
        for peer in peers:
            for name, peel, volumes in SETTINGS:
                rw, ren, actor = scene(grid, peer)
                ren.SetUseDepthPeeling(peel)
                ren.SetUseDepthPeelingForVolumes(volumes)
                actor.SetVisibility(not name.endswith("hidden"))
                rw.Render()
                scenes[(peer, name)] = (rw, ren)
        frames = 5 if n < 500000 else 3
        for _ in range(args.rounds):
            for key, (rw, ren) in scenes.items():
                t = fvbench.frame_time(
                    rw, ren, lambda: fvbench.pixel_data(rw, W, H).GetValue(0), frames)
                times.setdefault(key, []).append(t)
        for peer in peers:
            for name, _, _ in SETTINGS:
                t = min(times[(peer, name)])
                renderer = "vtkOpenGLProjectedTetrahedraMapper" if peer else "vtkFlowVolumeMapper Exact"
                ratio = "" if peer or args.mapper_only else fvbench.spread(
                    [a / b for a, b in zip(times[(True, name)], times[(False, name)])], "%.2f")
                print("| %d | %s | %s | %.4f | %s |" % (grid.GetNumberOfCells(), renderer, name, t,
                                                      ratio))
        print("(%d tets done at %s)" % (grid.GetNumberOfCells(), fvbench.load()))


if __name__ == "__main__":
    main()
