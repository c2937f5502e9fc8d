// SPDX-License-Identifier: BSD-3-Clause
// Real CFD data (skipped when the data folder is absent): the PLOT3D
// combustor (multiblock, structured) and ParaView's disk_out_ref (Exodus II,
// unstructured hexahedra). The flow volume must be non-empty, finite and
// conforming; vertices that leave the field stop there.
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeTestUtilities.h"

#include <vtkCompositeDataSet.h>
#include <vtkDataSet.h>
#include <vtkExodusIIReader.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkMultiBlockPLOT3DReader.h>
#include <vtkNew.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

namespace
{
bool Exists(const std::string& f)
{
  return std::ifstream(f).good();
}

int Check(const char* name, vtkDataObject* field, const char* array, const double centre[3],
  double radius, double dt, int steps)
{
  vtkNew<vtkFlowVolumeFilter> fv;
  vtkNew<fvtest::Messages> obs;
  obs->Watch(fv);
  fv->SetInputData(field);
  fv->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
  fv->SetSeedCenter(centre[0], centre[1], centre[2]);
  fv->SetSeedRadius(radius);
  fv->SetTimeStep(dt);
  fv->SetNumberOfSteps(steps);
  fv->ComputeSeedPointsOn();
  fv->Update();
  vtkUnstructuredGrid* out = fv->GetOutput();
  std::printf("%s: %lld tets, %lld points, %g splits, %g stopped, %g inverted, %g dropped, "
              "%g in folded prisms, %d errors, %d warnings %s\n",
    name, static_cast<long long>(out->GetNumberOfCells()),
    static_cast<long long>(out->GetNumberOfPoints()), fvtest::Count(out, "Splits"),
    fvtest::Count(out, "FrozenVertices"), fvtest::Count(out, "InvertedTets"),
    fvtest::Count(out, "DroppedTets"), std::max(0.0, fvtest::Count(out, "FoldedTets")), obs->Errors,
    obs->Warnings, obs->Text.c_str());
  FV_CHECK(obs->Errors == 0, "%s: %s", name, obs->Text.c_str());
  FV_CHECK(out->GetNumberOfCells() > 1000, "%s: %lld tets", name,
    static_cast<long long>(out->GetNumberOfCells()));
  double b[6];
  out->GetBounds(b);
  double fb[6];
  if (auto* ds = vtkDataSet::SafeDownCast(field))
  {
    ds->GetBounds(fb);
  }
  else
  {
    vtkCompositeDataSet::SafeDownCast(field)->GetBounds(fb);
  }
  for (int k = 0; k < 3; ++k)
  {
    FV_CHECK(std::isfinite(b[2 * k]) &&
        b[2 * k] >= fb[2 * k] - 1e-9 * (fb[2 * k + 1] - fb[2 * k]) &&
        b[2 * k + 1] <= fb[2 * k + 1] + 1e-9 * (fb[2 * k + 1] - fb[2 * k]),
      "%s: output leaves the field's bounds", name);
  }
  const std::string conf = fvtest::CheckFilterConformity(fv.GetPointer(), steps, false);
  FV_CHECK(conf.empty(), "%s: %s", name, conf.c_str());
  return EXIT_SUCCESS;
}
}

int TestFlowVolumeRealData(int argc, char* argv[])
{
  const char* env = std::getenv("FLOWVOLUMES_DATA_DIR");
  const std::string dir = env ? env : (argc > 1 ? argv[1] : "");
  const std::string xyz = dir + "/combustor/combxyz.bin", q = dir + "/combustor/combq.bin";
  const std::string exo = dir + "/disk_out_ref/disk_out_ref.ex2";
  if (!Exists(xyz) || !Exists(q) || !Exists(exo))
  {
    std::printf("SKIP: the real datasets are not in '%s'\n", dir.c_str());
    return 125;
  }
  {
    vtkNew<vtkMultiBlockPLOT3DReader> r;
    r->SetXYZFileName(xyz.c_str());
    r->SetQFileName(q.c_str());
    r->SetScalarFunctionNumber(100);
    r->SetVectorFunctionNumber(200); // velocity
    r->Update();
    const double c[3] = { 3.0, 0.0, 28.0 };
    if (Check("combustor", r->GetOutput(), "Velocity", c, 0.6, 0.0005, 40) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  {
    vtkNew<vtkExodusIIReader> r;
    r->SetFileName(exo.c_str());
    r->UpdateInformation();
    r->SetPointResultArrayStatus("V", 1);
    r->Update();
    const double c[3] = { 0.0, 0.0, 3.0 };
    if (Check("disk_out_ref", r->GetOutput(), "V", c, 0.5, 0.02, 40) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}
