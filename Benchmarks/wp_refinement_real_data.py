"""Section 2, continued, of the work-precision report: both midpoint methods
on a sampled CFD field, the PLOT3D combustor of the data folder
(FLOWVOLUMES_DATA_DIR, else shared/data beside the project)."""
import os

from flowvolumes.FlowVolumesFilters import vtkFlowVolumeFilter

import fvbench


def run(report, smoke):
    """Both midpoint methods on a sampled CFD field (the PLOT3D combustor,
    skipped when the data folder is absent): a trilinear field has kinks at
    every cell face, which the exact (re-advected) inserts reveal to the angle
    test. Returns {method: (tets, time, counts)}, None when skipped."""
    data_dir = os.environ.get("FLOWVOLUMES_DATA_DIR") or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data")
    xyz = os.path.join(data_dir, "combustor", "combxyz.bin")
    q = os.path.join(data_dir, "combustor", "combq.bin")
    report.say("### A sampled CFD field: the combustor (PLOT3D)")
    report.say()
    if smoke or not (os.path.exists(xyz) and os.path.exists(q)):
        report.say("skipped: %s" % ("smoke run" if smoke else
                                    "the combustor data is not in the data folder "
                                    "(FLOWVOLUMES_DATA_DIR)"))
        report.say()
        return None
    from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader
    from vtkmodules.vtkCommonDataModel import vtkDataObject
    r = vtkMultiBlockPLOT3DReader()
    r.SetXYZFileName(xyz)
    r.SetQFileName(q)
    r.SetScalarFunctionNumber(100)
    r.SetVectorFunctionNumber(200)
    r.Update()
    report.say("Seed (3, 0, 28), radius 0.6, dt 5e-4, 40 steps, the filter's defaults otherwise "
               "(angle 10, length 0, vertex cap 20000 per surface).")
    report.say()
    rows, res = [], {}
    for method in (0, 1):
        fv = vtkFlowVolumeFilter()
        fv.SetInputData(r.GetOutput())
        fv.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "Velocity")
        fv.SetSeedCenter(3, 0, 28)
        fv.SetSeedRadius(0.6)
        fv.SetTimeStep(5e-4)
        fv.SetNumberOfSteps(40)
        fv.SetMidpointMethod(method)
        fv.Update()
        t, o = fvbench.best(lambda: (fv.Modified(), fv.Update(), fv.GetOutput())[2], 2)
        fd = o.GetFieldData()
        c = {k: fd.GetArray(k).GetValue(0)
             for k in ("Splits", "SplitsRefusedByCap", "InvertedTets", "DroppedTets")}
        res[method] = (o.GetNumberOfCells(), t, c)
        inverted = 100.0 * c["InvertedTets"] / max(1, o.GetNumberOfCells())
        rows.append((("Estimate", "Readvect")[method], o.GetNumberOfCells(), "%.3f" % t,
                     c["Splits"], c["SplitsRefusedByCap"], "%.1f%%" % inverted, c["DroppedTets"]))
    report.table(("midpoints", "tets", "time (s)", "splits", "splits refused (vertex cap)",
                  "inverted", "dropped"), rows)
    report.note("- refinement on sampled CFD data (combustor): %d tets with the estimate, %d "
                "re-advected (%d splits refused at the vertex cap)" % (
                    res[0][0], res[1][0], res[1][2]["SplitsRefusedByCap"]))
    return res
