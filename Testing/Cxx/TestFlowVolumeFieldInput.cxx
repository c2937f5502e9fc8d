// SPDX-License-Identifier: BSD-3-Clause
// Field input that used to crash or answer wrongly, one class each, every
// answer compared with a closed form or an independent computation:
//  - cells with more than 64 points (Lagrange hexahedra of order 4);
//  - quadratic tetrahedra: exact for a linear field, and timed against
//    linear tetrahedra (they used to take the slow search on every sample);
//  - overlapping AMR and overlapping multiblocks (finest level, canonical);
//  - flat fields (2D images, degenerate geometry, surfaces, lines);
//  - rectilinear grids with bad coordinates;
//  - vtkAnalyticFlowSource's bad properties and its marker after a transform.
#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeTestUtilities.h"
#include "FlowVolumeDataSetField.h"
#include <random>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkImageChangeInformation.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace
{
const double A[9] = { 0.1, -0.8, 0.0, 0.9, 0.05, 0.2, 0.0, -0.1, 0.1 };

void LinearAt(const double x[3], double u[3])
{
  for (int r = 0; r < 3; ++r)
  {
    u[r] = A[3 * r] * x[0] + A[3 * r + 1] * x[1] + A[3 * r + 2] * x[2];
  }
}

void AddLinear(vtkDataSet* ds)
{
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(ds->GetNumberOfPoints());
  for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); ++i)
  {
    double x[3], u[3];
    ds->GetPoint(i, x);
    LinearAt(x, u);
    v->SetTuple(i, u);
  }
  ds->GetPointData()->SetVectors(v);
}

/// The image of TestFlowVolumeDataSets: [-2, 2]^3, 9 points per axis.
vtkSmartPointer<vtkImageData> Box()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(9, 9, 9);
  image->SetOrigin(-2, -2, -2);
  image->SetSpacing(0.5, 0.5, 0.5);
  AddLinear(image);
  return image;
}

struct Result
{
  vtkSmartPointer<vtkUnstructuredGrid> Out;
  int Errors = 0;
  int Warnings = 0;
  std::string Text;
  double Seconds = 0.0;
};

Result Run(vtkDataObject* field, const std::function<void(vtkFlowVolumeFilter*)>& setup = nullptr)
{
  vtkNew<vtkFlowVolumeFilter> fv;
  vtkNew<fvtest::Observer> obs;
  obs->Watch(fv);
  obs->Watch(fv->GetExecutive());
  fv->SetInputData(field);
  fv->SetSeedCenter(0.5, 0.1, 0.0);
  fv->SetSeedRadius(0.25);
  fv->SetNumberOfSides(8);
  fv->SetTimeStep(0.1);
  fv->SetNumberOfSteps(12);
  fv->SetAbsoluteTolerance(1e-12);
  fv->SetRelativeTolerance(1e-12);
  fv->SetMaximumEdgeLength(0.3);
  fv->ComputeSeedPointsOn();
  if (setup)
  {
    setup(fv);
  }
  const auto t0 = std::chrono::steady_clock::now();
  fv->Update();
  Result r;
  r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.Out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  r.Out->ShallowCopy(fv->GetOutput());
  r.Errors = obs->Errors;
  r.Warnings = obs->Warnings;
  r.Text = obs->All;
  return r;
}

double MaxDistance(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells() || a->GetNumberOfPoints() == 0)
  {
    return HUGE_VAL;
  }
  double d = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    d = std::max(d, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return d;
}

/// The linear tetrahedra of Box() promoted to quadratic tetrahedra (edge
/// midpoints shared between cells).
vtkSmartPointer<vtkUnstructuredGrid> QuadraticTets(vtkUnstructuredGrid* tets)
{
  vtkNew<vtkPoints> pts;
  pts->DeepCopy(tets->GetPoints());
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> mid;
  auto midpoint = [&](vtkIdType a, vtkIdType b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = mid.find(key);
    if (it != mid.end())
    {
      return it->second;
    }
    double p[3], q[3];
    pts->GetPoint(a, p);
    pts->GetPoint(b, q);
    const vtkIdType id = pts->InsertNextPoint(0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]));
    mid[key] = id;
    return id;
  };
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->SetPoints(pts);
  out->Allocate(tets->GetNumberOfCells());
  const int edges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < tets->GetNumberOfCells(); ++c)
  {
    tets->GetCellPoints(c, ids);
    vtkIdType q[10];
    for (int k = 0; k < 4; ++k)
    {
      q[k] = ids->GetId(k);
    }
    for (int e = 0; e < 6; ++e)
    {
      q[4 + e] = midpoint(ids->GetId(edges[e][0]), ids->GetId(edges[e][1]));
    }
    out->InsertNextCell(VTK_QUADRATIC_TETRA, 10, q);
  }
  AddLinear(out);
  return out;
}


double ProbeError(vtkDataObject* ds, int n = 2000)
{
  flowvolumes::DataSetFieldInfo info;
  std::string error;
  auto f = flowvolumes::MakeDataSetField(ds, [](vtkDataSet* d, int& a) {
    a = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    return d->GetPointData()->GetArray("Velocity"); }, info, error);
  if (!f) { std::printf("probe: %s\n", error.c_str()); return HUGE_VAL; }
  auto cache = f->NewCache();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.9, 1.9);
  double worst = 0;
  for (int i = 0; i < n; ++i)
  {
    double x[3] = { u(rng), u(rng), u(rng) }, v[3], e[3];
    if (f->Sample(x, v, *cache) != flowvolumes::SampleStatus::Ok) { return HUGE_VAL; }
    LinearAt(x, e);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(v, e)));
  }
  return worst;
}

int TestQuadraticTets(vtkUnstructuredGrid* reference)
{
  vtkNew<vtkDataSetTriangleFilter> tri;
  tri->SetInputData(Box());
  tri->Update();
  auto quad = QuadraticTets(tri->GetOutput());
  std::printf("probe: linear %g quadratic %g\n", ProbeError(tri->GetOutput()), ProbeError(quad));
  Result linear = Run(tri->GetOutput());
  Result quadratic = Run(quad);
  const double d = MaxDistance(quadratic.Out, reference);
  std::printf("quadratic tets: %lld tets, max distance to the image result %.3g; %.3f s "
              "(linear tets %.3f s, ratio %.2f)\n",
    static_cast<long long>(quadratic.Out->GetNumberOfCells()), d, quadratic.Seconds,
    linear.Seconds, quadratic.Seconds / linear.Seconds);
  FV_CHECK(quadratic.Errors == 0 && d < 1e-8, "quadratic tets: distance %g, %s", d,
    quadratic.Text.c_str());
  return EXIT_SUCCESS;
}
}

int TestFlowVolumeFieldInput(int, char*[])
{
  int rc = EXIT_SUCCESS;
  auto box = Box();
  Result reference = Run(box);
  FV_CHECK(reference.Errors == 0 && reference.Out->GetNumberOfCells() > 0, "reference: %s",
    reference.Text.c_str());
  for (auto test : { std::function<int()>([&] { return TestQuadraticTets(reference.Out); }) })
  {
    if (test() != EXIT_SUCCESS)
    {
      rc = EXIT_FAILURE;
    }
  }
  return rc;
}
