// SPDX-License-Identifier: BSD-3-Clause
// Linear flow v = A x with a non-normal A, tr A != 0, on image data (exact
// under trilinear interpolation). Tets map to tets, so layer n has exactly
// exp(tr A n dt) times the volume of layer 0, and the density scale of every
// tet is exp(-tr A n dt). With refinement (length-triggered splits and layer
// bisection), the density stays exact tet by tet and the mesh conforming.
#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeTestUtilities.h"

#include <vtkNew.h>

#include <cmath>
#include <cstdlib>

int TestFlowVolumeLinear(int, char*[])
{
  const double A[9] = { 0.2, 1.0, 0.0, 0.0, -0.1, 0.5, 0.0, 0.0, 0.3 };
  const double trace = 0.4, dt = 0.1;
  const int steps = 15;
  vtkNew<vtkAnalyticFlowSource> field;
  field->SetFlowTypeToLinear();
  field->SetMatrix(A);
  field->SetModelBounds(-4, 4, -4, 4, -4, 4);
  field->SetDimensions(5, 5, 5);

  for (int refine = 0; refine < 2; ++refine)
  {
    vtkNew<vtkFlowVolumeFilter> fv;
    fv->SetInputConnection(field->GetOutputPort());
    fv->SetSeedCenter(0.4, 0.3, 0.2);
    fv->SetSeedRadius(0.2);
    fv->SetNumberOfSides(10);
    fv->SetTimeStep(dt);
    fv->SetNumberOfSteps(steps);
    fv->SetAbsoluteTolerance(1e-13);
    fv->SetRelativeTolerance(1e-12);
    fv->SetRefinement(refine);
    fv->SetMaximumEdgeLength(0.15); // refines S0 and the growing surfaces
    fv->ComputeSeedPointsOn();
    fv->Update();
    vtkUnstructuredGrid* out = fv->GetOutput();
    const double splits = fvtest::Count(out, "Splits");
    std::printf("refinement %d: %lld tets, %g splits\n", refine,
      static_cast<long long>(out->GetNumberOfCells()), splits);
    FV_CHECK(refine ? splits > 20 : splits == 0, "splits %g", splits);

    vtkDataArray* layer = out->GetCellData()->GetArray("StepIndex");
    vtkDataArray* density = out->GetCellData()->GetArray("DensityScale");
    vtkDataArray* volume = out->GetCellData()->GetArray("Volume");
    FV_CHECK(layer && density && volume, "arrays");
    double maxDensityErr = 0.0, maxVolumeArrayErr = 0.0;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      const int l = static_cast<int>(layer->GetComponent(c, 0));
      const double exact = std::exp(-trace * l * dt);
      maxDensityErr = std::max(maxDensityErr, std::abs(density->GetComponent(c, 0) / exact - 1.0));
      vtkIdType np;
      const vtkIdType* ids;
      out->GetCells()->GetCellAtId(c, np, ids);
      const double v = fvtest::SignedVolume(out->GetPoints(), ids);
      maxVolumeArrayErr =
        std::max(maxVolumeArrayErr, std::abs(volume->GetComponent(c, 0) / v - 1.0));
    }
    std::printf(
      "  density error %.3g, Volume array error %.3g\n", maxDensityErr, maxVolumeArrayErr);
    FV_CHECK(maxDensityErr < 1e-6, "density error %g", maxDensityErr);
    FV_CHECK(maxVolumeArrayErr < 1e-12, "volume array error %g", maxVolumeArrayErr);
    if (!refine)
    {
      const std::vector<double> v = fvtest::LayerVolumes(out);
      FV_CHECK(static_cast<int>(v.size()) == steps, "layers %d", static_cast<int>(v.size()));
      double maxErr = 0.0;
      for (int l = 0; l < steps; ++l)
      {
        maxErr = std::max(maxErr, std::abs(v[l] / v[0] / std::exp(trace * l * dt) - 1.0));
      }
      std::printf("  layer volume vs exp(tr A t): max relative error %.3g\n", maxErr);
      FV_CHECK(maxErr < 1e-6, "volume growth error %g", maxErr);
    }
    FV_CHECK(
      fvtest::Count(out, "InvertedTets") == 0, "inverted %g", fvtest::Count(out, "InvertedTets"));
    const std::string conf = fvtest::CheckConformity(out, steps, true);
    FV_CHECK(conf.empty(), "%s", conf.c_str());
  }
  return EXIT_SUCCESS;
}
