// SPDX-License-Identifier: BSD-3-Clause
// One linear field on every kind of input the filter takes: image data,
// rectilinear grid (uneven spacing), structured grid, unstructured
// tetrahedra, a multiblock of two images, and cell vectors. Interpolation is
// exact for a linear field on all of them, so every output equals the image
// data's. Cell vectors (piecewise constant) are checked with a uniform field.
#include "vtkAnalyticFlowSource.h"
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeTestUtilities.h"

#include <vtkDataSetTriangleFilter.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageDataToPointSet.h>
#include <vtkMath.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkRectilinearGrid.h>
#include <vtkStructuredGrid.h>

#include <cmath>
#include <cstdlib>

namespace
{
const double A[9] = { 0.1, -0.8, 0.0, 0.9, 0.05, 0.2, 0.0, -0.1, 0.1 };

void AddLinear(vtkDataSet* ds, bool asFloat = false)
{
  vtkSmartPointer<vtkDataArray> v;
  if (asFloat)
  {
    v = vtkSmartPointer<vtkFloatArray>::New(); // the float read path
  }
  else
  {
    v = vtkSmartPointer<vtkDoubleArray>::New();
  }
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(ds->GetNumberOfPoints());
  for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); ++i)
  {
    double x[3], u[3];
    ds->GetPoint(i, x);
    for (int r = 0; r < 3; ++r)
    {
      u[r] = A[3 * r] * x[0] + A[3 * r + 1] * x[1] + A[3 * r + 2] * x[2];
    }
    v->SetTuple(i, u);
  }
  ds->GetPointData()->SetVectors(v);
}

vtkSmartPointer<vtkUnstructuredGrid> Run(vtkDataObject* field, int association = 0)
{
  vtkNew<vtkFlowVolumeFilter> fv;
  fv->SetInputData(field);
  fv->SetInputArrayToProcess(0, 0, 0, association, "Velocity");
  fv->SetSeedCenter(0.5, 0.1, 0.0);
  fv->SetSeedRadius(0.25);
  fv->SetNumberOfSides(8);
  fv->SetTimeStep(0.1);
  fv->SetNumberOfSteps(12);
  fv->SetAbsoluteTolerance(1e-12);
  fv->SetRelativeTolerance(1e-12);
  fv->SetMaximumEdgeLength(0.3);
  fv->ComputeSeedPointsOn();
  fv->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(fv->GetOutput());
  return out;
}
}

int TestFlowVolumeDataSets(int, char*[])
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(9, 9, 9);
  image->SetOrigin(-2, -2, -2);
  image->SetSpacing(0.5, 0.5, 0.5);
  AddLinear(image);
  auto reference = Run(image);
  FV_CHECK(reference->GetNumberOfCells() > 0, "empty reference");
  std::printf("image data: %lld tets, %g splits\n",
    static_cast<long long>(reference->GetNumberOfCells()), fvtest::Count(reference, "Splits"));
  std::string conf = fvtest::CheckConformity(reference, 12, true);
  FV_CHECK(conf.empty(), "%s", conf.c_str());

  // Rectilinear, uneven spacing.
  vtkNew<vtkRectilinearGrid> rect;
  {
    const double c[] = { -2.0, -1.3, -0.4, 0.0, 0.35, 0.9, 1.2, 2.0 };
    vtkNew<vtkDoubleArray> xc, yc, zc;
    for (double x : c)
    {
      xc->InsertNextValue(x);
      yc->InsertNextValue(x);
      zc->InsertNextValue(x);
    }
    rect->SetDimensions(8, 8, 8);
    rect->SetXCoordinates(xc);
    rect->SetYCoordinates(yc);
    rect->SetZCoordinates(zc);
    AddLinear(rect);
  }
  // Structured grid and unstructured tetrahedra of the same box.
  vtkNew<vtkImageDataToPointSet> toSG;
  toSG->SetInputData(image);
  toSG->Update();
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(image);
  tets->Update();
  // Two image blocks meeting at x = 0.5.
  vtkNew<vtkMultiBlockDataSet> mb;
  {
    vtkNew<vtkImageData> left, right;
    left->SetExtent(0, 5, 0, 8, 0, 8);
    right->SetExtent(5, 8, 0, 8, 0, 8);
    for (vtkImageData* b : { left.Get(), right.Get() })
    {
      b->SetOrigin(-2, -2, -2);
      b->SetSpacing(0.5, 0.5, 0.5);
      AddLinear(b);
    }
    mb->SetNumberOfBlocks(2);
    mb->SetBlock(0, left);
    mb->SetBlock(1, right);
  }
  // Float vectors: the same result to float precision.
  {
    vtkNew<vtkImageData> fimage;
    fimage->DeepCopy(image);
    AddLinear(fimage, true);
    auto out = Run(fimage);
    const double d = fvtest::MaxDistance(out, reference);
    std::printf("float vectors: max distance to the double result %.3g\n", d);
    FV_CHECK(d < 1e-6, "float: distance %g", d);
  }
  struct Case
  {
    const char* Name;
    vtkDataObject* Data;
  } cases[] = { { "rectilinear", rect }, { "structured", toSG->GetOutput() },
    { "unstructured tetrahedra", tets->GetOutput() }, { "multiblock", mb } };
  for (const Case& c : cases)
  {
    auto out = Run(c.Data);
    const double d = fvtest::MaxDistance(out, reference);
    std::printf("%s: max distance to the image-data result %.3g\n", c.Name, d);
    FV_CHECK(d < 1e-8, "%s: distance %g", c.Name, d);
    conf = fvtest::CheckConformity(out, 12, true);
    FV_CHECK(conf.empty(), "%s: %s", c.Name, conf.c_str());
  }

  // Cell vectors: constant per cell. A uniform field translates S0 exactly.
  vtkNew<vtkImageData> uniform;
  uniform->SetDimensions(9, 9, 9);
  uniform->SetOrigin(-2, -2, -2);
  uniform->SetSpacing(0.5, 0.5, 0.5);
  vtkNew<vtkDoubleArray> cv;
  cv->SetName("Velocity");
  cv->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < uniform->GetNumberOfCells(); ++i)
  {
    cv->InsertNextTuple3(0.5, 0.25, -0.125);
  }
  uniform->GetCellData()->AddArray(cv);
  auto out = Run(uniform, vtkDataObject::FIELD_ASSOCIATION_CELLS);
  vtkDataArray* seed = out->GetPointData()->GetArray("SeedPoint");
  vtkDataArray* time = out->GetPointData()->GetArray("Time");
  double err = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3], s[3];
    out->GetPoint(i, x);
    seed->GetTuple(i, s);
    const double t = time->GetComponent(i, 0);
    const double e[3] = { s[0] + 0.5 * t, s[1] + 0.25 * t, s[2] - 0.125 * t };
    err = std::max(err, std::sqrt(vtkMath::Distance2BetweenPoints(x, e)));
  }
  std::printf("cell vectors: %lld tets, translation error %.3g\n",
    static_cast<long long>(out->GetNumberOfCells()), err);
  FV_CHECK(out->GetNumberOfCells() == 3 * 8 * 12, "tets %lld",
    static_cast<long long>(out->GetNumberOfCells()));
  FV_CHECK(err < 1e-12, "translation error %g", err);
  return EXIT_SUCCESS;
}
