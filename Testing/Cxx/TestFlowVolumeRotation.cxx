// SPDX-License-Identifier: BSD-3-Clause
// Solid-body rotation on image data (trilinear interpolation is exact for a
// linear field): every vertex of S_n lies on the exactly rotated S0, a
// radial seed edge stays radial, the mesh is conforming.
#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeTestUtilities.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

int TestFlowVolumeRotation(int, char*[])
{
  const double omega = 0.8, radius = 0.3;
  vtkNew<vtkAnalyticFlowSource> field;
  field->SetFlowTypeToRotation();
  field->SetOmega(omega);
  field->SetModelBounds(-2, 2, -2, 2, -1, 1);
  field->SetDimensions(9, 9, 5);

  vtkNew<vtkFlowVolumeFilter> fv;
  fv->SetInputConnection(field->GetOutputPort());
  fv->SetSeedCenter(1.0, 0.0, 0.0);
  fv->SetSeedRadius(radius);
  fv->SetNumberOfSides(12);
  fv->SetTimeStep(0.1);
  fv->SetNumberOfSteps(40);
  fv->SetIntegratorToDormandPrince5();
  fv->SetAbsoluteTolerance(1e-12);
  fv->SetRelativeTolerance(1e-12);
  fv->ComputeSeedPointsOn();
  fv->Update();
  vtkUnstructuredGrid* out = fv->GetOutput();

  // Rotation keeps lengths and straight lines: nothing to refine, every
  // layer has the triangles of S0.
  FV_CHECK(fvtest::Count(out, "Splits") == 0, "splits %g", fvtest::Count(out, "Splits"));
  const vtkIdType perLayer = out->GetNumberOfCells() / 40;
  FV_CHECK(perLayer > 0 && out->GetNumberOfCells() == 40 * perLayer, "%lld tets",
    (long long)out->GetNumberOfCells());
  // The seed normal follows the flow at the centre: +y.
  double n[3];
  out->GetFieldData()->GetArray("SeedNormal")->GetTuple(0, n);
  FV_CHECK(std::abs(n[1] - 1.0) < 1e-12, "normal %g %g %g", n[0], n[1], n[2]);

  vtkDataArray* time = out->GetPointData()->GetArray("Time");
  vtkDataArray* step = out->GetPointData()->GetArray("StepIndex");
  vtkDataArray* seed = out->GetPointData()->GetArray("SeedPoint");
  double maxErr = 0.0, maxTimeErr = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3], s[3];
    out->GetPoint(i, x);
    seed->GetTuple(i, s);
    const double t = time->GetComponent(i, 0);
    maxTimeErr = std::max(maxTimeErr, std::abs(t - 0.1 * step->GetComponent(i, 0)));
    const double c = std::cos(omega * t), sn = std::sin(omega * t);
    const double e[3] = { c * s[0] - sn * s[1], sn * s[0] + c * s[1], s[2] };
    maxErr = std::max(maxErr,
      std::sqrt((x[0] - e[0]) * (x[0] - e[0]) + (x[1] - e[1]) * (x[1] - e[1]) +
        (x[2] - e[2]) * (x[2] - e[2])));
  }
  std::printf("rotation: max vertex error %.3g (bound %.3g), %g evaluations\n", maxErr,
    1e-9 * radius, fvtest::Count(out, "VelocityEvaluations"));
  FV_CHECK(maxTimeErr < 1e-13, "time error %g", maxTimeErr);
  FV_CHECK(maxErr <= 1e-9 * radius, "vertex error %g", maxErr);
  FV_CHECK(fvtest::Count(out, "InvertedTets") == 0, "inverted");
  std::string conf = fvtest::CheckConformity(out, 40, true);
  FV_CHECK(conf.empty(), "%s", conf.c_str());
  // Rotation preserves volume: every layer has the volume of the first.
  const std::vector<double> layers = fvtest::LayerVolumes(out);
  for (double v : layers)
  {
    FV_CHECK(std::abs(v / layers[0] - 1.0) < 1e-9, "layer volume ratio %.15g", v / layers[0]);
  }

  // A seed square in the plane y = 0 whose lower edge, z = -0.2, x in
  // [0.8, 1.2], is radial; refined on S0 so the edge carries 9 points. Every
  // point whose pre-image is on that edge must stay on the rotated ray.
  vtkNew<vtkPolyData> square;
  vtkNew<vtkPoints> sp;
  sp->SetDataTypeToDouble();
  sp->InsertNextPoint(0.8, 0.0, -0.2);
  sp->InsertNextPoint(1.2, 0.0, -0.2);
  sp->InsertNextPoint(1.2, 0.0, 0.2);
  sp->InsertNextPoint(0.8, 0.0, 0.2);
  square->SetPoints(sp);
  vtkNew<vtkCellArray> polys;
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  polys->InsertNextCell(4, quad);
  square->SetPolys(polys);
  fv->SetSourceData(square);
  fv->SetSeedTypeToSource();
  fv->SetMaximumEdgeLength(0.05);
  fv->Update();
  out = fv->GetOutput();
  seed = out->GetPointData()->GetArray("SeedPoint");
  time = out->GetPointData()->GetArray("Time");
  double maxRadial = 0.0;
  int onEdge = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3], s[3];
    out->GetPoint(i, x);
    seed->GetTuple(i, s);
    if (std::abs(s[2] + 0.2) > 1e-12 || std::abs(s[1]) > 1e-12)
    {
      continue;
    }
    ++onEdge;
    const double t = time->GetComponent(i, 0);
    // distance from the ray at angle omega t in the plane z = -0.2
    const double c = std::cos(omega * t), sn = std::sin(omega * t);
    const double along = x[0] * c + x[1] * sn;
    const double across = -x[0] * sn + x[1] * c;
    maxRadial =
      std::max({ maxRadial, std::abs(across), std::abs(x[2] + 0.2), std::abs(along - s[0]) });
  }
  std::printf(
    "radial edge: %d points on it, max deviation from the rotated edge %.3g\n", onEdge, maxRadial);
  FV_CHECK(onEdge >= 9 * 41, "points on the radial edge: %d", onEdge);
  FV_CHECK(maxRadial <= 1e-9 * radius, "radial deviation %g", maxRadial);
  conf = fvtest::CheckConformity(out, 40, true);
  FV_CHECK(conf.empty(), "square: %s", conf.c_str());
  return EXIT_SUCCESS;
}
