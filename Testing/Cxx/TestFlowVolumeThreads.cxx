// SPDX-License-Identifier: BSD-3-Clause
// The output does not depend on the number of threads: the tornado with
// refinement, 1 thread against 2, compared bit for bit.
#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeTestUtilities.h"

#include <vtkNew.h>

#include <cstdlib>
#include <cstring>

namespace
{
bool SameArray(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetDataType() != b->GetDataType() ||
    a->GetNumberOfValues() != b->GetNumberOfValues())
  {
    return false;
  }
  return std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
           static_cast<std::size_t>(a->GetNumberOfValues()) * a->GetDataTypeSize()) == 0;
}
}

int TestFlowVolumeThreads(int, char*[])
{
  vtkNew<vtkAnalyticFlowSource> field;
  field->SetDimensions(32, 32, 32);
  vtkSmartPointer<vtkUnstructuredGrid> out[2];
  for (int k = 0; k < 2; ++k)
  {
    vtkNew<vtkFlowVolumeFilter> fv;
    fv->SetInputConnection(field->GetOutputPort());
    fv->SetSeedCenter(0.35, 0.45, 0.4);
    fv->SetSeedRadius(0.04);
    fv->SetTimeStep(0.05);
    fv->SetNumberOfSteps(12);
    fv->SetNumberOfThreads(k + 1);
    fv->ComputeSeedPointsOn();
    fv->Update();
    out[k] = vtkSmartPointer<vtkUnstructuredGrid>::New();
    out[k]->DeepCopy(fv->GetOutput());
  }
  std::printf("%lld tets, %g splits\n", static_cast<long long>(out[0]->GetNumberOfCells()),
    fvtest::Count(out[0], "Splits"));
  FV_CHECK(out[0]->GetNumberOfCells() > 0 && fvtest::Count(out[0], "Splits") > 0, "no work");
  FV_CHECK(SameArray(out[0]->GetPoints()->GetData(), out[1]->GetPoints()->GetData()), "points");
  FV_CHECK(SameArray(out[0]->GetCells()->GetConnectivityArray(),
             out[1]->GetCells()->GetConnectivityArray()),
    "connectivity");
  for (const char* name : { "Time", "StepIndex", "VertexState", "SeedPoint" })
  {
    FV_CHECK(
      SameArray(out[0]->GetPointData()->GetArray(name), out[1]->GetPointData()->GetArray(name)),
      "point array %s", name);
  }
  for (const char* name : { "StepIndex", "Volume", "DensityScale" })
  {
    FV_CHECK(
      SameArray(out[0]->GetCellData()->GetArray(name), out[1]->GetCellData()->GetArray(name)),
      "cell array %s", name);
  }
  for (const char* name :
    { "VelocityEvaluations", "Splits", "RejectedSubSteps", "InvertedTets", "FoldedTets" })
  {
    FV_CHECK(fvtest::Count(out[0], name) == fvtest::Count(out[1], name), "count %s", name);
  }
  const std::string conf = fvtest::CheckConformity(out[0], 12, false);
  FV_CHECK(conf.empty(), "%s", conf.c_str());
  return EXIT_SUCCESS;
}
