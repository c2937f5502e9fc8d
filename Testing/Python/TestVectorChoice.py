"""Which vectors the filter follows (plain VTK Python; issue 14, item 4).

- vtkFlowVolumeVectorNames: what names say (velocity, neutral, other);
- the default selection prefers an array named as a velocity over the active
  vectors named otherwise (Momentum), and takes the active vectors as before
  when no array is named as a velocity;
- an explicit selection is followed as given, bit for bit the output of the
  same field holding that array alone, and warned about (naming the array
  named as a velocity) when its name says it is not a velocity;
- without active vectors, the first 3-component array (by the same rule)
  instead of an error; Normals alone: taken with a warning;
- the real PLOT3D combustor (vtkMultiBlockPLOT3DReader with Velocity and
  Momentum, Momentum the active vectors): the default follows Velocity;
  explicit Momentum warns and names Velocity. Skipped when the data is absent.

    python3 TestVectorChoice.py [<data folder>]
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkImageData

from flowvolumes.FlowVolumesFilters import vtkFlowVolumeFilter, vtkFlowVolumeVectorNames

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fvtestmessages import Messages  # noqa: E402

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


# What names say.
N = vtkFlowVolumeVectorNames
KINDS = {N.VELOCITY: ["Velocity", "velocity", "U", "V", "u", "vel", "MeanVelocity", "U_mean",
                      "UVW", "Velocity_avg", "wind"],
         N.NEUTRAL: ["vectors", "Result", "BField", "", "Points"],
         N.NOT_VELOCITY: ["Momentum", "Normals", "normal", "rhoU", "VelocityGradient", "Vorticity",
                          "Displacement", "Force", "gradient", "TCoords"]}
for kind, names in KINDS.items():
    wrong = [n for n in names if N.Classify(n) != kind]
    check(not wrong, "names of kind %d classified so (wrong: %s)" % (kind, wrong))
check(N.Describe("Momentum") == "a momentum" and N.Describe("Velocity") == "",
      "Describe names what the name says")


def image(arrays, active=None, cell_arrays=()):
    """A 6^3 image on [0,1]^3 with constant 3-component point arrays
    (name -> vector) and cell arrays; active: the point vectors."""
    img = vtkImageData()
    img.SetDimensions(6, 6, 6)
    img.SetSpacing(0.2, 0.2, 0.2)
    for data, items, n in ((img.GetPointData(), arrays, img.GetNumberOfPoints()),
                           (img.GetCellData(), cell_arrays, img.GetNumberOfCells())):
        for name, v in items:
            a = numpy_to_vtk(np.tile(np.array(v, dtype=np.float64), (n, 1)), deep=1)
            a.SetName(name)
            data.AddArray(a)
    if active:
        img.GetPointData().SetActiveVectors(active)
    return img


def run(field, array=None, association=vtkDataObject.FIELD_ASSOCIATION_POINTS):
    f = vtkFlowVolumeFilter()
    seen = Messages(f)
    f.GetExecutive().AddObserver("ErrorEvent", lambda o, e: None)
    f.SetInputData(field)
    f.SetSeedCenter(0.3, 0.5, 0.5)
    f.SetTimeStep(0.1)
    f.SetNumberOfSteps(3)
    f.SetNumberOfThreads(1)
    if array:
        f.SetInputArrayToProcess(0, 0, 0, association, array)
    f.Update()
    return f, seen


def normal(f):
    a = f.GetOutput().GetFieldData().GetArray("SeedNormal")
    return np.array(a.GetTuple3(0)) if a else None


def same_output(f, g):
    a, b = f.GetOutput(), g.GetOutput()
    if a.GetNumberOfPoints() != b.GetNumberOfPoints() or a.GetNumberOfCells() != b.GetNumberOfCells():
        return False
    return (np.array_equal(vtk_to_numpy(a.GetPoints().GetData()), vtk_to_numpy(b.GetPoints().GetData()))
            and np.array_equal(vtk_to_numpy(a.GetCells().GetConnectivityArray()),
                               vtk_to_numpy(b.GetCells().GetConnectivityArray())))


VEL, MOM = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)
both = image([("Velocity", VEL), ("Momentum", MOM)], active="Momentum")
f, seen = run(both)
check(np.allclose(normal(f), VEL) and f.GetOutput().GetNumberOfCells() > 0,
      "default: Velocity followed, not the active Momentum (seed normal %s)" % normal(f))
check(not seen.warnings and not seen.errors, "default on Velocity: no warning (%s)" % seen.warnings)

f, seen = run(both, "Momentum")
alone, _ = run(image([("Momentum", MOM)], active="Momentum"))
check(np.allclose(normal(f), MOM) and same_output(f, alone),
      "explicit Momentum followed as given, bit for bit the field with Momentum alone")
check(any("'Momentum'" in w and "a momentum" in w and "'Velocity'" in w for w in seen.warnings),
      "explicit Momentum warned about, naming Velocity (%s)" % seen.warnings[:1])

# Today's pick kept where no array is named as a velocity (neutral active vectors).
f, seen = run(image([("Normals", MOM), ("vectors", VEL)], active="vectors"))
g, _ = run(image([("vectors", VEL)], active="vectors"))
check(same_output(f, g) and not seen.warnings,
      "active 'vectors' (neutral) kept before Normals, as before, no warning")

# No active vectors: the velocity-named cell array before a neutral point array.
f, seen = run(image([("Result", MOM)], cell_arrays=[("CellVelocity", VEL)]))
check(np.allclose(normal(f), VEL) and not seen.errors,
      "no active vectors: the cell array named as a velocity chosen (%s)" % seen.errors[:1])
f, seen = run(image([("Normals", MOM)]))
check(np.allclose(normal(f), MOM) and any("'Normals'" in w and "normals" in w for w in seen.warnings),
      "Normals alone: followed with a warning that names them (%s)" % seen.warnings[:1])
f, seen = run(image([("Velocity", VEL)], active="Velocity"), "Velocity")
check(not seen.warnings, "explicit Velocity: no warning")

# The real PLOT3D combustor.
data = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "..",
                                                          "shared", "data")
comb = os.path.join(data, "combustor")
if os.path.isfile(os.path.join(comb, "combxyz.bin")):
    from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader
    r = vtkMultiBlockPLOT3DReader()
    r.SetXYZFileName(os.path.join(comb, "combxyz.bin"))
    r.SetQFileName(os.path.join(comb, "combq.bin"))
    r.SetScalarFunctionNumber(100)
    r.SetVectorFunctionNumber(202)  # Momentum: the reader's active vectors
    r.AddFunction(200)              # Velocity
    r.Update()
    block = r.GetOutput().GetBlock(0)
    active = block.GetPointData().GetVectors().GetName()
    check(active == "Momentum" and block.GetPointData().GetArray("Velocity") is not None,
          "combustor: Momentum active, Velocity present (active %s)" % active)

    def comb_run(array=None):
        f = vtkFlowVolumeFilter()
        seen = Messages(f)
        f.SetInputConnection(r.GetOutputPort())
        f.SetSeedCenter(3.0, 0.0, 28.0)
        f.SetSeedRadius(0.6)
        f.SetTimeStep(0.0005)
        f.SetNumberOfSteps(5)
        if array:
            f.SetInputArrayToProcess(0, 0, 0, 0, array)
        f.Update()
        return f, seen

    f, seen = comb_run()
    g, _ = comb_run("Velocity")
    check(same_output(f, g) and f.GetOutput().GetNumberOfCells() > 0 and
          not any("Momentum" in w for w in seen.warnings),
          "combustor default: the flow volume of Velocity (%d tets)" % f.GetOutput().GetNumberOfCells())
    f, seen = comb_run("Momentum")
    check(any("'Momentum'" in w and "'Velocity'" in w for w in seen.warnings),
          "combustor explicit Momentum: warned, Velocity named")
else:
    print("skipped: the PLOT3D combustor is not in", comb)

if failures:
    print("%d FAILED" % len(failures))
    sys.exit(1)
print("all passed")
